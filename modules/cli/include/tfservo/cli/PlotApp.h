#pragma once
/// tfservo-plot as a class: the figures of a run folder, drawn with gnuplot.
///   tfservo-plot RUN_DIR [--gnuplot PATH]

#include <tfservo/cli/App.h>

#include <string>

namespace tfservo::cli
{
class PlotApp : public Command
{
   public:
	void initialize(int argc, const char** argv) override;
	/// Draws the figures and prints their files; 0.
	int run() override;

   private:
	std::string run_dir_, gnuplot_;
};

}  // namespace tfservo::cli
