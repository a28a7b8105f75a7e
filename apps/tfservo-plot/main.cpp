/// tfservo-plot: the figures of a run folder, drawn with gnuplot.

#include <tfservo/apps/Plots.h>
#include <tfservo/apps/cli.h>

#include <iostream>

int main(int argc, char** argv)
{
	return tfservo::apps::guardedMain("tfservo-plot", [&] {
		TCLAP::CmdLine cmd(
			"Draw the figures of a tfservo run (error, h_s, normalized joint "
			"positions, q5, joint velocities, image path) as PNG and SVG in "
			"RUN_DIR/plots/, with gnuplot",
			' ', tfservo::apps::version());
		TCLAP::UnlabeledValueArg<std::string> run_dir(
			"run", "a tfservo-run output folder", true, "", "RUN_DIR", cmd);
		TCLAP::ValueArg<std::string> gnuplot(
			"g", "gnuplot", "the gnuplot executable (default: gnuplot on PATH)", false,
			"gnuplot", "PATH", cmd);
		tfservo::apps::parseCommandLine(cmd, argc, const_cast<const char**>(argv));
		for (const auto& f : tfservo::apps::plotRun(run_dir.getValue(), gnuplot.getValue()))
			std::cout << f << "\n";
		return 0;
	});
}
