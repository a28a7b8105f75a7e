#pragma once
/// tfservo-target as a class: the target of an experiment ([target]), or
/// one given by its options, as SVG and PDF at its physical size, to print.
///   tfservo-target [--from EXPERIMENT.ini] [--type point|line] [--id N]
///                  [--size-m M] [--line-width-m M] [--page a4|letter|fit]
///                  [--out PREFIX]

#include <tfservo/cli/App.h>
#include <tfservo/render/PrintableTarget.h>
#include <tfservo/vision/TargetOptions.h>

#include <string>

namespace tfservo::cli
{
class TargetApp : public Command
{
   public:
	void initialize(int argc, const char** argv) override;
	/// Writes PREFIX.svg and PREFIX.pdf and prints their names; 0.
	int run() override;

   private:
	vision::TargetOptions target_;
	render::Drawing drawing_;
	std::string prefix_;
};

}  // namespace tfservo::cli
