/// Every key of every section, from the schemas (a new key is covered with
/// no word here), against the runs, over a set of base configurations that
/// between them switch every strategy, target, feature source and servo on:
/// - where KeyConditions says a key acts, some valid changed value of it
///   changes the run's outputs (trace.csv, summary.json but its wall time,
///   the rawlog's observations but their times and the comment that holds
///   effective.ini, the images, the 3D scene, the figures' script, the
///   files a run writes) in one of the bases;
/// - where it says the key has no effect, no changed value changes them,
///   and the configuration warns of the key in one line;
/// - the keys that record nothing by design (unrecordedKeys) change nothing
///   and warn of nothing;
/// - no base, and no shipped experiment file, warns.
/// The table of what was found (a row per key) is written to
/// key_effects.md in the test's working folder.

#include <tfservo/config/ConfigError.h>
#include <tfservo/config/readers.h>
#include <tfservo/experiment/Experiment.h>
#include <tfservo/experiment/KeyConditions.h>
#include <tfservo/experiment/Plots.h>
#include <tfservo/record/RawlogWriter.h>
#include <tfservo/test/scratch.h>

#include <gtest/gtest.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/system/COutputLogger.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace tfservo;
using experiment::ExperimentConfig;
namespace fs = std::filesystem;

namespace
{
std::string shipped(const std::string& file) { return std::string(TFSERVO_SOURCE_DIR) + "/ini/" + file; }

/// A configuration the keys are changed in: a file and overrides.
struct Base
{
	std::string name, ini;
	std::vector<std::string> overrides;
};

/// An arm's file with its joint keys from its URDF (so that base_link and
/// urdf_file can change the joint count).
std::string armFile(const std::string& urdf)
{
	const fs::path path = tfservo::test::scratch("arm_" + urdf + ".ini");
	fs::create_directories(path.parent_path());
	std::ofstream(path) << "[experiment]\nname = arm\nmax_frames = 200\n"
						<< "[robot]\nmodel = urdf\nurdf_file = " << urdf << "\n"
						<< "[controller]\ndepth_m = 0.5\nsingularity_measure = manipulability\n"
						<< "[target]\npose = [0.08 -0.05 0.5 0 0 0]\npose_frame = camera_init\n";
	return path.string();
}

/// The cheap projection runs first: most keys find their witness there.
const std::vector<Base>& bases()
{
	static const std::vector<Base> list = [] {
		const std::string table1 = shipped("paper/table1_thresholds.ini");
		const std::vector<std::string> projection = {"features.source=projection", "experiment.max_frames=600"};
		auto with = [&](std::vector<std::string> more) {
			more.insert(more.begin(), projection.begin(), projection.end());
			return more;
		};
		return std::vector<Base>{
			{"table1", table1, projection},
			{"table1_none", shipped("paper/table1_none.ini"), projection},
			// Nothing draws the target.
			{"no_views", table1, with({"output.scene3d=false", "output.rawlog=false"})},
			{"sns", table1, with({"controller.limits=sns"})},
			{"moveit_servo", table1, with({"controller.limits=moveit_servo"})},
			{"marey", table1, with({"controller.secondary=marey", "controller.beta=0.4"})},
			{"large", table1, with({"controller.projection=large"})},
			{"adaptive", table1, with({"controller.gain=adaptive"})},
			{"velocity", table1, with({"controller.secondary=velocity"})},
			{"singularity", shipped("paper/table2_thresholds_singularity.ini"), projection},
			{"true_depth", table1, with({"controller.depth_source=true", "controller.depth_m=2"})},
			{"kalman", shipped("paper/tracking_kalman.ini"), projection},
			{"line", shipped("paper/line_thresholds.ini"), projection},
			{"corners", shipped("strategies/corners_large_marey.ini"), projection},
			{"random", table1,
			 with(
				 {"experiment.frame_drop_rate=0.3", "robot.joint_encoder_noise=[0.0001 0 0 0 0 0]",
				  "features.noise_px=0.5"})},
			{"dynamic", table1, {"features.source=projection", "experiment.max_frames=40", "robot.servo=dynamic"}},
			{"panda", armFile("panda.urdf"), {"features.source=projection"}},
			{"point_image", table1, {"experiment.max_frames=15", "camera.noise_std=2", "target.background=texture"}},
			{"line_image",
			 shipped("paper/line_thresholds.ini"),
			 {"experiment.max_frames=15", "output.images=external", "output.scene3d=false", "camera.noise_std=20",
			  "camera.blur_sigma_px=1.5"}},
			{"corners_image", shipped("strategies/corners_large_marey.ini"), {"experiment.max_frames=15"}},
		};
	}();
	return list;
}

/// Changes that a key's own values cannot make: text keys, and keys whose
/// change needs another key with it (the first override is the key's).
const std::map<std::string, std::vector<std::vector<std::string>>>& extraChanges()
{
	static const std::map<std::string, std::vector<std::vector<std::string>>> changes = {
		{"experiment.name", {{"experiment.name=renamed"}}},
		{"experiment.description", {{"experiment.description=another description"}}},
		{"robot.model",
		 {{"robot.model=urdf", "robot.urdf_file=ur5e.urdf", "controller.singularity_measure=manipulability"}}},
		{"robot.urdf_file", {{"robot.urdf_file=iiwa14.urdf"}, {"robot.urdf_file=ur5e.urdf"}}},
		{"robot.base_link", {{"robot.base_link=link1"}}},
		{"robot.camera_link", {{"robot.camera_link=flange"}}},
		{"target.tag_family", {{"target.tag_family=tag25h9"}}},
		{"target.motion_schedule", {{"target.motion_schedule=[0 0.01 0 0]"}}},
		{"features.desired", {{"features.desired=[0.05 0.05]"}}},
		{"features.line_min_length_px", {{"features.line_min_length_px=600"}}},
		{"controller.rank_threshold", {{"controller.rank_threshold=0.9"}}},
		{"controller.sns_margin", {{"controller.sns_margin=0.1"}}},
		// The gantry's J stays far below MoveIt's thresholds: lower them.
		{"controller.moveit_lower_singularity_threshold", {{"controller.moveit_lower_singularity_threshold=1.01"}}},
		{"controller.moveit_hard_stop_singularity_threshold",
		 {{"controller.moveit_hard_stop_singularity_threshold=2",
		   "controller.moveit_lower_singularity_threshold=1.01"}}},
		{"controller.moveit_leaving_singularity_threshold_multiplier",
		 {{"controller.moveit_leaving_singularity_threshold_multiplier=10",
		   "controller.moveit_lower_singularity_threshold=1.01"}}},
		{"output.plots", {{"output.plots=true"}}},
	};
	return changes;
}

/// Candidate new values of a key from its current text and what it accepts.
std::vector<std::string> valueCandidates(const std::string& now, const std::string& accepted)
{
	std::vector<std::string> out;
	auto add = [&](const std::string& v) {
		if (v != now && std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
	};
	if (accepted.find(" | ") != std::string::npos)
	{
		// A flag or an enum: every other word.
		std::string words = accepted;
		for (std::size_t start = 0; start <= words.size();)
		{
			const std::size_t bar = words.find(" | ", start);
			add(words.substr(start, bar == std::string::npos ? std::string::npos : bar - start));
			if (bar == std::string::npos) break;
			start = bar + 3;
		}
		return out;
	}
	const auto numbers = config::parseVector(now, 0);
	if (!numbers || numbers->empty()) return out;
	const bool scalar = numbers->size() == 1 && now.find('[') == std::string::npos;
	auto text = [&](const std::function<double(double, std::size_t)>& f) {
		std::vector<double> v = *numbers;
		for (std::size_t i = 0; i < v.size(); ++i) v[i] = f(v[i], i);
		return scalar ? config::formatDouble(v[0]) : config::formatVector(v.data(), v.size());
	};
	const std::vector<std::function<double(double)>> changes = {
		[](double x) { return x == 0 ? 0.5 : 2 * x; },
		[](double x) { return x == 0 ? 1 : x / 2; },
		[](double x) { return x + 1; },
		[](double x) { return x - 1; },
		[](double x) { return x == 0 ? 0.1 : 1.1 * x; },
		[](double x) { return x == 0 ? 0.01 : 0.9 * x; },
		[](double x) { return x == 0 ? 5 : 10 * x; },
		[](double x) { return x == 0 ? 0.05 : x / 10; },
		[](double x) { return x + 10; },
		[](double) { return 0; },
	};
	for (const auto& f : changes) add(text([&](double x, std::size_t) { return f(x); }));
	// One element at a time: some vectors must keep an order or a sign.
	for (const auto& f : changes)
		for (std::size_t i = 0; i < numbers->size() && !scalar; ++i)
			add(text([&](double x, std::size_t j) { return j == i ? f(x) : x; }));
	return out;
}

/// What a run recorded, part by part: path -> content (or its digest).
using Digest = std::map<std::string, std::string>;

/// The rawlog's observations without their time stamps and without the
/// comment (effective.ini, which records every key).
std::string rawlogObservations(const fs::path& rawlog)
{
	mrpt::io::CMemoryStream bytes;
	auto out = mrpt::serialization::archiveFrom(bytes);
	for (const auto& object : record::readRawlog(rawlog.string()))
	{
		if (std::dynamic_pointer_cast<mrpt::obs::CObservationComment>(object)) continue;
		if (auto obs = std::dynamic_pointer_cast<mrpt::obs::CObservation>(object)) obs->timestamp = {};
		out << *object;
	}
	return std::string(static_cast<const char*>(bytes.getRawBufferData()), bytes.getTotalBytesCount());
}

Digest digestOf(const fs::path& dir)
{
	Digest d;
	for (const auto& entry : fs::recursive_directory_iterator(dir))
	{
		if (!entry.is_regular_file()) continue;
		const std::string rel = fs::relative(entry.path(), dir).string();
		const std::string ext = entry.path().extension().string();
		// The record of the keys itself, gnuplot's log, and what gnuplot
		// draws from figures.gp (compared as the script).
		if (rel == "effective.ini" || rel == ".tfservo.lock" || rel == "plots/gnuplot.log" ||
			(rel.rfind("plots/", 0) == 0 && (ext == ".png" || ext == ".svg")))
		{
			d[rel] = "";
			continue;
		}
		std::string content;
		if (rel == "summary.json")
		{
			nlohmann::json j = nlohmann::json::parse(tfservo::test::readFile(entry.path()));
			j.erase("wall_time_s");
			content = j.dump();
		}
		else if (ext == ".rawlog")
			content = rawlogObservations(entry.path());
		else
			content = tfservo::test::readFile(entry.path());
		d[rel] = std::to_string(content.size()) + ":" + std::to_string(std::hash<std::string>{}(content));
	}
	return d;
}

/// The parts of two digests that differ.
std::string differences(const Digest& a, const Digest& b)
{
	std::set<std::string> parts;
	for (const auto& [k, v] : a)
		if (!b.count(k) || b.at(k) != v) parts.insert(k);
	for (const auto& [k, v] : b)
		if (!a.count(k)) parts.insert(k);
	std::string text;
	std::size_t shown = 0;
	for (const auto& p : parts)
		if (++shown <= 4) text += (text.empty() ? "" : ", ") + p;
	if (parts.size() > 4) text += " and " + std::to_string(parts.size() - 4) + " more";
	return text;
}

struct Outcome
{
	std::optional<ExperimentConfig> config;
	std::string refused;  ///< the ConfigError, when the change is refused
	Digest digest;
};

int run_count = 0;

Outcome runWith(const Base& base, const std::vector<std::string>& more)
{
	Outcome o;
	std::vector<std::string> overrides = base.overrides;
	overrides.insert(overrides.end(), more.begin(), more.end());
	try
	{
		o.config = ExperimentConfig::load(base.ini, overrides);
	}
	catch (const config::ConfigError& e)
	{
		o.refused = e.what();
		return o;
	}
	const fs::path dir = tfservo::test::scratch("key_effects_run");
	fs::remove_all(dir);
	mrpt::system::COutputLogger log("test");
	log.setMinLoggingLevel(mrpt::system::LVL_ERROR);
	experiment::Experiment(*o.config).run(dir.string(), nullptr, log);
	// As every command and the Python package draw them after a run.
	if (o.config->output.plots) experiment::plotRun(dir.string());
	++run_count;
	o.digest = digestOf(dir);
	return o;
}

struct Key
{
	std::string section, key, accepted;
	std::string name() const { return section + "." + key; }
};

std::vector<Key> schemaKeys()
{
	std::vector<Key> keys;
	const ExperimentConfig defaults;
	ExperimentConfig::forEachSection(defaults, [&](const auto&, const auto& schema) {
		for (const config::KeyDoc& d : schema.docs()) keys.push_back({schema.section(), d.key, d.accepted});
	});
	return keys;
}

/// The changes to try of `key` in `config`: the extra ones, then its values'.
std::vector<std::vector<std::string>> changesOf(const Key& key, const ExperimentConfig& config)
{
	std::vector<std::vector<std::string>> out;
	if (const auto extra = extraChanges().find(key.name()); extra != extraChanges().end()) out = extra->second;
	for (const auto& v : valueCandidates(config.value(key.section, key.key).value_or(""), key.accepted))
		out.push_back({key.name() + "=" + v});
	return out;
}

/// Keys that accept one value: there is nothing to change.
const std::map<std::string, const char*> kOneValue = {
	{"target.tag_family", "one family is drawn and detected, tag36h11"}};

bool isUnrecorded(const Key& key)
{
	const auto& u = experiment::unrecordedKeys();
	return std::any_of(u.begin(), u.end(), [&](const auto& k) { return key.section == k.section && key.key == k.key; });
}

/// The warnings of `key`, each naming it in its line.
int warningsOf(const ExperimentConfig& c, const Key& key)
{
	const std::string tag = "[" + key.section + "] " + key.key + " = '";
	return static_cast<int>(std::count_if(c.warnings.begin(), c.warnings.end(), [&](const auto& w) {
		return w.section == key.section && w.key == key.key && w.text.find(tag) != std::string::npos;
	}));
}

std::string joined(const std::vector<std::string>& v)
{
	std::string t;
	for (const auto& s : v) t += (t.empty() ? "" : " ") + s;
	return t;
}

std::string joined(const std::vector<experiment::KeyWarning>& v)
{
	std::string t;
	for (const auto& w : v) t += (t.empty() ? "" : "\n") + w.text;
	return t;
}
}  // namespace

TEST(KeyEffects, EveryKeyActsWhereItIsSaidToAndNowhereElse)
{
	const std::vector<Key> keys = schemaKeys();
	ASSERT_GT(keys.size(), 100u);

	// Each base as it is: its outputs, and no warning of its own.
	std::vector<Outcome> base_runs;
	for (const Base& b : bases())
	{
		base_runs.push_back(runWith(b, {}));
		ASSERT_TRUE(base_runs.back().config) << b.name << ": " << base_runs.back().refused;
		EXPECT_EQ(joined(base_runs.back().config->warnings), "") << b.name;
	}
	// The outputs are the configuration's: the same run twice is the same.
	EXPECT_EQ(differences(runWith(bases()[0], {}).digest, base_runs[0].digest), "");

	struct Row
	{
		std::string acts, inert, refused;
	};
	std::map<std::string, Row> table;
	for (const Key& key : keys)
	{
		SCOPED_TRACE(key.name());
		Row& row = table[key.name()];
		bool witnessed = false;
		for (std::size_t b = 0; b < bases().size(); ++b)
		{
			const Base& base = bases()[b];
			const ExperimentConfig& config = *base_runs[b].config;
			const auto why = experiment::inertReason(config, key.section, key.key);
			const bool unrecorded = isUnrecorded(key);
			if (!why && !unrecorded && witnessed) continue;
			// A few values each: the first that changes anything is the witness.
			const auto changes = changesOf(key, config);
			for (std::size_t i = 0; i < std::min<std::size_t>(changes.size(), 12); ++i)
			{
				const auto& change = changes[i];
				// A change of several keys: against the others alone.
				if (change.size() > 1 && (why || unrecorded)) continue;
				const Outcome changed = runWith(base, change);
				if (!changed.config)
				{
					if (row.refused.empty()) row.refused = base.name + ": " + changed.refused;
					continue;
				}
				Outcome reference;
				if (change.size() > 1) reference = runWith(base, {change.begin() + 1, change.end()});
				const Digest& before = reference.config ? reference.digest : base_runs[b].digest;
				const std::string diff = differences(changed.digest, before);
				if (why || unrecorded)
				{
					// Said to have no effect here: none, and one warning (none
					// for a key that records nothing by design).
					EXPECT_EQ(diff, "") << base.name << ": " << joined(change) << " changed the run, yet " << key.name()
										<< (unrecorded ? " is unrecorded" : " has no effect " + *why);
					// (A value that asks for what happens anyway, images = none
					// with no image, is no mistake to warn of.)
					const bool still_inert = experiment::inertReason(*changed.config, key.section, key.key).has_value();
					EXPECT_EQ(warningsOf(*changed.config, key), still_inert ? 1 : 0)
						<< base.name << ": " << joined(change) << "\n"
						<< joined(changed.config->warnings);
					if (why && row.inert.find(*why) == std::string::npos)
						row.inert += (row.inert.empty() ? "" : "; ") + base.name + ": " + *why;
					break;	// one changed value per base where it is inert
				}
				EXPECT_EQ(warningsOf(*changed.config, key), 0) << base.name << ": " << joined(change);
				if (!diff.empty())
				{
					witnessed = true;
					row.acts = base.name + ": " + joined(change) + " (" + diff + ")";
					break;
				}
			}
		}
		if (isUnrecorded(key)) continue;
		if (const auto one = kOneValue.find(key.name()); one != kOneValue.end())
		{
			EXPECT_FALSE(witnessed);
			row.acts = std::string("one value: ") + one->second;
			continue;
		}
		EXPECT_TRUE(witnessed) << key.name()
							   << " changed no output in any base where it is said to act: a key that does nothing, "
								  "or a base or a change (extraChanges) this test lacks; refused: "
							   << row.refused;
	}

	std::ofstream md("key_effects.md");
	md << "| key | acts (base: change, outputs that differ) | no effect (base: why) | refused (base: message) |\n"
	   << "| --- | --- | --- | --- |\n";
	int acting = 0, inert = 0, refused = 0;
	for (const Key& key : keys)
	{
		const Row& r = table[key.name()];
		acting += !r.acts.empty();
		inert += !r.inert.empty();
		refused += !r.refused.empty();
		std::string unrecorded;
		for (const auto& u : experiment::unrecordedKeys())
			if (key.section == u.section && key.key == u.key) unrecorded = std::string("never: ") + u.why;
		md << "| `" << key.name() << "` | " << (unrecorded.empty() ? r.acts : unrecorded) << " | " << r.inert << " | "
		   << r.refused << " |\n";
	}
	md << "\n"
	   << keys.size() << " keys: " << acting << " act, " << inert << " have no effect somewhere (warned), " << refused
	   << " are refused somewhere, " << experiment::unrecordedKeys().size() << " record nothing; " << run_count
	   << " runs.\n";
	std::printf(
		"%zu keys: %d act, %d have no effect somewhere, %d refused somewhere; %d runs; table in key_effects.md\n",
		keys.size(), acting, inert, refused, run_count);
}

TEST(KeyEffects, NoShippedExperimentFileWarns)
{
	for (const auto& entry : fs::recursive_directory_iterator(std::string(TFSERVO_SOURCE_DIR) + "/ini"))
	{
		if (entry.path().extension() != ".ini" || entry.path().parent_path().filename() == "campaigns") continue;
		SCOPED_TRACE(entry.path().string());
		const config::ConfigText text = config::ConfigText::fromFile(entry.path().string());
		if (!text.keyExists("experiment", "name")) continue;  // an arm's [robot] alone
		EXPECT_EQ(joined(ExperimentConfig::load(entry.path().string()).warnings), "");
	}
}

TEST(KeyEffects, AWarningNamesTheFileTheOverrideAndWhereTheKeyActs)
{
	const std::string file = shipped("paper/table1_thresholds.ini");
	const ExperimentConfig c = ExperimentConfig::load(file, {"controller.sns_ddq_max=[2 2 2 90 90 90]"});
	ASSERT_EQ(c.warnings.size(), 1u);
	EXPECT_EQ(
		c.warnings[0].text,
		file +
			" (--set controller.sns_ddq_max=[2 2 2 90 90 90]): [controller] sns_ddq_max = '[2 2 2 90 90 "
			"90]' has no effect with limits = soft (it acts with limits = sns)");
	// Its default, written out (as effective.ini does), is no mistake.
	EXPECT_TRUE(ExperimentConfig::load(file, {"controller.sns_ddq_max=[1 1 1 180 180 180]"}).warnings.empty());
	EXPECT_TRUE(ExperimentConfig::load(file, {"controller.limits=sns", "controller.sns_ddq_max=[2 2 2 90 90 90]"})
					.warnings.empty());
}
