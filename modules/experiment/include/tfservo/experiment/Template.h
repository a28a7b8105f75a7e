#pragma once
/// The text files of share/tfservo/ that tfservo fills in: the run figures'
/// gnuplot templates (gnuplot/), the campaign reports' pages (report/). A
/// template is read once, without its comment lines (those that begin with
/// "##"), and its @NAME@ fields are replaced by text: a value, or a writer
/// for a value too long to hold (a report's table of every run).

#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace tfservo::experiment
{
class Template
{
   public:
	/// share/tfservo/<folder>/<name> (config::sharedDataDir()); `kind` names
	/// it in errors ("gnuplot template"). Throws PlotError (Plots.h) when
	/// the file cannot be read.
	Template(std::string kind, const std::string& folder, const std::string& name);

	/// The text with every field replaced by its value; PlotError naming the
	/// template and the field for a field that `fields` does not hold.
	std::string fill(const std::map<std::string, std::string>& fields) const;

	/// The same, streamed: the text between the fields goes to `out`, each
	/// field is written by its writer. The fields are checked before
	/// anything is written.
	using Writers = std::map<std::string, std::function<void()>>;
	void write(const std::function<void(std::string_view)>& out, const Writers& fields) const;

   private:
	/// Checks that `has` knows every field; PlotError for the first it does not.
	void requireFields(const std::function<bool(const std::string&)>& has) const;

	std::string kind_, name_;
	/// Text, field name, text, field name, ..., text.
	std::vector<std::string> parts_;
};

}  // namespace tfservo::experiment
