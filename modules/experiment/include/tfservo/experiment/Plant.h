#pragma once
/// The robot as the closed loop meets it (a plant, in control terms): its
/// state at the frame (what the record and a simulated camera take), what
/// the controller reads of it (joints through encoders, the kinematics it
/// believes there), and the command it takes. The simulated robot is one
/// plant (SimulatedPlant: a robot::Robot with the controller's belief and
/// the command's latency); a robot driver is another.

#include <tfservo/core/SingularityMeasure.h>
#include <tfservo/core/joints.h>
#include <tfservo/robot/ControllerBelief.h>
#include <tfservo/robot/Robot.h>

#include <memory>
#include <vector>

namespace tfservo::experiment
{
struct ExperimentConfig;

class Plant
{
   public:
	virtual ~Plant() = default;

	virtual int joints() const = 0;
	/// The robot's joint positions and its kinematics there (the singularity
	/// measure the plant was built with), at this frame: a simulation's
	/// truth, a driver's measurement. Valid until sense() is called again.
	virtual const robot::RobotKinematics& sense() = 0;
	virtual const JointVectorX& jointPositions() const = 0;

	/// What the controller reads at this frame: the joints through its
	/// encoders, and the kinematics it believes at that reading of the state
	/// sense() gave. Valid until read() is called again.
	struct Reading
	{
		const JointVectorX& q;
		const robot::RobotKinematics& kinematics;
	};
	virtual Reading read() = 0;

	/// The rates the robot executed over the last period (zero at rest):
	/// what SNS bounds the next change of.
	virtual const JointVectorX& appliedRates() const = 0;
	/// Halted on a hard stop (on_joint_limit = stop): it moves no more.
	virtual bool halted() const = 0;
	/// The frame's command, applied for one period dt once the plant's
	/// latency has brought it (a zero-order hold: saturation, hard stops).
	virtual void command(const JointVectorX& qdot, double dt) = 0;
};

/// The simulated robot of [robot] (robot::makeRobot), read through
/// [robot]'s encoder and mount errors (robot::ControllerBelief), commanded
/// with [experiment] latency_frames: frame k's command acts from frame
/// k + latency (zero until the first arrives). Allocation-free per frame.
class SimulatedPlant final : public Plant
{
   public:
	explicit SimulatedPlant(const ExperimentConfig& c);

	int joints() const override { return robot_->joints(); }
	const robot::RobotKinematics& sense() override;
	const JointVectorX& jointPositions() const override { return robot_->jointPositions(); }
	Reading read() override;
	const JointVectorX& appliedRates() const override { return applied_; }
	bool halted() const override { return robot_->halted(); }
	void command(const JointVectorX& qdot, double dt) override;

   private:
	std::unique_ptr<robot::Robot> robot_;
	SingularityMeasure measure_;
	bool gradient_;
	robot::ControllerBelief belief_;
	robot::RobotKinematics truth_;
	JointVectorX applied_;
	/// The commands on their way: frame k's in slot k % (latency + 1).
	std::vector<JointVectorX> in_flight_;
	std::size_t sent_ = 0;	///< commands taken so far
};

}  // namespace tfservo::experiment
