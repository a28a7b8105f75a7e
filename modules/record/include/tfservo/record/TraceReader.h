#pragma once
/// Reads a trace.csv back, columns by header name: for plots, campaign
/// reports and tests.

#include <string>
#include <vector>

namespace tfservo::record
{
class TraceReader
{
   public:
	/// Throws std::runtime_error naming the file when it cannot be read or
	/// has no header.
	explicit TraceReader(const std::string& path);

	const std::vector<std::string>& header() const { return header_; }
	std::size_t rows() const { return cells_.size(); }
	bool hasColumn(const std::string& name) const { return index(name) >= 0; }
	/// The column as numbers (NaN where a cell is not a number); throws
	/// std::runtime_error for an unknown column.
	std::vector<double> column(const std::string& name) const;
	const std::string& cell(std::size_t row, const std::string& name) const;

   private:
	int index(const std::string& name) const;
	int required(const std::string& name) const;

	std::string path_;
	std::vector<std::string> header_;
	std::vector<std::vector<std::string>> cells_;
};

}  // namespace tfservo::record
