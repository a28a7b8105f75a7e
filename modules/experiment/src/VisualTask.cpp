#include "tfservo/experiment/VisualTask.h"

#include <tfservo/experiment/ExperimentConfig.h>

#include <algorithm>
#include <cmath>

namespace tfservo::experiment
{
namespace
{
/// What the tasks share: s*, the controller's intrinsics, the depth scale.
class ImageTask : public VisualTask
{
   public:
	ImageTask(const ExperimentConfig& c, control::TaskVector s_star)
		: s_star_(std::move(s_star)), K_(c.camera.controllerIntrinsics()), depth_scale_(c.controller.depth_scale)
	{}
	const control::TaskVector& desired() const override { return s_star_; }
	control::TaskVector recorded(const vision::FeatureMeasurement& m) const override { return m.s; }
	void imageError(FrameRecord& f) const override
	{
		// The largest |P - Pd| of the points, in pixels.
		f.err_px = std::hypot(K_.fx * f.error[0], K_.fy * f.error[1]);
		for (int i = 2; i + 1 < f.error.size(); i += 2)
			f.err_px = std::max(f.err_px, std::hypot(K_.fx * f.error[i], K_.fy * f.error[i + 1]));
	}

   protected:
	control::TaskVector s_star_;
	vision::Intrinsics K_;
	/// Every depth the controller is given, off by this factor.
	double depth_scale_;
};

/// The tag's centre; with depth_source = true the controller takes the
/// scene's depth, for the goal too (the file gives none).
class PointTask final : public ImageTask
{
   public:
	explicit PointTask(const ExperimentConfig& c) : ImageTask(c, c.features.desiredFeature(vision::TargetType::Point))
	{}
	void build(const vision::FeatureMeasurement& m, control::Task& task) const override
	{
		task.clear();
		task.add(control::Feature::point(m.s, s_star_, depth_scale_ * m.depth_m, depth_scale_ * m.depth_m));
	}
};

/// A line (rho, theta) and its plane; the error rho in pixels, theta apart.
class LineTask final : public ImageTask
{
   public:
	explicit LineTask(const ExperimentConfig& c) : ImageTask(c, c.features.desiredFeature(vision::TargetType::Line)) {}
	void build(const vision::FeatureMeasurement& m, control::Task& task) const override
	{
		task.clear();
		const Eigen::Vector4d plane(m.plane[0], m.plane[1], m.plane[2], depth_scale_ * m.plane[3]);
		task.add(control::Feature::line(m.s, s_star_, plane, plane));
	}
	void imageError(FrameRecord& f) const override
	{
		f.err_px = std::abs(f.error[0]) * K_.fx;
		f.err_theta_rad = std::abs(f.error[1]);
	}
};

/// The tag's four corners (6 DOF); a goal's depth the file does not give
/// (desired rather than desired_pose) is the current one.
class CornersTask final : public ImageTask
{
   public:
	explicit CornersTask(const ExperimentConfig& c) : CornersTask(c, c.features.desiredCorners(c.target.size_m)) {}
	void build(const vision::FeatureMeasurement& m, control::Task& task) const override
	{
		task.clear();
		for (int i = 0; i < 4; ++i)
		{
			const double Z = m.corner_depth_m[i], Z_star = corners_.depth_m[i];
			task.add(control::Feature::point(
				m.corners[i], corners_.s[i], depth_scale_ * Z, depth_scale_ * (std::isnan(Z_star) ? Z : Z_star)));
		}
	}
	control::TaskVector recorded(const vision::FeatureMeasurement& m) const override
	{
		control::TaskVector s(8);
		for (int i = 0; i < 4; ++i) s.segment<2>(2 * i) = m.corners[i];
		return s;
	}

   private:
	CornersTask(const ExperimentConfig& c, const vision::FeatureOptions::Corners& corners)
		: ImageTask(c, stacked(corners)), corners_(corners)
	{}
	static control::TaskVector stacked(const vision::FeatureOptions::Corners& corners)
	{
		control::TaskVector s(8);
		for (int i = 0; i < 4; ++i) s.segment<2>(2 * i) = corners.s[i];
		return s;
	}
	vision::FeatureOptions::Corners corners_;
};
}  // namespace

std::unique_ptr<VisualTask> makeVisualTask(const ExperimentConfig& c)
{
	switch (c.target.type)
	{
		case vision::TargetType::Line: return std::make_unique<LineTask>(c);
		case vision::TargetType::Corners: return std::make_unique<CornersTask>(c);
		case vision::TargetType::Point: break;
	}
	return std::make_unique<PointTask>(c);
}

}  // namespace tfservo::experiment
