#include "tfservo/vision/CameraOptions.h"

namespace tfservo::vision
{
Intrinsics CameraOptions::controllerIntrinsics() const
{
	Intrinsics K = intrinsics;
	K.fx *= 1 + controller_intrinsics_error[0];
	K.fy *= 1 + controller_intrinsics_error[1];
	K.cx += controller_intrinsics_error[2];
	K.cy += controller_intrinsics_error[3];
	return K;
}

mrpt::img::TCamera CameraOptions::toTCamera() const
{
	mrpt::img::TCamera cam;
	cam.ncols = static_cast<uint32_t>(intrinsics.width);
	cam.nrows = static_cast<uint32_t>(intrinsics.height);
	cam.setIntrinsicParamsFromValues(intrinsics.fx, intrinsics.fy, intrinsics.cx, intrinsics.cy);
	cam.distortion = mrpt::img::DistortionModel::none;
	return cam;
}

}  // namespace tfservo::vision
