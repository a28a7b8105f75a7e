#include "tfservo/campaign/CampaignPlan.h"

#include <tfservo/campaign/RandomStarts.h>
#include <tfservo/campaign/RunStore.h>
#include <tfservo/config/ConfigText.h>
#include <tfservo/config/Schema.h>
#include <tfservo/config/readers.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <utility>

namespace tfservo::campaign
{
using experiment::ExperimentConfig;
using experiment::ExperimentVariants;
using experiment::isValidName;
using experiment::kMaxNameLength;
using experiment::validNameExpected;
namespace fs = std::filesystem;
using config::ConfigError;

std::vector<std::string> gridTokens(std::string text, bool outer_brackets)
{
	if (outer_brackets && text.size() >= 2 && text.front() == '[' && text.back() == ']')
		text = text.substr(1, text.size() - 2);
	std::vector<std::string> out;
	std::string current;
	int depth = 0;
	for (const char c : text)
	{
		if (c == '[') ++depth;
		if (c == ']') --depth;
		if ((c == ' ' || c == '\t') && depth == 0)
		{
			if (!current.empty()) out.push_back(current);
			current.clear();
		}
		else
			current += c;
	}
	if (!current.empty()) out.push_back(current);
	return out;
}

namespace
{
std::string resolve(const fs::path& campaign_dir, const std::string& file)
{
	return fs::absolute(campaign_dir / file).lexically_normal().string();
}

// ------------------------------------------------- the sections' schemas

/// [campaign].
struct CampaignSection
{
	std::string name, description;
	std::vector<std::string> experiments, set;
	RunOutputs run_outputs = RunOutputs::Full;
	int max_runs = kDefaultMaxRuns;
};

/// [random.NAME] and [sweep.NAME] (base and set only); their other keys
/// are the swept section.key entries.
struct VariedSection
{
	std::string base;
	StartOptions starts;
	std::vector<std::string> set;
};

/// A bracketed list of words ("[a.ini b.ini]"); `valid` checks each word.
template <class T>
void addList(
	config::Schema<T>& s, const char* key, std::vector<std::string> T::*member, const char* doc, const char* accepted,
	bool (*valid)(const std::string&))
{
	s.custom(
		key, "", accepted, doc,
		[=](T& o, const std::string& text) {
			std::vector<std::string> words = gridTokens(text, true);
			for (const auto& w : words)
				if (!valid(w)) throw typename config::Schema<T>::InvalidValue{};
			o.*member = std::move(words);
		},
		[=](const T& o) {
			std::string text = "[";
			for (const auto& w : o.*member) text += (text.size() > 1 ? " " : "") + w;
			return text + "]";
		});
}

bool anyWord(const std::string&) { return true; }

bool isOverride(const std::string& o) { return o.find('=') != std::string::npos && o.find('.') < o.find('='); }

const char* kOverrides = "overrides section.key=value separated by spaces, in brackets";

const config::Schema<CampaignSection>& campaignSchema()
{
	return config::schemaOnce<CampaignSection>("campaign", [](config::Schema<CampaignSection>& s) {
		using C = CampaignSection;
		s.text("name", config::field(&C::name), "names the output folder", isValidName, validNameExpected());
		s.require("name", "a campaign file with [campaign] name = ...");
		s.text("description", config::field(&C::description), "one line, copied to the report");
		addList(
			s, "experiments", &C::experiments, "experiment files, relative to this file", "existing experiment files",
			anyWord);
		addList(s, "set", &C::set, "overrides applied to every run", kOverrides, isOverride);
		s.choice(
			"run_outputs", config::field(&C::run_outputs),
			"full: a folder per run with its files; summary: one line per run in runs.jsonl, no folder (fast workers)");
		s.integer(
			"max_runs", config::field(&C::max_runs),
			"the most runs the campaign may plan: a larger grid is refused before anything runs",
			config::Range{1.0, 1e9});
	});
}

/// [random.NAME] (with count) or [sweep.NAME] (base and set only).
const config::Schema<VariedSection>& variedSchema(bool random)
{
	auto make = [](bool with_count) {
		using V = VariedSection;
		config::Schema<V> s(with_count ? "random.NAME" : "sweep.NAME");
		s.text("base", config::field(&V::base), "the experiment file to vary, relative to this file");
		s.require("base", "the experiment file to vary");
		if (with_count)
		{
			using S = StartOptions;
			s.integer(
				"count", config::field(&V::starts, &S::count), "the number of random starts",
				config::Range{1.0, 100000.0});
			s.require("count", "the number of random starts");
			s.integer(
				"seed", config::field(&V::starts, &S::seed), "seed of the random starts", config::Range::nonNegative());
			s.number(
				"margin", config::field(&V::starts, &S::margin),
				"fraction of each joint range kept from its limits (the uniformly drawn joints)",
				config::Range{0.0, 0.5, false, true});
			s.choice(
				"starts", config::field(&V::starts, &S::kind),
				"where q_init is drawn: uniform in the limits; near_limits, near_limits_joints joints within the "
				"base's rho of a limit; near_singularity, near the robot's singular set");
			s.integer(
				"near_limits_joints", config::field(&V::starts, &S::near_limits_joints),
				"starts = near_limits: how many joints start inside their activation zone", config::Range{1.0, 64.0});
			s.number(
				"singularity_band", config::field(&V::starts, &S::singularity_band),
				"starts = near_singularity on the gantry: q5 within this of 90 deg (default 5)",
				config::Range{0.0, 90.0, true, false}, config::units::deg);
			s.number(
				"singularity_quantile", config::field(&V::starts, &S::singularity_quantile),
				"starts = near_singularity: keep the starts whose singularity measure is in this lowest fraction "
				"of its values over uniform starts (any robot; default 0.05 for an arm)",
				config::Range{0.0, 0.5, true, false});
			s.number(
				"target_in_view_margin_px", config::field(&V::starts, &S::target_in_view_margin_px),
				"draw the target's position in each start's image, the whole tag at least this far inside it "
				"(not set: the base's target pose)",
				config::Range::nonNegative(), config::units::px);
		}
		addList(s, "set", &V::set, "fixed overrides of this section's runs", kOverrides, isOverride);
		return s;
	};
	static const config::Schema<VariedSection> random_schema = make(true), sweep_schema = make(false);
	return random ? random_schema : sweep_schema;
}

bool isJointNumber(const std::string& w) { return w.size() == 1 && w[0] >= '1' && w[0] <= '6'; }
bool isKey(const std::string& w) { return w.find('.') != std::string::npos && w.find('=') == std::string::npos; }

/// [reference.RUN]; the lists are read as words (`excluded`, then numbers).
struct ReferenceSection
{
	PublishedResult result;
	std::vector<std::string> excluded, fitted;
};

const config::Schema<ReferenceSection>& referenceSchema()
{
	return config::schemaOnce<ReferenceSection>("reference.RUN", [](config::Schema<ReferenceSection>& s) {
		using R = ReferenceSection;
		using P = PublishedResult;
		s.text(
			"source", config::field(&R::result, &P::source),
			"where the result is published, e.g. Table 1, final position");
		s.require("source", "where the result is published");
		s.vector<6>(
			"final", config::field(&R::result, &P::final_q),
			"the published final joint position (none: figures and note only)", config::units::joints);
		s.vector<6>(
			"tolerance", config::field(&R::result, &P::tolerance),
			"the accuracy aimed at per joint: the residual's weights", config::units::joints,
			{config::Range::positive(), "6 numbers > 0"});
		addList(
			s, "excluded", &R::excluded, "joints left out of the residual (a misprint)", "joint numbers 1 to 6",
			isJointNumber);
		addList(
			s, "fitted", &R::fitted, "the run's keys whose values were fitted to the result", "section.key names",
			isKey);
		s.text("figures", config::field(&R::result, &P::figures), "the published figures of the run, e.g. Figure 3");
		s.text(
			"note", config::field(&R::result, &P::note),
			"a remark shown with the comparison (a misprint, a missing value)");
	});
}

PublishedResult readReference(const config::ConfigText& text, const std::string& section)
{
	ReferenceSection r;
	referenceSchema().load(r, text, section);
	r.result.run = section.substr(std::string("reference.").size());
	for (const auto& w : r.excluded) r.result.excluded.push_back(std::stoi(w));
	r.result.fitted = std::move(r.fitted);
	return r.result;
}

/// The section's base file, which must exist.
std::string baseFile(
	const config::ConfigText& text, const std::string& section, const VariedSection& v, const fs::path& dir)
{
	const std::string path = resolve(dir, v.base);
	if (!fs::is_regular_file(path))
		throw ConfigError(text.name(), section, "base", v.base, "an existing experiment file");
	return path;
}

/// The run's folder name: the experiment's name, or (when the file has no
/// valid one: that run will fail with the file's error) the file's stem
/// made a valid name, so that every run folder stays inside the campaign's.
std::string experimentName(const std::string& ini)
{
	try
	{
		const auto text = config::ConfigText::fromFile(ini);
		if (const auto name = config::rawValue(text, "experiment", "name"); name && isValidName(*name)) return *name;
	}
	catch (const ConfigError&)
	{
		// As a file without a valid name.
	}
	std::string stem = fs::path(ini).stem().string().substr(0, kMaxNameLength);
	for (char& c : stem)
		if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '_';
	return isValidName(stem) ? stem : "run";
}

/// NAME of [sweep.NAME] or [random.NAME]: it names the runs' folders.
std::string sectionLabel(const config::ConfigText& text, const std::string& section, std::size_t prefix)
{
	const std::string label = section.substr(prefix);
	// Room for the run number, "-0001".
	if (!isValidName(label) || label.size() > kMaxNameLength - 5)
		throw ConfigError(
			text.name(), section, "", "",
			"[" + section.substr(0, prefix) + "NAME] with NAME of 1 to " + std::to_string(kMaxNameLength - 5) +
				" letters, digits, '_', '-' or '.' (it names the runs' folders)");
	return label;
}

/// a * b, or SIZE_MAX when it overflows.
std::size_t checkedProduct(std::size_t a, std::size_t b)
{
	return b != 0 && a > std::numeric_limits<std::size_t>::max() / b ? std::numeric_limits<std::size_t>::max() : a * b;
}

/// The runs a section adds to `planned`, those of the sections before it;
/// over max_runs in all (an overflow counts as over) is refused.
void checkRunCount(
	const config::ConfigText& text, const std::string& section, const std::string& key, std::size_t runs,
	std::size_t& planned, int max_runs)
{
	const auto limit = static_cast<std::size_t>(max_runs);
	if (runs > limit || planned > limit - runs)
		throw ConfigError(
			text.name(), section, key,
			runs == std::numeric_limits<std::size_t>::max() ? "more than 2^64 runs" : std::to_string(runs) + " runs",
			"at most " + std::to_string(max_runs) + " runs in all ([campaign] max_runs; " + std::to_string(planned) +
				" before this section)");
	planned += runs;
}

std::string numbered(const std::string& prefix, std::size_t i, std::size_t n)
{
	char buf[16];
	std::snprintf(buf, sizeof(buf), "%0*zu", n >= 1000 ? 4 : 3, i + 1);
	return prefix + "-" + buf;
}

/// The swept section.key entries of a section, in the file's key order,
/// with their values; the grid product of their values.
class Grid
{
   public:
	Grid(const config::ConfigText& text, const std::string& section)
	{
		std::vector<std::string> keys;
		text.getAllKeys(section, keys);
		for (const auto& key : keys)
		{
			if (key.find('.') == std::string::npos) continue;
			const std::string value = config::rawValue(text, section, key).value_or("");
			const auto values = gridTokens(value, false);
			if (values.empty())
				throw ConfigError(text.name(), section, key, "", "one or more values separated by spaces");
			axes_.emplace_back(key, values);
		}
	}

	bool empty() const { return axes_.empty(); }
	/// The product of the axes' sizes; SIZE_MAX when it overflows.
	std::size_t points() const
	{
		std::size_t total = 1;
		for (const auto& a : axes_) total = checkedProduct(total, a.second.size());
		return total;
	}
	/// Point i's overrides: the grid product, the last key varying fastest.
	std::vector<std::string> point(std::size_t i) const
	{
		std::vector<std::string> overrides;
		std::size_t rest = i, stride = points();
		for (const auto& [key, values] : axes_)
		{
			stride /= values.size();
			overrides.push_back(key + "=" + values[rest / stride]);
			rest %= stride;
		}
		return overrides;
	}

   private:
	std::vector<std::pair<std::string, std::vector<std::string>>> axes_;
};

bool isSweptKey(const std::string& key) { return key.find('.') != std::string::npos; }

void addSweep(
	CampaignPlan& plan, const config::ConfigText& text, const std::string& section, const fs::path& dir,
	const std::vector<std::string>& common, std::size_t& planned, int max_runs)
{
	const auto& schema = variedSchema(false);
	std::vector<std::string> keys;
	text.getAllKeys(section, keys);
	const auto own = schema.keys();
	for (const auto& key : keys)
		if (!isSweptKey(key) && std::find(own.begin(), own.end(), key) == own.end())
			throw ConfigError(
				text.name(), section, key, config::rawValue(text, section, key).value_or(""),
				"base, set, or a swept section.key (e.g. controller.rho = 0.05 0.1)");
	VariedSection v;
	schema.load(v, text, section, isSweptKey);
	const std::string base = baseFile(text, section, v, dir);
	const std::vector<std::string>& fixed = v.set;
	const Grid grid(text, section);
	if (grid.empty()) throw ConfigError(text.name(), section, "", "", "at least one swept section.key");

	const std::size_t total = grid.points();
	checkRunCount(text, section, "", total, planned, max_runs);
	const std::string label = sectionLabel(text, section, std::string("sweep.").size());
	for (std::size_t i = 0; i < total; ++i)
	{
		PlannedRun run;
		run.name = numbered(label, i, total);
		run.group = section;
		run.ini = base;
		run.overrides = common;
		run.overrides.insert(run.overrides.end(), fixed.begin(), fixed.end());
		const auto point = grid.point(i);
		run.overrides.insert(run.overrides.end(), point.begin(), point.end());
		plan.runs.push_back(std::move(run));
	}
}

/// The starts of the sections planned so far, as their overrides, by what
/// draws them (base file, its overrides, the start keys): sections of the
/// same starts (every method of a comparison) draw them once.
using StartCache = std::map<std::string, std::vector<std::vector<std::string>>>;

std::string startKey(const std::string& base, const std::vector<std::string>& overrides, const StartOptions& o)
{
	std::string key = base;
	for (const auto& s : overrides) key += '\n' + s;
	char numbers[256];
	std::snprintf(
		numbers, sizeof(numbers), "\n%d %d %d %.17g %d %.17g %.17g %.17g", static_cast<int>(o.kind), o.count, o.seed,
		o.margin, o.near_limits_joints, o.singularity_band, o.singularity_quantile, o.target_in_view_margin_px);
	return key + numbers;
}

void stopIfAsked(const std::atomic<bool>* stop)
{
	if (stop && *stop) throw PlanStopped("the campaign's plan was stopped before it was complete");
}

void addRandom(
	CampaignPlan& plan, const config::ConfigText& text, const std::string& section, const fs::path& dir,
	const std::vector<std::string>& common, std::size_t& planned, int max_runs, StartCache& cache,
	const std::atomic<bool>* stop)
{
	VariedSection v;
	variedSchema(true).load(v, text, section, isSweptKey);
	const Grid grid(text, section);
	const std::size_t points = grid.points();
	checkRunCount(
		text, section, "count", checkedProduct(points, static_cast<std::size_t>(v.starts.count)), planned, max_runs);
	const std::string base = baseFile(text, section, v, dir);
	const int count = v.starts.count;
	const std::vector<std::string>& fixed = v.set;

	// The starts come from the base file with the campaign's overrides; the
	// swept keys do not move them, so that every grid point gets the same
	// ones (a swept limit can leave some outside: those runs fail).
	std::vector<std::string> base_overrides = common;
	base_overrides.insert(base_overrides.end(), fixed.begin(), fixed.end());
	auto [cached, missing] = cache.try_emplace(startKey(base, base_overrides, v.starts));
	std::vector<std::vector<std::string>>& starts = cached->second;
	if (missing)
	{
		const ExperimentConfig base_config = ExperimentConfig::load(base, base_overrides);
		for (const Start& start : drawStarts(v.starts, base_config, text.name(), section, stop))
			starts.push_back(start.overrides(base_config.robot.units));
		stopIfAsked(stop);	// before a cut list of starts is cached or planned
	}
	const std::string label = sectionLabel(text, section, std::string("random.").size());

	for (std::size_t p = 0; p < points; ++p)
	{
		const auto point = grid.point(p);
		const std::string prefix = grid.empty() ? label : numbered(label, p, points);
		for (int i = 0; i < count; ++i)
		{
			PlannedRun run;
			run.name = numbered(prefix, static_cast<std::size_t>(i), static_cast<std::size_t>(count));
			run.group = section;
			run.start = i;
			run.ini = base;
			run.overrides = base_overrides;
			run.overrides.insert(run.overrides.end(), point.begin(), point.end());
			for (const auto& o : point) run.point += (run.point.empty() ? "" : " ") + o;
			const auto& start = starts[static_cast<std::size_t>(i)];
			run.overrides.insert(run.overrides.end(), start.begin(), start.end());
			plan.runs.push_back(std::move(run));
		}
	}
}

/// tfservo-campaign --set SECTION.KEY=VALUE on the campaign file: SECTION
/// is the longest of its sections that the name begins with, so that
/// random.starts.count and random.starts.controller.rho both resolve;
/// random.* (sweep.*) is every [random.NAME] ([sweep.NAME]) section.
void applyCampaignOverride(config::ConfigText& text, const std::string& assignment)
{
	const auto eq = assignment.find('=');
	const std::string lhs = eq == std::string::npos ? "" : assignment.substr(0, eq);
	std::vector<std::string> targets;
	std::string key;
	for (const char* kind : {"random.", "sweep."})
		if (const std::string every = std::string(kind) + "*."; lhs.size() > every.size() && lhs.rfind(every, 0) == 0)
		{
			key = lhs.substr(every.size());
			for (const auto& s : text.sections())
				if (s.rfind(kind, 0) == 0) targets.push_back(s);
		}
	if (key.empty())
	{
		std::string section;
		for (const auto& s : text.sections())
			if (lhs.size() > s.size() + 1 && lhs.compare(0, s.size(), s) == 0 && lhs[s.size()] == '.' &&
				s.size() > section.size())
				section = s;
		if (!section.empty())
		{
			targets.push_back(section);
			key = lhs.substr(section.size() + 1);
		}
	}
	if (targets.empty())
		throw ConfigError(
			"--set", "", "", assignment,
			"SECTION.KEY=VALUE with SECTION one of the sections of " + text.name() +
				", or random.* or sweep.* for all of a kind (e.g. random.starts.count=10000, random.*.count=10000)");
	std::string value = assignment.substr(eq + 1);
	value.erase(0, value.find_first_not_of(" \t"));
	value.erase(value.find_last_not_of(" \t") + 1);
	for (const auto& section : targets) text.write(section, key, value);
}
}  // namespace

PublishedResult::PublishedResult()
{
	// The accuracy this reproduction aims at for the paper's Table 1.
	const double deg5 = radiansFromDegrees(5.0);
	tolerance << 0.03, 0.03, 0.03, deg5, deg5, deg5;
	final_q.setConstant(std::numeric_limits<double>::quiet_NaN());
}

std::vector<std::string> CampaignPlan::warningLines() const
{
	std::vector<std::string> lines;
	for (const auto& [warning, runs] : warnings)
		lines.push_back(warning + " (" + std::to_string(runs) + (runs == 1 ? " run)" : " runs)"));
	return lines;
}

std::string CampaignPlan::defaultOutDir() const { return (fs::path("out") / name).string(); }

CampaignPlan CampaignPlan::load(
	const std::string& path, const std::vector<std::string>& overrides, const std::atomic<bool>* stop)
{
	config::ConfigText text = config::ConfigText::fromFile(path);
	for (const auto& o : overrides) applyCampaignOverride(text, o);
	const fs::path dir = fs::absolute(path).parent_path();
	CampaignPlan plan;
	plan.file = path;
	plan.overrides = overrides;
	text.getContent(plan.effective_ini);
	CampaignSection c;
	campaignSchema().load(c, text);
	plan.name = c.name;
	plan.description = c.description;
	plan.run_outputs = c.run_outputs;
	const std::vector<std::string>& common = c.set;
	std::size_t planned = 0;
	checkRunCount(text, "campaign", "experiments", c.experiments.size(), planned, c.max_runs);
	StartCache start_cache;

	for (const auto& file : c.experiments)
	{
		PlannedRun run;
		run.ini = resolve(dir, file);
		if (!fs::is_regular_file(run.ini))
			throw ConfigError(text.name(), "campaign", "experiments", file, "existing experiment files");
		run.name = experimentName(run.ini);
		run.group = "experiments";
		run.overrides = common;
		plan.runs.push_back(std::move(run));
	}
	for (const auto& section : text.sections())
	{
		if (section == "campaign") continue;
		if (section.rfind("sweep.", 0) == 0 && section.size() > 6)
			addSweep(plan, text, section, dir, common, planned, c.max_runs);
		else if (section.rfind("random.", 0) == 0 && section.size() > 7)
			addRandom(plan, text, section, dir, common, planned, c.max_runs, start_cache, stop);
		else if (section.rfind("reference.", 0) == 0 && section.size() > 10)
			plan.references.push_back(readReference(text, section));
		else
			throw ConfigError(
				text.name(), section, "", "", "[campaign], [sweep.NAME], [random.NAME] or [reference.RUN]");
	}
	if (plan.runs.empty())
		throw ConfigError(
			text.name(), "campaign", "experiments", "",
			"at least one run: experiments = [...], a [sweep.NAME] or a [random.NAME]");

	// Unique folder names, then each run's validated configuration.
	std::map<std::string, int> seen;
	for (auto& run : plan.runs)
	{
		if (seen[run.name]++) run.name += "-" + std::to_string(seen[run.name]);
		// NAME and the run numbers, "-001-0001", or a "-2" of a repeated name.
		if (run.name.size() > kMaxNameLength)
		{
			const bool listed = run.group == "experiments";
			throw ConfigError(
				text.name(), listed ? "campaign" : run.group, listed ? "experiments" : "", "",
				"names whose runs' names have at most " + std::to_string(kMaxNameLength) + " bytes (run '" +
					run.name.substr(0, 40) + "...' has " + std::to_string(run.name.size()) + ")");
		}
	}
	// The random starts of one grid point differ by their q_init and name
	// only: each point's file is read once (ExperimentVariants). A point's
	// runs are consecutive, so only the last point's is kept: memory does
	// not grow with the sections.
	std::optional<std::pair<std::string, ExperimentVariants>> variants;
	// The keys the campaign sets (its overrides; a base file's own keys are
	// that file's, which tfservo-run warns of) where they have no effect, by
	// section.key: the first line and the runs.
	std::map<std::string, std::size_t> inert_index;
	std::vector<std::pair<experiment::KeyWarning, std::size_t>> inert;
	auto keepWarnings = [&](const PlannedRun& run, ExperimentConfig& config) {
		for (auto& w : config.warnings)
		{
			const std::string key = w.section + "." + w.key;
			if (std::none_of(run.overrides.begin(), run.overrides.end(), [&](const std::string& o) {
					return o.rfind(key + "=", 0) == 0;
				}))
				continue;
			const auto [it, added] = inert_index.emplace(key, inert.size());
			if (added) inert.emplace_back(std::move(w), 0);
			++inert[it->second].second;
		}
		config.warnings.clear();
	};
	for (auto& run : plan.runs)
	{
		stopIfAsked(stop);
		run.overrides.push_back("experiment.name=" + run.name);
		try
		{
			if (run.start < 0)
			{
				run.config = ExperimentConfig::load(run.ini, run.overrides);
				keepWarnings(run, *run.config);
				continue;
			}
			// The start's own: q_init, the target's pose if drawn (Start::overrides), the name.
			const bool drawn_pose = run.overrides.size() >= 3 &&
									run.overrides.end()[-2].rfind("target.pose=", 0) == 0 &&
									run.overrides.end()[-3].rfind("robot.q_init=", 0) == 0;
			const auto own = run.overrides.end() - (drawn_pose ? 3 : 2);
			const std::vector<std::string> shared(run.overrides.begin(), own);
			std::string key = run.ini;
			for (const auto& o : shared) key += "\n" + o;
			if (!variants || variants->first != key) variants.emplace(key, ExperimentVariants(run.ini, shared));
			const std::vector<std::string> more(own, run.overrides.end());
			run.config = variants->second.variant(more);
			keepWarnings(run, *run.config);
			run.config_hash =
				std::make_shared<const std::string>(configHash(variants->second.effectiveIni(*run.config, more)));
		}
		catch (const ConfigError& e)
		{
			run.config_error = e.what();
		}
	}
	// A key that acts in one run is the campaign's on purpose where another
	// run switches it off.
	for (auto& [w, runs] : inert)
	{
		const bool acts = std::any_of(plan.runs.begin(), plan.runs.end(), [&, &w = w](const PlannedRun& r) {
			return r.config && experiment::actsAsSet(*r.config, w.section, w.key);
		});
		if (!acts) plan.warnings.emplace_back(std::move(w.text), runs);
	}
	// Each reference names a run of the plan, and its fitted keys are keys
	// of that run's configuration; the references follow their runs' order.
	auto runIndex = [&](const PublishedResult& ref) {
		return std::find_if(
				   plan.runs.begin(), plan.runs.end(), [&](const PlannedRun& r) { return r.name == ref.run; }) -
			   plan.runs.begin();
	};
	for (const auto& ref : plan.references)
	{
		const std::string section = "reference." + ref.run;
		const auto run = plan.runs.begin() + runIndex(ref);
		if (run == plan.runs.end())
			throw ConfigError(text.name(), section, "", "", "the name of a run of this campaign after [reference.]");
		if (!run->config) continue;
		const auto effective = config::ConfigText::fromText(run->config->effectiveIni(), run->name);
		for (const auto& key : ref.fitted)
		{
			const auto dot = key.find('.');
			if (!config::rawValue(effective, key.substr(0, dot), key.substr(dot + 1)))
				throw ConfigError(text.name(), section, "fitted", key, "keys of the run's experiment (section.key)");
		}
	}
	std::stable_sort(plan.references.begin(), plan.references.end(), [&](const auto& a, const auto& b) {
		return runIndex(a) < runIndex(b);
	});
	return plan;
}

}  // namespace tfservo::campaign
