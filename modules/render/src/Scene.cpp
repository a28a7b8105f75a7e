#include "tfservo/render/Scene.h"

#include <tfservo/render/StripeRaster.h>
#include <tfservo/render/TagRaster.h>

#include <opencv2/imgproc.hpp>

namespace tfservo::render
{
cv::Mat backgroundImage(const vision::Intrinsics& K, const vision::TargetOptions& target, std::uint64_t seed)
{
	cv::Mat background(K.height, K.width, CV_8UC1);
	if (target.background == vision::Background::Uniform)
	{
		background.setTo(cv::Scalar(target.background_grey));
		return background;
	}
	// Its own generator, so that the noise sequence does not depend on it.
	cv::RNG texture_rng(seed ^ 0x9e3779b97f4a7c15ULL);
	cv::Mat coarse(K.height / 16 + 2, K.width / 16 + 2, CV_32F), fine;
	texture_rng.fill(coarse, cv::RNG::UNIFORM, -40.0, 40.0);
	cv::resize(coarse, fine, cv::Size(K.width, K.height), 0, 0, cv::INTER_CUBIC);
	fine.convertTo(background, CV_8U, 1.0, target.background_grey);
	return background;
}

Scene::Scene(const vision::CameraOptions& camera, const vision::TargetOptions& target, std::uint64_t seed)
	: camera_(camera),
	  target_(target),
	  face_(target),
	  background_(backgroundImage(camera.intrinsics, target, seed)),
	  noise_(camera.noise_std, seed)
{}

void Scene::render(const Eigen::Isometry3d& cMt, cv::Mat& image)
{
	background_.copyTo(image);
	if (vision::isTag(target_.type))
		TagRaster(face_, camera_.intrinsics, cMt).draw(background_, image, corner_rows_);
	else
		drawStripe(camera_.intrinsics, target_, cMt, image);
	if (camera_.gain != 1 || camera_.offset != 0) image.convertTo(image, -1, camera_.gain, camera_.offset);
	if (camera_.blur_sigma_px > 0) cv::GaussianBlur(image, image, cv::Size(0, 0), camera_.blur_sigma_px);
	noise_.add(image);
}

}  // namespace tfservo::render
