#include "tfservo/experiment/RunSummary.h"

#include <tfservo/experiment/ExperimentConfig.h>
#include <tfservo/record/JsonWriter.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace tfservo::experiment
{
nlohmann::ordered_json jointValuesJson(const JointVectorX& q, const JointUnits& units)
{
	const JointVectorX d = units.toDisplay(q);
	nlohmann::ordered_json o;
	o["si"] = std::vector<double>(q.data(), q.data() + q.size());
	o["mm_deg"] = std::vector<double>(d.data(), d.data() + d.size());
	return o;
}

nlohmann::ordered_json summaryJson(const RunSummary& s, const ExperimentConfig& c)
{
	nlohmann::ordered_json o;
	o["name"] = s.name;
	o["description"] = c.experiment.description;
	o["status"] = toString(s.status);
	o["frames"] = s.frames;
	o["final_err_px"] = s.final_err_px;
	o["q_init"] = jointValuesJson(s.q_init, c.robot.units);
	o["q_final"] = jointValuesJson(s.q_final, c.robot.units);
	o["joints_at_limit"] = s.joints_at_limit;
	o["min_limit_margin"] = s.min_limit_margin;
	o["mean_err_moving_px"] = s.mean_err_moving_px;
	o["feature_source"] = vision::toString(c.features.source);
	o["secondary"] = control::toString(c.controller.jointLimitAvoidance());
	// Only for an arm: the gantry's summaries keep their bytes.
	if (const auto robot = c.robot.recordedName())
	{
		o["robot"] = *robot;
		std::vector<std::string> names;
		for (int i = 0; i < c.robot.joints(); ++i) names.push_back(c.robot.jointName(i));
		o["joints"] = names;
	}
	// Only for a run with perturbations: the ideal runs' summaries keep their bytes.
	if (const auto perturbations = c.perturbations(); !perturbations.empty())
	{
		nlohmann::ordered_json p;
		for (const auto& [key, value] : perturbations) p[key] = value;
		o["perturbations"] = p;
	}
	// Only where there is one (limits = sns): the other summaries keep their bytes.
	if (std::isfinite(s.task_scale_min)) o["task_scale_min"] = s.task_scale_min;
	o["wall_time_s"] = s.wall_time_s;
	if (s.status == RunStatus::Error) o["error"] = s.error;
	return o;
}

RunSummary summaryFromJson(const nlohmann::json& json)
{
	RunSummary r;
	auto member = [&](const char* key) -> const nlohmann::json* {
		const auto it = json.find(key);
		return it == json.end() ? nullptr : &*it;
	};
	auto number = [&](const char* key) {
		const auto* v = member(key);
		return v && v->is_number() ? v->get<double>() : kUnknown;
	};
	auto text = [&](const char* key) {
		const auto* v = member(key);
		return v && v->is_string() ? v->get<std::string>() : std::string();
	};
	auto joints = [&](const char* key) {
		JointVectorX q;
		const auto* v = member(key);
		if (!v || !v->is_object() || !v->contains("si") || !(*v)["si"].is_array()) return q;
		const auto& si = (*v)["si"];
		if (si.empty() || si.size() > static_cast<std::size_t>(kMaxJoints)) return q;
		q.setConstant(static_cast<int>(si.size()), kUnknown);
		for (int i = 0; i < q.size(); ++i)
			if (si[static_cast<std::size_t>(i)].is_number()) q[i] = si[static_cast<std::size_t>(i)].get<double>();
		return q;
	};
	r.name = text("name");
	r.status = fromString<RunStatus>(text("status")).value_or(RunStatus::Error);
	const auto* frames = member("frames");
	r.frames = frames && frames->is_number_integer() ? frames->get<int>() : 0;
	r.final_err_px = number("final_err_px");
	r.q_init = joints("q_init");
	r.q_final = joints("q_final");
	if (const auto* list = member("joints_at_limit"); list && list->is_array())
		for (const auto& j : *list)
			if (j.is_number_integer()) r.joints_at_limit.push_back(j.get<int>());
	r.min_limit_margin = number("min_limit_margin");
	r.mean_err_moving_px = number("mean_err_moving_px");
	r.task_scale_min = number("task_scale_min");
	r.wall_time_s = number("wall_time_s");
	r.error = text("error");
	return r;
}

void writeSummary(const RunSummary& s, const ExperimentConfig& c, const std::string& path)
{
	record::writeJsonFile(summaryJson(s, c), path);
}

RunSummary readSummary(const std::filesystem::path& summary_json)
{
	std::ifstream in(summary_json);
	std::ostringstream text;
	text << in.rdbuf();
	const auto json = nlohmann::json::parse(text.str(), nullptr, false);
	if (json.is_object()) return summaryFromJson(json);
	RunSummary r;
	r.error = summary_json.string() + ": not a JSON object";
	return r;
}

void writeErrorSummary(const std::filesystem::path& dir, const std::string& name, const std::string& error)
{
	std::filesystem::create_directories(dir);
	nlohmann::ordered_json o;
	o["name"] = name;
	o["status"] = toString(RunStatus::Error);
	o["error"] = error;
	record::writeJsonFile(o, (dir / "summary.json").string());
}

}  // namespace tfservo::experiment
