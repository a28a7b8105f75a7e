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
		if (q.size() != kGantryJoints) throw std::invalid_argument("Gantry::setJointPositions: q must hold 6 numbers");
		gantry_.setJointPositions(q);
		q_ = gantry_.jointPositions();
	}
	const JointVectorX& jointPositions() const override { return q_; }
	bool halted() const override { return gantry_.halted(); }

	RobotKinematics kinematics(SingularityMeasure measure, bool gradient) override
	{
		return fromSnapshot(gantry_.kinematics(gradient), measure, gradient);
	}
	RobotKinematics kinematicsAt(const JointVectorX& q, SingularityMeasure measure, bool gradient) override
	{
		return fromSnapshot(gantry_.kinematicsAt(q, gradient), measure, gradient);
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
	static RobotKinematics fromSnapshot(const KinematicSnapshot& s, SingularityMeasure measure, bool gradient)
	{
		RobotKinematics k;
		k.fMc = s.fMc;
		k.J = s.J;
		k.det_J = s.det_J;
		singularityFromDeterminant(measure, s.det_J, gradient ? JointVectorX(s.ddet_dq) : JointVectorX(), k);
		return k;
	}

	Gantry gantry_;
	JointVectorX q_;
};

/// A URDF arm, under an ideal servo (q(k+1) = q(k) + T qdot, exactly) or
/// Simbody's dynamics (UrdfArm::stepDynamic).
class ArmRobot final : public Robot
{
   public:
	explicit ArmRobot(const RobotOptions& o)
		: options_(o), drive_(o.drives()), arm_(*o.chain, o.cameraMount(), o.dynamic_gravity_mps2)
	{
		if (o.servo == ServoModel::Dynamic)
		{
			if (const std::string gap = missingInertial(*o.chain); !gap.empty())
				throw std::invalid_argument("servo = dynamic with " + o.chain->file + ": " + gap);
			if (!o.dynamic_effort_max.allFinite() || !(o.dynamic_effort_max.array() > 0).all())
				throw std::invalid_argument(
					"servo = dynamic with " + o.chain->file + ": a finite drive limit > 0 per joint");
		}
		reset();
	}

	void reset() override { place(options_.q_init); }
	void setJointPositions(const JointVectorX& q) override
	{
		if (q.size() != q_.size() || !q.allFinite() || !options_.limits.contains(q))
			throw std::invalid_argument("UrdfArm: q outside the joint limits of " + options_.chain->file);
		place(q);
	}
	const JointVectorX& jointPositions() const override { return q_; }
	bool halted() const override { return stops_.halted; }

	RobotKinematics kinematics(SingularityMeasure measure, bool gradient) override
	{
		return kinematicsAt(q_, measure, gradient);
	}
	RobotKinematics kinematicsAt(const JointVectorX& q, SingularityMeasure measure, bool gradient) override
	{
		const ArmKinematics a = arm_.kinematics(q, gradient);
		RobotKinematics k;
		k.fMc = a.fMc;
		k.J = a.J;
		k.det_J = a.det_J;
		// For 6 joints w = |det J|: the determinant's value and gradient, as
		// for the gantry, so that both measures give the same run.
		if (a.J.cols() == a.J.rows())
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
		StepReportX report;
		if (!beginStep<Eigen::Dynamic>("UrdfArm", qdot_cmd, dt, options_.dq_max, stops_, report)) return report;
		if (options_.servo == ServoModel::Ideal)
		{
			JointVectorX q_new, qdot_new;
			idealStep<Eigen::Dynamic>(
				options_.limits, options_.on_joint_limit, stops_, q_, report.qdot_applied, dt, q_new, qdot_new, report);
			q_ = q_new;
		}
		else
		{
			arm_.stepDynamic(drive_, options_.limits, options_.on_joint_limit, stops_, report.qdot_applied, dt, report);
			q_ = arm_.drivenPositions();
		}
		report.halted = stops_.halted;
		return report;
	}

   private:
	/// At rest at q, not halted.
	void place(const JointVectorX& q)
	{
		q_ = q;
		stops_.clear();
		if (options_.servo == ServoModel::Dynamic) arm_.placeAtRest(q);
	}

	RobotOptions options_;
	DriveSettings<Eigen::Dynamic> drive_;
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
