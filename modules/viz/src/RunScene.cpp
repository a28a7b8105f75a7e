#include "tfservo/viz/RunScene.h"

#include <tfservo/record/RawlogWriter.h>
#include <tfservo/record/atomic_file.h>
#include <tfservo/record/gzip.h>

#include <mrpt/img/color_maps.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/opengl/CBox.h>
#include <mrpt/opengl/CCamera.h>
#include <mrpt/opengl/CFrustum.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/opengl/CText.h>
#include <mrpt/opengl/CTexturedPlane.h>
#include <mrpt/opengl/stock_objects.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <stdexcept>

namespace tfservo::viz
{
namespace
{
using namespace mrpt::opengl;

mrpt::math::TPoint3D point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

CBox::Ptr box(const char* name, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const mrpt::img::TColor& c)
{
	auto b = CBox::Create(point(lo), point(hi), true, 1.5f);
	b->setName(name);
	b->setColor_u8(c);
	b->setBoxBorderColor(c);  // what the wireframe is drawn with
	return b;
}

/// A camera: its axes, its frustum (far plane 0.15 m ahead) and a label.
CSetOfObjects::Ptr cameraObject(
	const char* name, const char* label, const mrpt::img::TCamera& K, const mrpt::img::TColor& c)
{
	auto cam = CSetOfObjects::Create();
	cam->setName(name);
	cam->insert(stock_objects::CornerXYZSimple(0.08f, 2.0f));
	auto frustum = CFrustum::Create(K, 0.15 / K.fx());
	frustum->setColor_u8(c);
	frustum->setLineWidth(2);
	cam->insert(frustum);
	auto text = CText::Create(label);
	text->setColor_u8(c);
	text->setLocation(0.02, 0.02, -0.02);
	cam->insert(text);
	return cam;
}

void setPose(CRenderizable& o, const Eigen::Isometry3d& pose) { o.setPose(record::toCPose3D(pose)); }

template <class T>
T& named(COpenGLScene& scene, const char* name)
{
	auto o = std::dynamic_pointer_cast<T>(scene.getByName(name));
	if (!o) throw std::logic_error(std::string("RunScene: no object ") + name + " of the expected class");
	return *o;
}

void fillPath(CSetOfObjects& path, const std::vector<Eigen::Vector3d>& p)
{
	path.clear();
	const int segments = static_cast<int>(p.size()) - 1;
	const int pieces = std::min(segments, RunScene::kPathColours);
	for (int i = 0; i < pieces; ++i)
	{
		// Equal shares of the frames, hence of the time (one frame period each).
		const int from = segments * i / pieces, to = segments * (i + 1) / pieces;
		auto lines = CSetOfLines::Create();
		for (int k = from; k < to; ++k) lines->appendLine(point(p[k]), point(p[k + 1]));
		float r, g, b;
		mrpt::img::colormap(mrpt::img::cmJET, (i + 0.5f) / pieces, r, g, b);
		lines->setColor(r, g, b);
		lines->setLineWidth(3);
		path.insert(lines);
	}
}
}  // namespace

RunScene::RunScene(const RunSetup& setup) : setup_(setup), sheet_(render::TargetFace(setup.target).sheet())
{
	for (const auto& seg : setup_.target.motion_schedule)
		if (seg.v_mps.norm() > 0) target_moves_ = true;
	if (setup_.arm)
	{
		arm_.emplace(*setup_.arm, setup_.camera_mount);
		arm_drawing_.emplace(*setup_.arm);
	}
	camera_path_.reserve(setup_.max_frames);
	if (target_moves_) target_path_.reserve(setup_.max_frames);
}

void RunScene::Path::reserve(int frames) { points_.reserve(std::clamp(frames, 1, kMaxPathPoints) + 1); }

void RunScene::Path::add(const Eigen::Vector3d& p)
{
	if (newest_off_stride_) points_.pop_back();
	newest_off_stride_ = frames_++ % stride_ != 0;
	points_.push_back(p);
	if (newest_off_stride_ || static_cast<int>(points_.size()) < kMaxPathPoints) return;
	// Full: the even points stay (every 2 stride frames), the newest after them.
	for (std::size_t k = 0; 2 * k < points_.size(); ++k) points_[k] = points_[2 * k];
	points_.resize((points_.size() + 1) / 2);
	stride_ *= 2;
	points_.push_back(p);
	newest_off_stride_ = true;
}

void RunScene::addFrame(const FrameRecord& f)
{
	if (frames_++ == 0)
	{
		fMc_first_ = f.fMc;
		q_first_ = f.q;
	}
	fMc_last_ = f.fMc;
	q_last_ = f.q;
	fMt_last_ = f.fMt;
	camera_path_.add(f.fMc.translation());
	if (target_moves_) target_path_.add(f.fMt.translation());
}

mrpt::math::TPoint3D RunScene::lookAt() const
{
	// Between the first camera and the target, where the servo happens; in
	// the display frame (the gantry's base y and z flipped, build()).
	const Eigen::Vector3d p = 0.5 * (fMc_first_.translation() + fMt_last_.translation());
	if (setup_.arm) return {p.x(), p.y(), p.z()};
	return {p.x(), -p.y(), -p.z()};
}

COpenGLScene::Ptr RunScene::build() const
{
	if (frames_ == 0) throw std::logic_error("RunScene::build: no frame");
	auto scene = COpenGLScene::Create();
	auto base = CSetOfObjects::Create();
	base->setName("base");
	// The Afma6 base has z down; a URDF base has z up already.
	if (!setup_.arm) base->setPose(mrpt::poses::CPose3D(0, 0, 0, 0, 0, M_PI));
	auto world = stock_objects::CornerXYZSimple(0.25f, 3.0f);
	world->setName("world_frame");
	base->insert(world);

	if (const auto& w = setup_.workspace) base->insert(box("workspace", w->min(), w->max(), {150, 150, 150}));
	if (const auto& a = setup_.activation_box) base->insert(box("activation_box", a->min(), a->max(), {255, 150, 0}));

	const mrpt::img::TCamera K = setup_.camera.toTCamera();
	base->insert(cameraObject("camera_start", "start", K, {0, 120, 255}));
	base->insert(cameraObject("camera_end", "end", K, {255, 40, 40}));
	auto path = CSetOfObjects::Create();
	path->setName("camera_path");
	base->insert(path);

	auto target = CTexturedPlane::Create(
		-0.5 * sheet_.width_m, 0.5 * sheet_.width_m, -0.5 * sheet_.height_m, 0.5 * sheet_.height_m);
	target->setName("target");
	target->assignImage(mrpt::img::CImage(sheet_.grey, mrpt::img::DEEP_COPY));
	base->insert(target);
	if (target_moves_)
	{
		auto tpath = CSetOfLines::Create();
		tpath->setName("target_path");
		tpath->setColor_u8(mrpt::img::TColor(200, 0, 200));
		tpath->setLineWidth(2);
		base->insert(tpath);
	}
	if (arm_drawing_)
	{
		// The opaque arm first: a transparent object drawn before it would
		// hide it behind its depth.
		base->insert(arm_drawing_->build("arm", 1.0f));
		base->insert(arm_drawing_->build("arm_start", kGhostAlpha));
	}
	scene->insert(base);
	// SceneViewer3D starts from the scene's CCamera: the whole workspace in view.
	auto view = CCamera::Create();
	view->setPointingAt(lookAt());
	view->setZoomDistance(kViewDistance);
	view->setAzimuthDegrees(kViewAzimuthDeg);
	view->setElevationDegrees(kViewElevationDeg);
	scene->insert(view);
	update(*scene);
	return scene;
}

void RunScene::update(COpenGLScene& scene) const
{
	setPose(named<CSetOfObjects>(scene, "camera_start"), fMc_first_);
	setPose(named<CSetOfObjects>(scene, "camera_end"), fMc_last_);
	fillPath(named<CSetOfObjects>(scene, "camera_path"), camera_path_.points());
	setPose(named<CTexturedPlane>(scene, "target"), fMt_last_);
	if (target_moves_)
	{
		auto& tpath = named<CSetOfLines>(scene, "target_path");
		tpath.clear();
		const std::vector<Eigen::Vector3d>& p = target_path_.points();
		for (std::size_t k = 1; k < p.size(); ++k) tpath.appendLine(point(p[k - 1]), point(p[k]));
	}
	if (arm_drawing_)
	{
		arm_drawing_->place(named<CSetOfObjects>(scene, "arm_start"), arm_->bodyPoses(q_first_));
		arm_drawing_->place(named<CSetOfObjects>(scene, "arm"), arm_->bodyPoses(q_last_));
	}
}

std::vector<std::string> RunScene::warnings() const
{
	return arm_drawing_ ? arm_drawing_->warnings() : std::vector<std::string>();
}

void RunScene::save(const std::string& path) const
{
	const auto scene = build();
	mrpt::io::CMemoryStream buffer;
	auto archive = mrpt::serialization::archiveFrom(buffer);
	archive << *scene;
	std::string gz;
	try
	{
		gz = record::gzipped(buffer.getRawBufferData(), buffer.getTotalBytesCount(), 1);
	}
	catch (const std::runtime_error& e)
	{
		throw std::runtime_error(path + ": cannot compress the 3D scene (" + e.what() + ")");
	}
	record::writeFileAtomically(path, gz);
}

}  // namespace tfservo::viz
