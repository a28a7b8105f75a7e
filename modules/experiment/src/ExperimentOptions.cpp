#include "tfservo/experiment/ExperimentOptions.h"

#include <cctype>

namespace tfservo::experiment
{
namespace
{
using config::field;
using config::Range;
namespace units = config::units;
}  // namespace

bool isValidName(const std::string& name)
{
	if (name.empty() || name.size() > kMaxNameLength || name == "." || name == "..") return false;
	for (const char c : name)
		if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') return false;
	return true;
}

std::string validNameExpected()
{
	return "a name of 1 to " + std::to_string(kMaxNameLength) +
		   " letters, digits, '_', '-' or '.' (it names the output folder)";
}

const config::Schema<ExperimentOptions>& experimentSchema()
{
	return config::schemaOnce<ExperimentOptions>("experiment", [](config::Schema<ExperimentOptions>& s) {
		using E = ExperimentOptions;
		s.text("name", field(&E::name), "names the output folder and the rawlog", isValidName, validNameExpected());
		s.text("description", field(&E::description), "one line, copied to the summary");
		s.number(
			"frame_period_s", field(&E::frame_period_s), "one control iteration per video frame (paper: 25 Hz)",
			Range{0.0, kMaxFramePeriod_s, true, false}, units::s);
		s.integer(
			"max_frames", field(&E::max_frames), "the run ends with status max_frames after this many frames",
			Range{1.0, std::nullopt});
		s.number(
			"stop_error_px", field(&E::stop_error_px),
			"converged below: point |P - Pd| in pixels; line |rho - rho*| * fx", Range::positive(), units::px);
		s.number(
			"stop_error_theta_deg", field(&E::stop_error_theta_rad), "line only: and |theta - theta*| below this",
			Range::positive(), units::deg);
		s.integer(
			"lost_frames_max", field(&E::lost_frames_max),
			"the target lost longer than this many frames: status target_lost", Range::nonNegative());
		s.integer("seed", field(&E::seed), "image noise, background texture, frame drops", Range::nonNegative());
		s.integer(
			"latency_frames", field(&E::latency_frames),
			"the command computed at frame k acts from frame k + latency_frames (0: at once; the commands in flight "
			"are held in memory)",
			Range::closed(0, kMaxLatencyFrames));
		s.check("latency_frames", [](const E& o) -> std::optional<std::string> {
			if (o.latency_frames < o.max_frames) return std::nullopt;
			return "fewer frames than max_frames = " + std::to_string(o.max_frames) + " (no command would ever act)";
		});
		s.number(
			"frame_drop_rate", field(&E::frame_drop_rate),
			"the probability that a frame's image is lost: the detector sees nothing on it (seeded)",
			Range{0.0, 1.0, false, true});
	});
}

const config::Schema<OutputOptions>& outputSchema()
{
	return config::schemaOnce<OutputOptions>("output", [](config::Schema<OutputOptions>& s) {
		using O = OutputOptions;
		s.flag("rawlog", field(&O::rawlog), "<name>.rawlog, MRPT observations-only, gzip");
		s.choice("images", field(&O::images), "camera images in the rawlog, as PNG files in <name>_Images/, or none");
		s.integer(
			"images_every", field(&O::images_every), "record the image of one frame in N", Range{1.0, std::nullopt});
		s.flag(
			"overlay", field(&O::overlay),
			"recorded images in colour with the current (green) and desired (red) features, the error and a legend; "
			"the detectors see the clean image");
		s.flag("csv", field(&O::csv), "trace.csv, one row per frame");
		s.flag("plots", field(&O::plots), "the run's figures in plots/ at its end (gnuplot)");
		s.flag(
			"scene3d", field(&O::scene3d), "<name>.3Dscene: workspace, camera path and frames, target (SceneViewer3D)");
		s.check("plots", [](const O& o) -> std::optional<std::string> {
			if (!o.plots || o.csv) return std::nullopt;
			return "plots = false when csv = false (the figures are drawn from trace.csv)";
		});
	});
}

}  // namespace tfservo::experiment
