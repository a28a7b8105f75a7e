#pragma once
/// The window LiveView draws into, behind the C entry point of the module
/// libtfservo_gui.so (mrpt::gui::CDisplayWindow3D), which LiveView loads
/// with dlopen on `tfservo-run --gui` only: mrpt-gui pulls in wxWidgets,
/// GTK and Qt, whose loading would otherwise cost every start of every
/// tfservo command (about 45 % more start-up CPU time, docs/performance.md).

#include <mrpt/math/TPoint3D.h>
#include <mrpt/opengl/COpenGLScene.h>

namespace tfservo::viz
{
class LiveWindow
{
   public:
	virtual ~LiveWindow() = default;
	/// The scene shown; the window does not draw it until unlockScene().
	virtual mrpt::opengl::COpenGLScene::Ptr& lockScene() = 0;
	virtual void unlockScene() = 0;
	virtual void repaint() = 0;
	/// The view: the point looked at, its distance and direction.
	virtual void setView(
		const mrpt::math::TPoint3D& look_at, float distance, float azimuth_deg, float elevation_deg) = 0;
	/// Whether the user closed the window or pressed ESC in it (once true,
	/// true for good).
	virtual bool closed() = 0;
};

/// The module's entry point, `tfservo_open_live_window`: a new window of
/// `width` x `height` pixels (the caller owns it).
using OpenLiveWindow = LiveWindow* (*)(const char* title, unsigned width, unsigned height);
/// Its `tfservo_display_opens`: whether the X display of DISPLAY opens
/// (GTK, without one, prints its error and the window never comes).
using DisplayOpens = bool (*)();

}  // namespace tfservo::viz
