#pragma once
/// The live window of tfservo-run --gui: an mrpt::gui::CDisplayWindow3D
/// with the run's 3D scene (RunScene), updated every frame, and the camera
/// image with its overlay in a corner viewport, paced at the frame period
/// times 1 / speed (speed 0: as fast as it draws). Closing the window or
/// pressing ESC asks the run to stop. The window is the module
/// libtfservo_gui.so (LiveWindow.h), loaded by the first LiveView.

#include <tfservo/viz/FrameView.h>

#include <chrono>
#include <memory>
#include <string>

namespace tfservo::viz
{
class LiveView
{
   public:
	/// Why no window can be opened (DISPLAY unset, or its X server does not
	/// let this process in within kDisplayWait_s); empty when one can. Loads
	/// the module.
	static std::string displayProblem();

	/// How long an X server that does not answer yet is asked again: one
	/// started by a script (xvfb-run) may not be listening yet.
	static constexpr double kDisplayWait_s = 2.0;

	/// Opens the window; throws std::runtime_error without a display or
	/// without the module.
	LiveView(const RunSetup& setup, double speed);
	~LiveView();
	LiveView(const LiveView&) = delete;
	LiveView& operator=(const LiveView&) = delete;

	/// Shows the frame once its time has come; false once the user closed
	/// the window or pressed ESC (then the run should stop).
	bool show(const FrameView& view);
	/// Whether the user closed the window or pressed ESC in it.
	bool closed();
	/// After the run: keeps the window until the user closes it or presses
	/// ESC (at once if that already happened).
	void waitUntilClosed();

   private:
	struct Impl;
	std::unique_ptr<Impl> impl_;
};

}  // namespace tfservo::viz
