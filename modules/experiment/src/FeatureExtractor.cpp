#include "tfservo/experiment/FeatureExtractor.h"

#include <tfservo/core/random.h>
#include <tfservo/vision/projection.h>

namespace tfservo::experiment
{
using vision::CameraOptions;
using vision::FeatureMeasurement;
using vision::FeatureOptions;
using vision::FeatureSource;
using vision::Intrinsics;
using vision::LineDetector;
using vision::TagDetector;
using vision::TargetOptions;
using vision::TargetType;

FeatureExtractor::FeatureExtractor(
	const CameraOptions& camera, const TargetOptions& target, const FeatureOptions& features, std::uint64_t seed)
	: target_(target),
	  features_(features),
	  scene_(camera, target, seed),
	  unwrap_(features.desiredFeature(TargetType::Line).y()),
	  controller_K_(camera.controllerIntrinsics()),
	  controller_K_differs_(camera.controller_intrinsics_error != Eigen::Vector4d::Zero()),
	  pixel_noise_(seededStream(seed, 0xf0u))
{
	if (features_.source != FeatureSource::Image) return;
	if (isTag(target_.type))
		tag_ = std::make_unique<TagDetector>(features_, target_.tag_family, target_.tag_id, camera.intrinsics);
	else
		line_ = std::make_unique<LineDetector>(features_);
}

void FeatureExtractor::reset()
{
	if (tag_) tag_->reset();
	if (line_) line_->reset();
	unwrap_.reset();
}

const FeatureMeasurement& FeatureExtractor::measure(const Eigen::Isometry3d& cMt)
{
	const Intrinsics& K = scene_.intrinsics();
	const bool point = isTag(target_.type);
	if (features_.source == FeatureSource::Projection)
		m_ = point ? projectPoint(cMt, target_.size_m, K) : projectLine(cMt, K, features_.line_min_length_px);
	else
	{
		scene_.render(cMt, image_);
		m_ = FeatureMeasurement();
		fillTruth(cMt, target_.type, m_, target_.size_m);
		if (point)
			tag_->detect(image_, m_);
		else if (const auto l = line_->detect(image_))
		{
			m_.found = true;
			m_.s = normalizedFromPixelLine(*l, K);
		}
	}
	if (point)
	{
		if (m_.found) controllerView(m_);
	}
	else if (m_.found)
	{
		if (controller_K_differs_) m_.s = normalizedFromPixelLine(pixelLineFromNormalized(m_.s, K), controller_K_);
		m_.s = unwrap_.apply(m_.s);
		m_.s_px = pixelRhoTheta(m_.s, controller_K_);
	}
	else
		unwrap_.reset();
	return m_;
}

void FeatureExtractor::controllerView(FeatureMeasurement& m)
{
	if (features_.noise_px > 0)
	{
		// On the pixels the task reads: the centre, or the four corners.
		std::normal_distribution<double> noise(0.0, features_.noise_px);
		if (target_.type == TargetType::Corners)
			for (auto& corner : m.corners_px) corner += Eigen::Vector2d(noise(pixel_noise_), noise(pixel_noise_));
		else
			m.s_px += Eigen::Vector2d(noise(pixel_noise_), noise(pixel_noise_));
	}
	else if (!controller_K_differs_)
		return;
	m.s = controller_K_.normalized(m.s_px);
	for (std::size_t i = 0; i < m.corners.size(); ++i) m.corners[i] = controller_K_.normalized(m.corners_px[i]);
}

}  // namespace tfservo::experiment
