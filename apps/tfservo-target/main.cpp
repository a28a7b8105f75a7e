/// tfservo-target: the target of an experiment ([target]), or one given by
/// its options, as SVG and PDF at its physical size, to print.

#include <tfservo/apps/cli.h>
#include <tfservo/config/ConfigError.h>
#include <tfservo/config/ConfigText.h>
#include <tfservo/config/paths.h>
#include <tfservo/record/atomic_file.h>
#include <tfservo/vision/PrintableTarget.h>
#include <tfservo/vision/VisionSchema.h>

#include <tfservo/core/units.h>

#include <cstdio>
#include <iostream>

using namespace tfservo;

int main(int argc, char** argv)
{
	return apps::guardedMain("tfservo-target", [&] {
		TCLAP::CmdLine cmd(
			"Write a tfservo target (an AprilTag of any id, from libapriltag's own code bitmap, or the line stripe) "
			"as SVG and PDF at its physical size, with its quiet zone, a cut line and a 100 mm scale bar, to print "
			"at 100 % and point a real camera at. The target is the [target] section of --from EXPERIMENT.ini "
			"(defaults: an 80 mm tag36h11 id 0), then the options below, which override its keys",
			' ', apps::version());
		TCLAP::ValueArg<std::string> from(
			"f", "from",
			"experiment INI file whose [target] is drawn (a relative path not found here is looked up in the "
			"shipped ini/ folder, e.g. paper/line_thresholds.ini)",
			false, "", "EXPERIMENT.ini", cmd);
		TCLAP::ValueArg<std::string> type("t", "type", "target.type: point (an AprilTag) | line (a stripe)", false, "", "TYPE", cmd);
		TCLAP::ValueArg<std::string> family("", "family", "target.tag_family (tag36h11)", false, "", "FAMILY", cmd);
		TCLAP::ValueArg<std::string> id("i", "id", "target.tag_id: the tag's id in its family (tag36h11: 0 to 586)", false, "", "N", cmd);
		TCLAP::ValueArg<std::string> size("s", "size-m", "target.size_m: outer side of the tag's black border, in m (0.08: an 80 mm tag)", false, "", "M", cmd);
		TCLAP::ValueArg<std::string> width("", "line-width-m", "target.line_width_m: the stripe's width, in m", false, "", "M", cmd);
		TCLAP::ValueArg<double> length("", "line-length-m", "the printed stripe's length, in m (default 0.15)", false, 0.15, "M", cmd);
		TCLAP::ValueArg<std::string> page("p", "page", "page size: a4 | letter | fit (the drawing and a 10 mm margin); default a4", false, "a4", "PAGE", cmd);
		TCLAP::ValueArg<std::string> out(
			"o", "out", "output files PREFIX.svg and PREFIX.pdf (default: tag36h11-<id>-<size>mm or line-<width>mm, here)",
			false, "", "PREFIX", cmd);
		apps::parseCommandLine(cmd, argc, const_cast<const char**>(argv));

		// The options are [target] keys: they go through the section's schema,
		// as the file does, and its errors name them.
		auto file = from.isSet() ? config::ConfigText::fromFile(config::resolveIniFile(from.getValue()).string())
								 : config::ConfigText::fromText("", "command line");
		for (const auto& [arg, key] :
			 {std::pair{&type, "type"}, {&family, "tag_family"}, {&id, "tag_id"}, {&size, "size_m"}, {&width, "line_width_m"}})
			if (arg->isSet()) file.applyOverride(std::string("target.") + key + "=" + arg->getValue());
		vision::TargetOptions target;
		vision::targetSchema().load(target, file);

		vision::PrintOptions print;
		const auto page_size = fromString<vision::PageSize>(page.getValue());
		if (!page_size)
			throw config::ConfigError("command line", "", "--page", page.getValue(), "one of " + enumChoices<vision::PageSize>());
		print.page = *page_size;
		if (!(length.getValue() > 0))
			throw config::ConfigError("command line", "", "--line-length-m", formatDouble(length.getValue()), "a length > 0 (m)");
		print.line_length_m = length.getValue();

		vision::Drawing drawing;
		try
		{
			drawing = vision::printableTarget(target, print);
		}
		catch (const std::invalid_argument& e)
		{
			throw config::ConfigError("command line", "", "--page", page.getValue(), std::string("a page the target fits on: ") + e.what() + " (try --page fit)");
		}
		const bool line = target.type == vision::TargetType::Line;
		auto mm = [](double m) {
			char buf[32];
			std::snprintf(buf, sizeof(buf), "%gmm", m * 1e3);
			return std::string(buf);
		};
		std::string prefix = out.getValue();
		if (prefix.empty())
			prefix = line ? "line-" + mm(target.line_width_m)
						  : target.tag_family + "-" + std::to_string(target.tag_id) + "-" + mm(target.size_m);
		const std::string title = line ? "tfservo line target" : "tfservo target " + target.tag_family + " id " + std::to_string(target.tag_id);
		record::writeFileAtomically(prefix + ".svg", vision::svgDocument(drawing, title));
		record::writeFileAtomically(prefix + ".pdf", vision::pdfDocument(drawing, title));
		std::cout << prefix << ".svg\n"
				  << prefix << ".pdf\n";
		return 0;
	});
}
