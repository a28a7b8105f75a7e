#include "tfservo/record/RawlogWriter.h"

#include <tfservo/record/atomic_file.h>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationImage.h>
#include <mrpt/obs/CObservationRawDAQ.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/serialization/CArchive.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>

namespace tfservo::record
{
namespace fs = std::filesystem;

mrpt::poses::CPose3D toCPose3D(const Eigen::Isometry3d& pose)
{
	mrpt::math::CMatrixDouble44 m;
	for (int r = 0; r < 4; ++r)
		for (int c = 0; c < 4; ++c) m(r, c) = pose.matrix()(r, c);
	return mrpt::poses::CPose3D(m);
}

namespace
{
std::vector<double> toStd(const FeatureVector& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

mrpt::obs::CObservationRawDAQ daq(
	const char* label, mrpt::Clock::time_point stamp, std::vector<double> in, std::vector<double> out = {})
{
	mrpt::obs::CObservationRawDAQ o;
	o.sensorLabel = label;
	o.timestamp = stamp;
	o.AIN_channel_count = static_cast<uint16_t>(in.size());
	o.AIN_double = std::move(in);
	o.AOUT_double = std::move(out);
	return o;
}
}  // namespace

RawlogWriter::RawlogWriter(const std::string& rawlog_path, ImageStorage images, const mrpt::img::TCamera& camera)
	: stream_(rawlog_path), images_(images), camera_(camera)
{
	if (images_ == ImageStorage::External)
	{
		const fs::path p(rawlog_path);
		images_dir_ = (p.parent_path() / (p.stem().string() + "_Images")).string();
		// The images go into a folder of the run's own, not through a link.
		if (fs::is_symlink(images_dir_))
			throw std::runtime_error(images_dir_ + ": a symlink, expected the run's own images folder");
		fs::create_directories(images_dir_);
	}
}

void RawlogWriter::write(const mrpt::serialization::CSerializable& obj)
{
	auto arch = mrpt::serialization::archiveFrom(stream_);
	arch << obj;
	++observations_;
}

void RawlogWriter::writeComment(const std::string& text, mrpt::Clock::time_point stamp)
{
	mrpt::obs::CObservationComment c;
	c.timestamp = stamp;
	c.text = text;
	write(c);
	stream_.flush();
}

void RawlogWriter::writeFrame(const FrameRecord& f, const mrpt::img::CImage* image, mrpt::Clock::time_point stamp)
{
	const mrpt::poses::CPose3D camera_pose = toCPose3D(f.fMc);
	if (image && images_ != ImageStorage::None)
	{
		mrpt::obs::CObservationImage obs;
		obs.sensorLabel = "CAMERA";
		obs.timestamp = stamp;
		obs.cameraParams = camera_;
		obs.cameraPose = camera_pose;
		if (images_ == ImageStorage::External)
		{
			char name[64];
			std::snprintf(name, sizeof(name), "img_CAMERA_%06d.png", f.k);
			const std::string path = (fs::path(images_dir_) / name).string();
			// Encoded in memory, written checked (imwrite does not check its
			// close: a full disk left empty PNGs).
			std::vector<uchar> png;
			if (!cv::imencode(".png", image->asCvMatRef(), png))
				throw std::runtime_error(path + ": cannot encode the image as PNG");
			writeFileAtomically(path, std::string(png.begin(), png.end()));
			obs.image.setExternalStorage(name);
		}
		else
			obs.image = *image;
		write(obs);
	}

	mrpt::obs::CObservationRobotPose pose;
	pose.sensorLabel = "CAMERA_POSE";
	pose.timestamp = stamp;
	pose.pose.mean = camera_pose;
	write(pose);

	write(daq("JOINT_Q", stamp, {f.q.data(), f.q.data() + f.q.size()}));
	write(daq("JOINT_DQ", stamp, {f.qdot.data(), f.qdot.data() + f.qdot.size()}));
	write(daq("FEATURES", stamp, toStd(f.s), toStd(f.s_star)));
	write(daq("FEATURE_ERROR", stamp, toStd(f.error)));
	write(daq("COST", stamp, {f.h_s, f.det_j}));
	stream_.flush();
}

void RawlogWriter::close() { stream_.close(); }

std::vector<mrpt::serialization::CSerializable::Ptr> readRawlog(const std::string& path)
{
	std::vector<mrpt::serialization::CSerializable::Ptr> objects;
	mrpt::io::CFileGZInputStream in(path);
	auto archive = mrpt::serialization::archiveFrom(in);
	try
	{
		for (;;) objects.push_back(archive.ReadObject());
	}
	catch (const std::exception&)
	{
		// End of file, or the incomplete object a killed writer left.
	}
	return objects;
}

}  // namespace tfservo::record
