#include "tfservo/campaign/RandomStarts.h"

#include <tfservo/config/ConfigError.h>
#include <tfservo/config/readers.h>
#include <tfservo/experiment/Experiment.h>
#include <tfservo/robot/Robot.h>
#include <tfservo/vision/projection.h>

#include <mrpt/system/COutputLogger.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace tfservo::campaign
{
using config::ConfigError;

namespace
{
double uniform(std::mt19937& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

/// The section's stream number `which`: seeded from its seed, apart from
/// the q stream (which is seeded by the seed alone, as it always was).
std::mt19937 stream(int seed, int which)
{
	std::seed_seq sequence{seed, which};
	return std::mt19937(sequence);
}

/// Where joint `a` is drawn: its limits with `margin` of its range kept clear.
std::pair<double, double> drawRange(const JointLimitsX& limits, double margin, Eigen::Index a)
{
	const double range = limits.q_max[a] - limits.q_min[a];
	return {limits.q_min[a] + margin * range, limits.q_max[a] - margin * range};
}

/// The uniform draw of every tfservo before near_limits: joint by joint,
/// inside drawRange.
JointVectorX uniformJoints(const JointLimitsX& limits, double margin, std::mt19937& rng)
{
	JointVectorX q(limits.q_min.size());
	for (Eigen::Index a = 0; a < q.size(); ++a)
	{
		const auto [lo, hi] = drawRange(limits, margin, a);
		q[a] = uniform(rng, lo, hi);
	}
	return q;
}

class StartDrawer
{
   public:
	StartDrawer(
		const StartOptions& o, const experiment::ExperimentConfig& base, const std::string& file,
		const std::string& section)
		: o_(o),
		  base_(base),
		  limits_(base.robot.limits),
		  singular_(base.robot.singularJoint()),
		  file_(file),
		  section_(section),
		  rng_(static_cast<unsigned>(o.seed)),
		  target_rng_(stream(o.seed, 1))
	{
		checkKeys();
		if (o_.kind == StartKind::NearSingularity && !useBand()) calibrateSingularity();
		if (o_.kind == StartKind::NearLimits) prepareFirstCommand();
	}

	Start next()
	{
		Start s;
		if (std::isfinite(o_.target_in_view_margin_px)) s.target_pose = targetInView();
		switch (o_.kind)
		{
			case StartKind::Uniform: s.q = uniformJoints(limits_, o_.margin, rng_); break;
			case StartKind::NearLimits: s.q = nearLimits(s.target_pose ? *s.target_pose : base_.target.pose); break;
			case StartKind::NearSingularity: s.q = useBand() ? inSingularityBand() : belowSingularityQuantile(); break;
		}
		return s;
	}

   private:
	int joints() const { return base_.robot.joints(); }
	/// A band of starts needs the joint value that is singular by itself.
	bool useBand() const { return singular_ && !std::isfinite(o_.singularity_quantile); }

	[[noreturn]] void refuse(const std::string& key, const std::string& found, const std::string& expected) const
	{
		throw ConfigError(file_, section_, key, found, expected);
	}

	void checkKeys() const
	{
		if (o_.near_limits_joints > joints())
			refuse(
				"near_limits_joints", std::to_string(o_.near_limits_joints),
				"at most the robot's " + std::to_string(joints()) + " joints");
		if (std::isfinite(o_.singularity_band))
		{
			if (!singular_)
				refuse(
					"singularity_band", formatNumber(o_.singularity_band * 180 / M_PI, "%g"),
					"no band with model = " + std::string(robot::toString(base_.robot.model)) +
						" (its singular set has no closed form): singularity_quantile");
			if (std::isfinite(o_.singularity_quantile))
				refuse(
					"singularity_band", formatNumber(o_.singularity_band * 180 / M_PI, "%g"),
					"either it or singularity_quantile");
		}
		if (o_.kind == StartKind::NearSingularity && useBand())
		{
			const double band = singularityBand();
			const auto [lo, hi] = drawRange(limits_, o_.margin, singular_->joint);
			if (!(lo <= singular_->q + band && hi >= singular_->q - band))
			{
				const int a = singular_->joint;
				const JointUnits& units = base_.robot.units;
				const std::string q = "q" + std::to_string(a + 1);
				refuse(
					"singularity_band", formatNumber(band * 180 / M_PI, "%g"),
					"a band around " + q + " = " + formatNumber(units.toDisplay(a, singular_->q), "%g") + " " +
						units.displayName(a) + " that meets " + q + "'s limits with the margin kept clear");
			}
		}
		if (std::isfinite(o_.target_in_view_margin_px))
		{
			if (!vision::isTag(base_.target.type))
				refuse(
					"target_in_view_margin_px", formatNumber(o_.target_in_view_margin_px, "%g"),
					"a base whose [target] type is point or corners (a tag)");
			if (base_.target.pose_frame != vision::PoseFrame::CameraInit)
				refuse(
					"target_in_view_margin_px", formatNumber(o_.target_in_view_margin_px, "%g"),
					"a base whose [target] pose_frame is camera_init (the target placed in the start's image)");
		}
	}

	double singularityBand() const
	{
		return std::isfinite(o_.singularity_band) ? o_.singularity_band : kDefaultSingularityBand;
	}
	double singularityQuantile() const
	{
		return std::isfinite(o_.singularity_quantile) ? o_.singularity_quantile : kDefaultSingularityQuantile;
	}

	/// The base's first command without avoidance (secondary = none,
	/// limits = soft, exact projection), from which near_limits takes the
	/// limit each near joint starts at: the one the task drives it to.
	void prepareFirstCommand()
	{
		first_command_ = base_;
		first_command_.controller.setJointLimitAvoidance({});
		first_command_.controller.secondary.singularity_K = 0;
		first_command_.controller.limits = control::LimitMode::Soft;
		first_command_.features.source = vision::FeatureSource::Projection;
	}

	/// qdot of the first frame from q with the target at `target_pose`; 0
	/// where the target is not seen.
	JointVectorX firstCommand(const JointVectorX& q, const Vector6d& target_pose)
	{
		first_command_.robot.q_init = q;
		first_command_.target.pose = target_pose;
		experiment::ExperimentSession session(first_command_, "", nullptr, quiet_);
		session.step();
		return session.lastFrame().frame.qdot;
	}

	/// near_limits_joints distinct joints within rho of a limit, the others
	/// uniform: each near joint at the limit its first command heads to,
	/// kept when, placed there, the first command still heads each to its
	/// limit.
	JointVectorX nearLimits(const Vector6d& target_pose)
	{
		const double rho = base_.controller.secondary.rho;
		std::vector<int> order(static_cast<std::size_t>(joints()));
		const auto near_begin = order.begin(), near_end = near_begin + o_.near_limits_joints;
		for (int t = 0; t < kMaxStartTries; ++t)
		{
			JointVectorX q = uniformJoints(limits_, o_.margin, rng_);
			std::iota(order.begin(), order.end(), 0);
			std::shuffle(order.begin(), order.end(), rng_);
			JointVectorX depth = JointVectorX::Zero(q.size());
			for (auto a = near_begin; a != near_end; ++a)
				// (0, rho] of the range from the limit: never on it.
				depth[*a] = rho * limits_.range()[*a] * (1.0 - uniform(rng_, 0.0, 1.0));
			const JointVectorX heading = firstCommand(q, target_pose);
			for (auto a = near_begin; a != near_end; ++a)
				q[*a] = heading[*a] > 0 ? limits_.q_max[*a] - depth[*a] : limits_.q_min[*a] + depth[*a];
			const JointVectorX placed = firstCommand(q, target_pose);
			if (std::all_of(
					near_begin, near_end, [&](int a) { return placed[a] != 0 && (placed[a] > 0) == (heading[a] > 0); }))
				return q;
		}
		refuse(
			"starts", "near_limits",
			"a base whose first command moves " + std::to_string(o_.near_limits_joints) +
				" joints placed near a limit toward it (none in " + std::to_string(kMaxStartTries) + " draws)");
	}

	JointVectorX inSingularityBand()
	{
		JointVectorX q = uniformJoints(limits_, o_.margin, rng_);
		const double band = singularityBand();
		const int a = singular_->joint;
		const auto [lo, hi] = drawRange(limits_, o_.margin, a);
		q[a] = uniform(rng_, std::max(singular_->q - band, lo), std::min(singular_->q + band, hi));
		return q;
	}

	double singularityAt(const JointVectorX& q)
	{
		robot_->setJointPositions(q);
		return robot_->kinematics(SingularityMeasure::Manipulability, false).singularity;
	}

	/// The quantile's threshold over uniform starts of a stream of their own.
	void calibrateSingularity()
	{
		robot_ = robot::makeRobot(base_.robot);
		std::mt19937 calibration = stream(o_.seed, 2);
		std::vector<double> measures;
		for (int i = 0; i < kSingularityCalibrationStarts; ++i)
		{
			const double m = singularityAt(uniformJoints(limits_, o_.margin, calibration));
			if (std::isfinite(m)) measures.push_back(m);
		}
		if (measures.empty())
			refuse(
				"starts", "near_singularity",
				"a robot whose singularity measure is finite somewhere in its limits (none of " +
					std::to_string(kSingularityCalibrationStarts) + " uniform starts)");
		const auto k = static_cast<std::size_t>(singularityQuantile() * static_cast<double>(measures.size() - 1));
		std::nth_element(measures.begin(), measures.begin() + static_cast<std::ptrdiff_t>(k), measures.end());
		singularity_threshold_ = measures[k];
	}

	JointVectorX belowSingularityQuantile()
	{
		for (int t = 0; t < kMaxStartTries; ++t)
		{
			JointVectorX q = uniformJoints(limits_, o_.margin, rng_);
			if (singularityAt(q) <= singularity_threshold_) return q;
		}
		refuse(
			"singularity_quantile", formatNumber(singularityQuantile(), "%g"),
			"a quantile that uniform starts reach within " + std::to_string(kMaxStartTries) +
				" draws (measure <= " + formatNumber(singularity_threshold_, "%g") + ")");
	}

	/// The target's centre uniform in the image, the tag's four corners at
	/// least the margin inside it; the base pose's depth and orientation.
	Vector6d targetInView()
	{
		const vision::Intrinsics& K = base_.camera.intrinsics;
		const double m = o_.target_in_view_margin_px;
		const Vector6d& base_pose = base_.target.pose;
		const Eigen::Isometry3d rotation =
			vision::poseFromXyzYpr((Vector6d() << 0, 0, 0, base_pose.tail<3>()).finished());
		const auto corners = vision::tagCorners(base_.target.size_m);
		const double lo_u = m - 0.5, hi_u = K.width - 0.5 - m, lo_v = m - 0.5, hi_v = K.height - 0.5 - m;
		if (lo_u < hi_u && lo_v < hi_v)
			for (int t = 0; t < kMaxStartTries; ++t)
			{
				const Eigen::Vector2d uv(uniform(target_rng_, lo_u, hi_u), uniform(target_rng_, lo_v, hi_v));
				const double z = base_pose[2];
				const Eigen::Vector2d xy = K.normalized(uv) * z;
				Eigen::Isometry3d cMt = rotation;
				cMt.translation() = Eigen::Vector3d(xy.x(), xy.y(), z);
				const bool inside = std::all_of(corners.begin(), corners.end(), [&](const Eigen::Vector3d& c) {
					const Eigen::Vector3d p = cMt * c;
					if (!(p.z() > 0)) return false;
					const Eigen::Vector2d px = K.pixel(p.head<2>() / p.z());
					return px.x() >= lo_u && px.x() <= hi_u && px.y() >= lo_v && px.y() <= hi_v;
				});
				if (inside) return (Vector6d() << cMt.translation(), base_pose.tail<3>()).finished();
			}
		refuse(
			"target_in_view_margin_px", formatNumber(m, "%g"),
			"a margin that the tag (size_m " + formatNumber(base_.target.size_m, "%g") + " at " +
				formatNumber(base_pose[2], "%g") + " m) fits inside of the " + std::to_string(K.width) + "x" +
				std::to_string(K.height) + " image");
	}

	const StartOptions& o_;
	const experiment::ExperimentConfig& base_;
	const JointLimitsX& limits_;
	const std::optional<robot::SingularJoint> singular_;
	const std::string& file_;
	const std::string& section_;
	std::mt19937 rng_;
	/// Its own stream, so that drawing the target leaves q's draws as they were.
	std::mt19937 target_rng_;
	std::unique_ptr<robot::Robot> robot_;  ///< near_singularity by quantile
	experiment::ExperimentConfig first_command_;  ///< near_limits
	mrpt::system::COutputLogger quiet_;
	double singularity_threshold_ = 0;
};
}  // namespace

std::vector<std::string> Start::overrides(const JointUnits& units) const
{
	std::vector<double> file_q(static_cast<std::size_t>(q.size()));
	for (Eigen::Index a = 0; a < q.size(); ++a)
		file_q[static_cast<std::size_t>(a)] =
			units.isPrismatic(static_cast<int>(a)) ? q[a] : config::degreesFromRadians(q[a]);
	std::vector<std::string> out{"robot.q_init=" + config::formatVector(file_q.data(), file_q.size())};
	if (target_pose)
	{
		Vector6d p = *target_pose;
		for (int i = 3; i < 6; ++i) p[i] = config::degreesFromRadians(p[i]);
		out.push_back("target.pose=" + config::formatVector(p));
	}
	return out;
}

std::vector<Start> drawStarts(
	const StartOptions& options, const experiment::ExperimentConfig& base, const std::string& file,
	const std::string& section, const std::atomic<bool>* stop)
{
	StartDrawer drawer(options, base, file, section);
	std::vector<Start> starts;
	starts.reserve(static_cast<std::size_t>(options.count));
	for (int i = 0; i < options.count && !(stop && *stop); ++i) starts.push_back(drawer.next());
	return starts;
}

}  // namespace tfservo::campaign
