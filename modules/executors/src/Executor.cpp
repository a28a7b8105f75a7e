#include "tfservo/executors/Executor.h"

#include <tfservo/config/ConfigError.h>
#include <tfservo/executors/LocalExecutor.h>
#include <tfservo/executors/SlurmExecutor.h>

#include <algorithm>
#include <stdexcept>

namespace tfservo::executors
{
namespace
{
std::vector<ExecutorEntry>& registry()
{
	static std::vector<ExecutorEntry> entries = {localExecutorEntry(), workersExecutorEntry(), slurmExecutorEntry()};
	return entries;
}

}  // namespace

void registerExecutor(ExecutorEntry entry)
{
	for (const auto& e : registry())
		if (e.name == entry.name) throw std::logic_error("registerExecutor: backend " + entry.name + " exists already");
	registry().push_back(std::move(entry));
}

const std::vector<ExecutorEntry>& executorRegistry() { return registry(); }

std::string backendsTaking(const std::string& option)
{
	std::string list;
	for (const auto& entry : registry())
		for (const auto& o : entry.options)
			if (o.name == option) list += (list.empty() ? "--backend " : " or --backend ") + entry.name;
	return list;
}

std::string executorNames()
{
	std::string names;
	for (const auto& entry : registry()) names += (names.empty() ? "" : "|") + entry.name;
	return names;
}

const ExecutorEntry& findExecutor(const std::string& name)
{
	for (const auto& entry : registry())
		if (entry.name == name) return entry;
	throw config::ConfigError("--backend", "", "", name, "one of " + executorNames());
}

std::unique_ptr<Executor> makeExecutor(const std::string& name, const ExecutorSettings& settings)
{
	const ExecutorEntry& entry = findExecutor(name);
	for (const auto& [option, values] : settings)
	{
		const auto own = std::find_if(
			entry.options.begin(), entry.options.end(), [&](const ExecutorOption& o) { return o.name == option; });
		if (own == entry.options.end())
		{
			const std::string others = backendsTaking(option);
			throw config::ConfigError(
				"--" + option, "", "", "",
				others.empty() ? "no such option (the options of --backend " + name + ": see --help)"
							   : "with " + others + " only (here --backend " + name + ")");
		}
		if (own->value.empty() && (values.size() != 1 || (values[0] != "true" && values[0] != "false")))
			throw config::ConfigError(
				"--" + option, "", "", values.empty() ? "" : values[0], "a switch: true or false");
		if (!own->value.empty() && !own->repeated && values.size() != 1)
		{
			std::string given;
			for (const auto& v : values) given += (given.empty() ? "" : " ") + v;
			throw config::ConfigError("--" + option, "", "", given, "one " + own->value + ", given once");
		}
	}
	return entry.make(settings);
}

std::string settingValue(const ExecutorSettings& settings, const std::string& name, const std::string& absent)
{
	const auto it = settings.find(name);
	return it == settings.end() || it->second.empty() ? absent : it->second.back();
}

std::vector<std::string> settingValues(const ExecutorSettings& settings, const std::string& name)
{
	const auto it = settings.find(name);
	return it == settings.end() ? std::vector<std::string>{} : it->second;
}

bool settingSwitch(const ExecutorSettings& settings, const std::string& name)
{
	return settingValue(settings, name, "false") != "false";
}

}  // namespace tfservo::executors
