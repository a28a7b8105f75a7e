#include <mrpt/gui/CDisplayWindow3D.h>
#include <mrpt/opengl/COpenGLViewport.h>
#include <tfservo/viz/LiveView.h>
#include <tfservo/viz/Overlay.h>
#include <tfservo/viz/RunScene.h>

#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace tfservo::viz
{
namespace
{
constexpr unsigned kWidth = 1200, kHeight = 800;  ///< the window's first size (px)
}

struct LiveView::Impl
{
	Impl(const RunSetup& s, double x) : setup(s), speed(x) {}

	RunSetup setup;
	double speed;
	RunScene run_scene{setup};
	OverlayPainter painter{setup};
	mrpt::gui::CDisplayWindow3D::Ptr window;
	bool built = false, closed = false;
	/// Wall time and run time of the first frame shown: frame t is due at
	/// start + (t - t0) / speed.
	std::chrono::steady_clock::time_point start;
	double t0 = 0;
};

LiveView::LiveView(const RunSetup& setup, double speed) : impl_(std::make_unique<Impl>(setup, speed))
{
	// wxWidgets aborts the process without a display; say why instead.
	const char* display = std::getenv("DISPLAY");
	if (!display || !*display)
		throw std::runtime_error("--gui needs a display (DISPLAY is not set; under ssh use -X, headless use xvfb-run)");
	impl_->window = mrpt::gui::CDisplayWindow3D::Create("tfservo-run: " + setup.name, kWidth, kHeight);
	impl_->window->setCameraAzimuthDeg(RunScene::kViewAzimuthDeg);
	impl_->window->setCameraElevationDeg(RunScene::kViewElevationDeg);
	impl_->window->setCameraZoom(RunScene::kViewDistance);
}

LiveView::~LiveView() = default;

bool LiveView::closed()
{
	auto& w = *impl_->window;
	if (!w.isOpen())
		impl_->closed = true;
	else if (w.keyHit() && w.getPushedKey() == mrpt::gui::MRPTK_ESCAPE)
		impl_->closed = true;
	return impl_->closed;
}

bool LiveView::show(const FrameSnapshot& f)
{
	Impl& d = *impl_;
	if (closed()) return false;
	d.run_scene.addFrame(f);
	if (!d.built)
	{
		d.start = std::chrono::steady_clock::now();
		d.t0 = f.t;
	}
	else if (d.speed > 0)
		std::this_thread::sleep_until(
			d.start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
						  std::chrono::duration<double>((f.t - d.t0) / d.speed)));
	const cv::Mat& image = d.painter.draw(f);
	{
		auto& scene = d.window->get3DSceneAndLock();
		if (!d.built)
		{
			scene = d.run_scene.build();
			const auto p = d.run_scene.lookAt();
			d.window->setCameraPointingToPoint(p.x, p.y, p.z);
			auto view = scene->createViewport("camera_image");
			// Bottom right, keeping the image's aspect ratio: 40 % of the
			// window's height.
			const double h = 0.4, w = h * image.cols / image.rows * kHeight / kWidth;
			view->setViewportPosition(1.0 - w, 0.0, w, h);
			view->setBorderSize(2);
			d.built = true;
		}
		else
			d.run_scene.update(*scene);
		scene->getViewport("camera_image")->setImageView(mrpt::img::CImage(image, mrpt::img::DEEP_COPY));
		d.window->unlockAccess3DScene();
	}
	d.window->forceRepaint();
	return !closed();
}

void LiveView::waitUntilClosed()
{
	while (!closed()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

}  // namespace tfservo::viz
