#include <mrpt/config/CConfigFileMemory.h>
#include <tfservo/config/readers.h>
#include <tfservo/vision/CameraOptions.h>

#include <cmath>
#include <ostream>

namespace tfservo::vision
{
mrpt::img::TCamera CameraOptions::toTCamera() const
{
	mrpt::img::TCamera cam;
	cam.ncols = static_cast<uint32_t>(intrinsics.width);
	cam.nrows = static_cast<uint32_t>(intrinsics.height);
	cam.setIntrinsicParamsFromValues(
		intrinsics.fx, intrinsics.fy, intrinsics.cx, intrinsics.cy);
	cam.distortion = mrpt::img::DistortionModel::none;
	return cam;
}

const std::vector<std::string>& CameraOptions::keys()
{
	static const std::vector<std::string> k = {
		"resolution", "cx", "cy", "fx", "fy", "noise_std", "blur_sigma_px"};
	return k;
}

void CameraOptions::loadFromConfigFile(
	const mrpt::config::CConfigFileBase& source, const std::string& section)
{
	using namespace config;
	requireKnownKeys(source, section, keys());

	CameraOptions o;
	const Intrinsics& d = intrinsics;
	const std::vector<double> res = readVector(
		source, section, "resolution",
		{static_cast<double>(d.width), static_cast<double>(d.height)}, 2);
	for (double v : res)
		if (!(v >= 1 && v <= 1 << 16 && v == std::floor(v)))
			throw ConfigError(
				sourceName(source), section, "resolution",
				rawValue(source, section, "resolution").value_or(""),
				"2 positive integers [width height] (px)");
	o.intrinsics.width = static_cast<int>(res[0]);
	o.intrinsics.height = static_cast<int>(res[1]);
	o.intrinsics.cx = readDouble(source, section, "cx", d.cx);
	o.intrinsics.cy = readDouble(source, section, "cy", d.cy);
	o.intrinsics.fx = readDouble(source, section, "fx", d.fx, Range::positive());
	o.intrinsics.fy = readDouble(source, section, "fy", d.fy, Range::positive());
	o.noise_std = readDouble(
		source, section, "noise_std", noise_std, Range::closed(0, 100));
	o.blur_sigma_px = readDouble(
		source, section, "blur_sigma_px", blur_sigma_px, Range::closed(0, 20));
	*this = o;
}

void CameraOptions::saveToConfigFile(
	mrpt::config::CConfigFileBase& target, const std::string& section) const
{
	using config::formatDouble;
	using config::writeValue;
	const double res[2] = {
		static_cast<double>(intrinsics.width),
		static_cast<double>(intrinsics.height)};
	writeValue(target, section, "resolution", config::formatVector(res, 2), "width height (px)");
	writeValue(target, section, "cx", formatDouble(intrinsics.cx), "principal point (px)");
	writeValue(target, section, "cy", formatDouble(intrinsics.cy), "px");
	writeValue(target, section, "fx", formatDouble(intrinsics.fx), "focal length (px)");
	writeValue(target, section, "fy", formatDouble(intrinsics.fy), "px");
	writeValue(target, section, "noise_std", formatDouble(noise_std), "Gaussian pixel noise (grey levels)");
	writeValue(target, section, "blur_sigma_px", formatDouble(blur_sigma_px), "Gaussian blur (px), 0 = none");
}

void CameraOptions::dumpToTextStream(std::ostream& out) const
{
	out << config::sectionText(*this, "camera");
}

}  // namespace tfservo::vision
