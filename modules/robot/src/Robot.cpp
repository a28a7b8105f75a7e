#include "tfservo/robot/Robot.h"

#include <tfservo/robot/Gantry.h>
#include <tfservo/robot/UrdfArm.h>

#include <stdexcept>

namespace tfservo::robot
{
void singularityFromDeterminant(
	SingularityMeasure measure, double det_J, const JointVectorX& ddet_dq, RobotKinematics& k)
{
	if (measure == SingularityMeasure::Det)
	{
		k.singularity = det_J;
		k.dsingularity_dq = ddet_dq;
		return;
	}
	const double sign = det_J < 0 ? -1.0 : 1.0;
	k.singularity = std::abs(det_J);
	k.dsingularity_dq = sign * ddet_dq;
}

namespace
{
class GantryRobot final : public Robot
{
   public:
	explicit GantryRobot(const RobotOptions& o) : gantry_(o.gantry()) { q_ = gantry_.jointPositions(); }

	void reset() override
	{
		gantry_.reset();
		q_ = gantry_.jointPositions();
	}
	void setJointPositions(const JointVectorX& q) override
	{
		if (q.size() != kJoints) throw std::invalid_argument("Gantry::setJointPositions: q must hold 6 numbers");
		gantry_.setJointPositions(q);
		q_ = gantry_.jointPositions();
	}
	const JointVectorX& jointPositions() const override { return q_; }
	bool halted() const override { return gantry_.halted(); }

	RobotKinematics kinematics(SingularityMeasure measure, bool gradient) override
	{
		const KinematicSnapshot s = gantry_.kinematics(gradient);
		RobotKinematics k;
		k.fMc = s.fMc;
		k.J = s.J;
		k.det_J = s.det_J;
		singularityFromDeterminant(measure, s.det_J, gradient ? JointVectorX(s.ddet_dq) : JointVectorX(), k);
		return k;
	}

	StepReportX step(const JointVectorX& qdot_cmd, double dt) override
	{
		const StepReport r = gantry_.step(qdot_cmd, dt);
		q_ = gantry_.jointPositions();
		StepReportX x;
		x.qdot_applied = r.qdot_applied;
		x.saturation_scale = r.saturation_scale;
		x.hit_mask = r.hit_mask;
		x.hit_time_s = r.hit_time_s;
		x.halted = r.halted;
		return x;
	}

   private:
	Gantry gantry_;
	JointVectorX q_;
};

/// A URDF arm under an ideal servo: q(k+1) = q(k) + T qdot, exactly.
class ArmRobot final : public Robot
{
   public:
	explicit ArmRobot(const RobotOptions& o) : options_(o), arm_(*o.chain, o.cameraMount())
	{
		if (o.servo != ServoModel::Ideal)
			throw std::invalid_argument("a URDF arm has servo = ideal only (" + o.chain->file + ")");
		reset();
	}

	void reset() override
	{
		q_ = options_.q_init;
		stops_.clear();
	}
	void setJointPositions(const JointVectorX& q) override
	{
		if (q.size() != q_.size() || !q.allFinite() || !options_.limits.contains(q))
			throw std::invalid_argument("UrdfArm: q outside the joint limits of " + options_.chain->file);
		q_ = q;
		stops_.clear();
	}
	const JointVectorX& jointPositions() const override { return q_; }
	bool halted() const override { return stops_.halted; }

	RobotKinematics kinematics(SingularityMeasure measure, bool gradient) override
	{
		const ArmKinematics a = arm_.kinematics(q_, gradient);
		RobotKinematics k;
		k.fMc = a.fMc;
		k.J = a.J;
		k.det_J = a.det_J;
		// For 6 joints w = |det J|: the determinant's value and gradient, as
		// for the gantry, so that both measures give the same run.
		if (a.J.cols() == kJoints)
			singularityFromDeterminant(measure, a.det_J, a.ddet_dq, k);
		else
		{
			k.singularity = a.manipulability;
			k.dsingularity_dq = a.dmanipulability_dq;
		}
		return k;
	}

	StepReportX step(const JointVectorX& qdot_cmd, double dt) override
	{
		if (qdot_cmd.size() != q_.size() || !qdot_cmd.allFinite())
			throw std::invalid_argument("UrdfArm step: the command must hold one finite rate per joint");
		if (!(dt > 0)) throw std::invalid_argument("UrdfArm step: dt must be > 0");
		StepReportX report;
		report.saturation_scale = saturateVelocity<Eigen::Dynamic>(qdot_cmd, options_.dq_max, report.qdot_applied);
		if (stops_.halted)
		{
			report.halted = true;
			report.qdot_applied.setZero();
			return report;
		}
		stops_.release(report.qdot_applied);
		const JointVectorX q_old = q_;
		JointVectorX q_new = q_ + dt * report.qdot_applied;
		JointVectorX qdot_new = report.qdot_applied;
		stops_.apply<Eigen::Dynamic>(
			options_.limits, options_.on_joint_limit, q_old, q_new, qdot_new, report.qdot_applied, 0.0, dt, report);
		q_ = q_new;
		report.halted = stops_.halted;
		return report;
	}

   private:
	RobotOptions options_;
	UrdfArm arm_;
	JointVectorX q_;
	HardStops stops_;
};
}  // namespace

std::unique_ptr<Robot> makeRobot(const RobotOptions& options)
{
	if (options.model == RobotModel::Afma6) return std::make_unique<GantryRobot>(options);
	if (!options.chain) throw std::invalid_argument("makeRobot: model = urdf without a loaded chain");
	return std::make_unique<ArmRobot>(options);
}

}  // namespace tfservo::robot
