#pragma once
/// Where each key of an experiment file acts. Most keys act in every
/// configuration; the others only where other keys make them part of the
/// run: sns_ddq_max with limits = sns, [kalman] with target_motion = kalman,
/// the detectors' keys with features from images, ... A key that differs
/// from its default where it has no effect is reported in one line
/// (ExperimentConfig::warnings), never silently kept; and a few keys never
/// change what a run records, by design (unrecordedKeys: the detector's
/// thread count). tests/experiment/test_key_effects.cpp holds the table
/// against the runs: where it says a key acts, a changed value changes the
/// run's outputs; where it says not, they stay the same.

#include <tfservo/config/ConfigText.h>

#include <optional>
#include <string>
#include <vector>

namespace tfservo::experiment
{
struct ExperimentConfig;

/// Why `section.key` has no effect in the configuration `c`, as "with
/// limits = soft (it acts with limits = sns)"; nullopt where it acts.
std::optional<std::string> inertReason(const ExperimentConfig& c, const std::string& section, const std::string& key);

/// A key that changes no output of a run, whatever its value, and why.
struct UnrecordedKey
{
	const char* section;
	const char* key;
	const char* why;
};
const std::vector<UnrecordedKey>& unrecordedKeys();

/// A key set where it has no effect, and the line that says so.
struct KeyWarning
{
	std::string section, key;
	/// "FILE: [section] key = 'value' has no effect with ...", FILE naming
	/// the `--set` that set it, if one did.
	std::string text;
};

/// Every key that `text` (the file of `c`, `overrides` applied: section.key=
/// value) sets to another value than its default where it has no effect.
std::vector<KeyWarning> inertKeyWarnings(
	const ExperimentConfig& c, const config::ConfigText& text, const std::vector<std::string>& overrides = {});

/// Whether `section.key` of `c` differs from its default and acts: a
/// campaign's key that acts in one of its runs is no mistake where another
/// run switches it off (the base's beta in the runs without a secondary
/// task).
bool actsAsSet(const ExperimentConfig& c, const std::string& section, const std::string& key);

}  // namespace tfservo::experiment
