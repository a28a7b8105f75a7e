#include "runs_jsonl.h"

#include <tfservo/core/joints.h>
#include <tfservo/core/units.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <unordered_map>

namespace tfservo::python
{
namespace
{
/// A run's frame count is at most its max_frames, an int.
constexpr double kMaxFrames = std::numeric_limits<int>::max();

void addProblem(std::string& problem, const std::string& what) { problem += (problem.empty() ? "" : "; ") + what; }

/// `frames` as read (NaN for null: unknown) into the record's count.
void setFrames(double v, RunRecord& r, std::string& problem)
{
	if (std::isnan(v)) return;
	if (v >= 0 && v <= kMaxFrames && v == std::floor(v))
	{
		r.frames = static_cast<std::int64_t>(v);
		return;
	}
	addProblem(problem, "frames = " + formatDouble(v) + " is no count in [0, 2147483647]: read as -1 (unknown)");
}

/// A joint number of joints_at_limit, 1 to kMaxJoints, onto `joints`.
void addJoint(double v, std::string& joints, std::string& problem)
{
	if (!(v >= 1 && v <= kMaxJoints && v == std::floor(v)))
	{
		addProblem(
			problem, "joints_at_limit holds " + formatDouble(v) + ", no joint number 1 to " +
						 std::to_string(kMaxJoints) + ": left out");
		return;
	}
	if (!joints.empty()) joints += ' ';
	joints += std::to_string(static_cast<int>(v));
}

/// Recursive descent over one line, without building a document: false at
/// the first thing it does not take (an escape in a string, bad syntax),
/// and the caller falls back to nlohmann.
class Scanner
{
   public:
	Scanner(std::string_view text, std::string& problem)
		: p_(text.data()), end_(text.data() + text.size()), problem_(problem)
	{}

	bool record(RunRecord& r)
	{
		if (!take('{')) return false;
		if (take('}')) return true;
		do
		{
			std::string_view key;
			if (!string(key) || !take(':')) return false;
			if (!member(key, r)) return false;
		} while (take(','));
		if (!take('}')) return false;
		space();
		return p_ == end_;
	}

   private:
	bool member(std::string_view key, RunRecord& r)
	{
		if (key == "name") return text(r.name);
		if (key == "group") return text(r.group);
		if (key == "status") return text(r.status);
		if (key == "error") return text(r.error);
		if (key == "config") return text(r.config);
		if (key == "frames")
		{
			double v = RunRecord::kNaN;
			if (!numberOrNull(v)) return false;
			setFrames(v, r, problem_);
			return true;
		}
		if (key == "final_err_px") return numberOrNull(r.final_err_px);
		if (key == "min_limit_margin") return numberOrNull(r.min_limit_margin);
		if (key == "task_scale_min") return numberOrNull(r.task_scale_min);
		if (key == "wall_time_s") return numberOrNull(r.wall_time_s);
		if (key == "overrides") return words(r.overrides);
		if (key == "joints_at_limit") return joints(r.joints_at_limit);
		if (key == "q_init") return qInit(r.q_init);
		return skipValue();
	}

	void space()
	{
		while (p_ != end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r' || *p_ == '\n')) ++p_;
	}
	bool take(char c)
	{
		space();
		if (p_ == end_ || *p_ != c) return false;
		++p_;
		return true;
	}
	bool peek(char c)
	{
		space();
		return p_ != end_ && *p_ == c;
	}

	/// A string without escapes or control characters (else: fall back).
	bool string(std::string_view& out)
	{
		if (!take('"')) return false;
		const char* start = p_;
		while (p_ != end_ && *p_ != '"')
		{
			if (*p_ == '\\' || static_cast<unsigned char>(*p_) < 0x20) return false;
			++p_;
		}
		if (p_ == end_) return false;
		out = std::string_view(start, static_cast<std::size_t>(p_ - start));
		++p_;
		return true;
	}
	bool text(std::string& out)
	{
		std::string_view v;
		if (!string(v)) return false;
		out.assign(v);
		return true;
	}
	bool number(double& v)
	{
		space();
		const auto [next, ec] = std::from_chars(p_, end_, v);
		if (ec != std::errc() || next == p_) return false;
		p_ = next;
		return true;
	}
	bool literal(std::string_view word)
	{
		space();
		if (static_cast<std::size_t>(end_ - p_) < word.size() || std::string_view(p_, word.size()) != word)
			return false;
		p_ += word.size();
		return true;
	}
	bool numberOrNull(double& v)
	{
		if (literal("null"))
		{
			v = RunRecord::kNaN;
			return true;
		}
		return number(v);
	}

	template <class Item>
	bool array(Item&& item)
	{
		if (!take('[')) return false;
		if (take(']')) return true;
		do
			if (!item()) return false;
		while (take(','));
		return take(']');
	}
	bool words(std::string& out)
	{
		out.clear();
		return array([&] {
			std::string_view w;
			if (!string(w)) return false;
			if (!out.empty()) out += ' ';
			out.append(w);
			return true;
		});
	}
	bool joints(std::string& out)
	{
		out.clear();
		return array([&] {
			double v = 0;
			if (!number(v)) return false;
			addJoint(v, out, problem_);
			return true;
		});
	}
	bool qInit(std::vector<double>& q)
	{
		if (!take('{')) return false;
		if (take('}')) return true;
		do
		{
			std::string_view key;
			if (!string(key) || !take(':')) return false;
			if (key == "si")
			{
				q.clear();
				if (!array([&] {
						double v = 0;
						if (!numberOrNull(v)) return false;
						q.push_back(v);
						return true;
					}))
					return false;
			}
			else if (!skipValue())
				return false;
		} while (take(','));
		return take('}');
	}
	/// A member's value it does not keep; nested deeper than RunStore
	/// writes, it falls back (nlohmann's parser keeps its own stack, a
	/// recursion here would overflow this one's).
	bool skipValue(int depth = 0)
	{
		constexpr int kMaxDepth = 16;
		std::string_view s;
		double v = 0;
		if (peek('"')) return string(s);
		if ((peek('[') || peek('{')) && depth == kMaxDepth) return false;
		if (peek('[')) return array([&] { return skipValue(depth + 1); });
		if (peek('{'))
		{
			take('{');
			if (take('}')) return true;
			do
				if (!string(s) || !take(':') || !skipValue(depth + 1)) return false;
			while (take(','));
			return take('}');
		}
		return literal("null") || literal("true") || literal("false") || number(v);
	}

	const char* p_;
	const char* end_;
	std::string& problem_;
};

bool fromDocument(const nlohmann::json& j, RunRecord& r, std::string& problem)
{
	if (!j.is_object() || !j.contains("name") || !j["name"].is_string() ||
		j["name"].get_ref<const std::string&>().empty())
		return false;
	const auto text = [&](const char* key, std::string& out) {
		if (!j.contains(key) || j[key].is_null()) return;
		if (j[key].is_string())
			out = j[key].get<std::string>();
		else
			addProblem(problem, std::string(key) + " is no string: read as empty");
	};
	const auto number = [&](const char* key, double& out) {
		if (!j.contains(key) || j[key].is_null()) return;
		if (j[key].is_number())
			out = j[key].get<double>();
		else
			addProblem(problem, std::string(key) + " is no number: read as unknown");
	};
	text("name", r.name);
	text("group", r.group);
	text("status", r.status);
	text("error", r.error);
	text("config", r.config);
	double frames = RunRecord::kNaN;
	number("frames", frames);
	setFrames(frames, r, problem);
	number("final_err_px", r.final_err_px);
	number("min_limit_margin", r.min_limit_margin);
	number("task_scale_min", r.task_scale_min);
	number("wall_time_s", r.wall_time_s);
	if (j.contains("overrides") && j["overrides"].is_array())
		for (const auto& w : j["overrides"])
			if (w.is_string()) r.overrides += (r.overrides.empty() ? "" : " ") + w.get<std::string>();
	if (j.contains("joints_at_limit") && j["joints_at_limit"].is_array())
		for (const auto& w : j["joints_at_limit"])
			addJoint(w.is_number() ? w.get<double>() : RunRecord::kNaN, r.joints_at_limit, problem);
	if (j.contains("q_init") && j["q_init"].is_object() && j["q_init"].contains("si") && j["q_init"]["si"].is_array())
		for (const auto& v : j["q_init"]["si"]) r.q_init.push_back(v.is_number() ? v.get<double>() : RunRecord::kNaN);
	return true;
}

}  // namespace

bool readRunsLine(std::string_view line, RunRecord& record, std::string& problem)
{
	record = RunRecord{};
	problem.clear();
	if (Scanner(line, problem).record(record) && !record.name.empty()) return true;
	record = RunRecord{};
	problem.clear();
	const auto j = nlohmann::json::parse(line.begin(), line.end(), nullptr, false);
	return !j.is_discarded() && fromDocument(j, record, problem);
}

RunsRead readRunsFiles(const std::vector<std::filesystem::path>& files)
{
	RunsRead read;
	std::unordered_map<std::string, std::size_t> index;
	RunRecord r;
	std::string problem;
	// Per file: the lines dropped (the first's number), those with a value
	// out of range (each named, up to kNamed).
	constexpr std::size_t kNamed = 10;
	std::size_t line_number = 0, dropped = 0, first_dropped = 0, named = 0, unnamed = 0;
	std::string file_name;
	const auto keep = [&](std::string_view line) {
		++line_number;
		if (line.empty()) return;
		++read.lines;
		if (!readRunsLine(line, r, problem))
		{
			if (dropped++ == 0) first_dropped = line_number;
			return;
		}
		if (!problem.empty())
		{
			if (named++ < kNamed)
				read.warnings.push_back(
					file_name + ": line " + std::to_string(line_number) + ": run " + r.name + ": " + problem);
			else
				++unnamed;
		}
		const auto [it, added] = index.emplace(r.name, read.records.size());
		if (added)
			read.records.push_back(std::move(r));
		else
			read.records[it->second] = std::move(r);
	};
	// A chunk at a time, through one buffer: a buffer of the whole file
	// (70 MB for 80,000 runs) costs more in page faults than the parsing.
	constexpr std::size_t kChunk = 1 << 20;
	std::vector<char> buffer(kChunk);
	std::string carry;
	for (const auto& file : files)
	{
		std::ifstream in(file, std::ios::binary);
		file_name = file.string();
		line_number = dropped = first_dropped = named = unnamed = 0;
		carry.clear();
		while (in)
		{
			in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
			const std::string_view chunk(buffer.data(), static_cast<std::size_t>(in.gcount()));
			std::size_t start = 0;
			for (std::size_t end; (end = chunk.find('\n', start)) != std::string_view::npos; start = end + 1)
			{
				if (carry.empty())
					keep(chunk.substr(start, end - start));
				else
				{
					carry.append(chunk.substr(start, end - start));
					keep(carry);
					carry.clear();
				}
			}
			carry.append(chunk.substr(start));
		}
		if (!carry.empty()) keep(carry);  // a last line without its newline
		if (unnamed)
			read.warnings.push_back(
				file_name + ": " + std::to_string(unnamed) + " more lines with values out of range, read as unknown");
		if (dropped)
			read.warnings.push_back(
				file_name + ": line " + std::to_string(first_dropped) +
				(dropped > 1 ? " and " + std::to_string(dropped - 1) + " more" : std::string()) +
				" not a run's record (no JSON object with a name); dropped");
		read.dropped += dropped;
	}
	return read;
}

}  // namespace tfservo::python
