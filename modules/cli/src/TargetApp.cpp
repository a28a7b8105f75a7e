#include "tfservo/cli/TargetApp.h"

#include <tfservo/config/ConfigError.h>
#include <tfservo/config/ConfigText.h>
#include <tfservo/config/paths.h>
#include <tfservo/core/units.h>
#include <tfservo/core/version.h>
#include <tfservo/record/atomic_file.h>
#include <tfservo/vision/VisionSchema.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "CommandLine.h"

namespace tfservo::cli
{
void TargetApp::initialize(int argc, const char** argv)
{
	TCLAP::CmdLine cmd(
		"Write a tfservo target (an AprilTag of any id, from libapriltag's own code bitmap, or the line stripe) "
		"as SVG and PDF at its physical size, with its quiet zone, a cut line and a 100 mm scale bar, to print "
		"at 100 % and point a real camera at. The target is the [target] section of --from EXPERIMENT.ini "
		"(defaults: an 80 mm tag36h11 id 0), then the options below, which override its keys",
		' ', kVersion);
	TCLAP::ValueArg<std::string> from(
		"f", "from",
		"experiment INI file whose [target] is drawn (a relative path not found here is looked up in the "
		"shipped ini/ folder, e.g. paper/line_thresholds.ini)",
		false, "", "EXPERIMENT.ini", cmd);
	TCLAP::ValueArg<std::string> type(
		"t", "type", "target.type: point (an AprilTag) | line (a stripe)", false, "", "TYPE", cmd);
	TCLAP::ValueArg<std::string> family("", "family", "target.tag_family (tag36h11)", false, "", "FAMILY", cmd);
	TCLAP::ValueArg<std::string> id(
		"i", "id", "target.tag_id: the tag's id in its family (tag36h11: 0 to 586)", false, "", "N", cmd);
	TCLAP::ValueArg<std::string> size(
		"s", "size-m", "target.size_m: outer side of the tag's black border, in m (0.08: an 80 mm tag)", false, "", "M",
		cmd);
	TCLAP::ValueArg<std::string> width(
		"", "line-width-m", "target.line_width_m: the stripe's width, in m", false, "", "M", cmd);
	TCLAP::ValueArg<double> length(
		"", "line-length-m", "the printed stripe's length, in m (default 0.15)", false, 0.15, "M", cmd);
	TCLAP::ValueArg<std::string> page(
		"p", "page", "page size: a4 | letter | fit (the drawing and a 10 mm margin); default a4", false, "a4", "PAGE",
		cmd);
	TCLAP::ValueArg<std::string> out(
		"o", "out", "output files PREFIX.svg and PREFIX.pdf (default: tag36h11-<id>-<size>mm or line-<width>mm, here)",
		false, "", "PREFIX", cmd);
	parseCommandLine(cmd, argc, argv);

	// The options are [target] keys: they go through the section's schema,
	// as the file does, and its errors name them.
	auto file = from.isSet() ? config::ConfigText::fromFile(config::resolveIniFile(from.getValue()).string())
							 : config::ConfigText::fromText("", "command line");
	for (const auto& [arg, key] :
		 {std::pair{&type, "type"},
		  {&family, "tag_family"},
		  {&id, "tag_id"},
		  {&size, "size_m"},
		  {&width, "line_width_m"}})
		if (arg->isSet()) file.applyOverride(std::string("target.") + key + "=" + arg->getValue());
	vision::targetSchema().load(target_, file);

	render::PrintOptions print;
	const auto page_size = fromString<render::PageSize>(page.getValue());
	if (!page_size)
		throw config::ConfigError(
			"command line", "", "--page", page.getValue(), "one of " + enumChoices<render::PageSize>());
	print.page = *page_size;
	// A printable stripe: the drawing's numbers stay short and exact.
	constexpr double kMinLength = 0.01, kMaxLength = 10;
	if (!(length.getValue() >= kMinLength && length.getValue() <= kMaxLength))
		throw config::ConfigError(
			"command line", "", "--line-length-m", formatDouble(length.getValue()),
			"a length in [" + formatDouble(kMinLength) + ", " + formatDouble(kMaxLength) + "] (m)");
	print.line_length_m = length.getValue();

	try
	{
		drawing_ = render::printableTarget(target_, print);
	}
	catch (const std::invalid_argument& e)
	{
		throw config::ConfigError(
			"command line", "", "--page", page.getValue(),
			std::string("a page the target fits on: ") + e.what() + " (try --page fit)");
	}
	auto mm = [](double m) {
		char buf[32];
		std::snprintf(buf, sizeof(buf), "%gmm", m * 1e3);
		return std::string(buf);
	};
	const bool line = target_.type == vision::TargetType::Line;
	prefix_ = out.getValue();
	// "adir/" would write the hidden adir/.svg and adir/.pdf.
	const std::string last = std::filesystem::path(prefix_).filename().string();
	if (out.isSet() && (last.empty() || last == "." || last == ".."))
		throw config::ConfigError(
			"command line", "", "--out", prefix_, "a file name prefix (PREFIX.svg, PREFIX.pdf), not a folder");
	if (prefix_.empty())
		prefix_ = line ? "line-" + mm(target_.line_width_m)
					   : target_.tag_family + "-" + std::to_string(target_.tag_id) + "-" + mm(target_.size_m);
}

int TargetApp::run()
{
	const std::string title = target_.type == vision::TargetType::Line
								  ? "tfservo line target"
								  : "tfservo target " + target_.tag_family + " id " + std::to_string(target_.tag_id);
	record::writeFileAtomically(prefix_ + ".svg", render::svgDocument(drawing_, title));
	record::writeFileAtomically(prefix_ + ".pdf", render::pdfDocument(drawing_, title));
	std::cout << prefix_ << ".svg\n" << prefix_ << ".pdf\n";
	return 0;
}

}  // namespace tfservo::cli
