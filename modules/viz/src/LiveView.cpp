#include "tfservo/viz/LiveView.h"

#include <tfservo/core/units.h>
#include <tfservo/viz/LiveWindow.h>
#include <tfservo/viz/Overlay.h>
#include <tfservo/viz/RunScene.h>

#include <dlfcn.h>
#include <mrpt/opengl/COpenGLViewport.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <thread>

namespace tfservo::viz
{
namespace
{
constexpr unsigned kWidth = 1200, kHeight = 800;  ///< the window's first size (px)

/// libtfservo_gui.so: the build tree's (binaries run from the build tree),
/// else the installed one; a plain string in the binary, which the
/// packaging test finds there.
const char* guiModulePath()
{
#ifdef TFSERVO_GUI_MODULE_BUILD
	if (std::filesystem::exists(TFSERVO_GUI_MODULE_BUILD)) return TFSERVO_GUI_MODULE_BUILD;
#endif
	return TFSERVO_GUI_MODULE_INSTALL;
}

/// The module's entry point `name`; the module is loaded once per process
/// and never unloaded (wxWidgets does not survive being unloaded).
template <class Entry>
Entry guiEntry(const char* name)
{
	static void* const module = [] {
		const char* path = guiModulePath();
		void* m = dlopen(path, RTLD_NOW | RTLD_LOCAL);
		if (!m) throw std::runtime_error(std::string("--gui: cannot load ") + path + ": " + dlerror());
		return m;
	}();
	auto* entry = reinterpret_cast<Entry>(dlsym(module, name));
	if (!entry) throw std::runtime_error(std::string("--gui: ") + guiModulePath() + " has no " + name);
	return entry;
}
}  // namespace

std::string LiveView::displayProblem()
{
	const char* display = std::getenv("DISPLAY");
	if (!display || !*display) return "DISPLAY is not set: under ssh use -X, headless use xvfb-run";
	const auto opens = guiEntry<DisplayOpens>("tfservo_display_opens");
	const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(kDisplayWait_s);
	while (!opens())
	{
		if (std::chrono::steady_clock::now() >= deadline)
			return std::string("DISPLAY=") + display + " does not open within " + formatDouble(kDisplayWait_s) +
				   " s: no X server answers there or it refuses this user; headless use xvfb-run";
		std::this_thread::sleep_for(std::chrono::milliseconds(100));
	}
	return "";
}

struct LiveView::Impl
{
	Impl(const RunSetup& s, double x) : setup(s), speed(x) {}

	RunSetup setup;
	double speed;
	RunScene run_scene{setup};
	OverlayPainter painter{setup};
	std::unique_ptr<LiveWindow> window;
	bool built = false;
	/// Wall time and run time of the first frame shown: frame t is due at
	/// start + (t - t0) / speed.
	std::chrono::steady_clock::time_point start;
	double t0 = 0;
};

LiveView::LiveView(const RunSetup& setup, double speed) : impl_(std::make_unique<Impl>(setup, speed))
{
	// wxWidgets aborts the process without a display; say why instead.
	if (const std::string problem = displayProblem(); !problem.empty())
		throw std::runtime_error("--gui needs a display: " + problem);
	impl_->window.reset(
		guiEntry<OpenLiveWindow>("tfservo_open_live_window")(("tfservo-run: " + setup.name).c_str(), kWidth, kHeight));
}

LiveView::~LiveView() = default;

bool LiveView::closed() { return impl_->window->closed(); }

bool LiveView::show(const FrameView& view)
{
	Impl& d = *impl_;
	if (closed()) return false;
	const FrameRecord& f = view.frame;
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
	const cv::Mat& image = d.painter.draw(view);
	{
		auto& scene = d.window->lockScene();
		if (!d.built)
		{
			scene = d.run_scene.build();
			d.window->setView(
				d.run_scene.lookAt(), RunScene::kViewDistance, RunScene::kViewAzimuthDeg, RunScene::kViewElevationDeg);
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
		d.window->unlockScene();
	}
	d.window->repaint();
	return !closed();
}

void LiveView::waitUntilClosed()
{
	while (!closed()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

}  // namespace tfservo::viz
