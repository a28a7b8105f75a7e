/// libtfservo_gui.so: the one file that uses mrpt::gui (LiveWindow.h).

#include <tfservo/viz/LiveWindow.h>

#include <X11/Xlib.h>
#include <mrpt/gui/CDisplayWindow3D.h>

namespace
{
class MrptLiveWindow : public tfservo::viz::LiveWindow
{
   public:
	MrptLiveWindow(const char* title, unsigned width, unsigned height)
		: window_(mrpt::gui::CDisplayWindow3D::Create(title, width, height))
	{}
	mrpt::opengl::COpenGLScene::Ptr& lockScene() override { return window_->get3DSceneAndLock(); }
	void unlockScene() override { window_->unlockAccess3DScene(); }
	void repaint() override { window_->forceRepaint(); }
	void setView(const mrpt::math::TPoint3D& p, float distance, float azimuth_deg, float elevation_deg) override
	{
		window_->setCameraPointingToPoint(p.x, p.y, p.z);
		window_->setCameraZoom(distance);
		window_->setCameraAzimuthDeg(azimuth_deg);
		window_->setCameraElevationDeg(elevation_deg);
	}
	bool closed() override
	{
		if (!window_->isOpen())
			closed_ = true;
		else if (window_->keyHit() && window_->getPushedKey() == mrpt::gui::MRPTK_ESCAPE)
			closed_ = true;
		return closed_;
	}

   private:
	mrpt::gui::CDisplayWindow3D::Ptr window_;
	bool closed_ = false;
};
}  // namespace

extern "C" __attribute__((visibility("default"))) bool tfservo_display_opens()
{
	Display* display = XOpenDisplay(nullptr);
	if (display) XCloseDisplay(display);
	return display != nullptr;
}

extern "C" __attribute__((visibility("default"))) tfservo::viz::LiveWindow* tfservo_open_live_window(
	const char* title, unsigned width, unsigned height)
{
	return new MrptLiveWindow(title, width, height);
}
