#include "tfservo/experiment/Plant.h"

#include <tfservo/experiment/ExperimentConfig.h>

namespace tfservo::experiment
{
SimulatedPlant::SimulatedPlant(const ExperimentConfig& c)
	: robot_(robot::makeRobot(c.robot)),
	  measure_(c.controller.secondary.singularity_measure),
	  // Only the singularity cost reads the measure's gradient.
	  gradient_(c.controller.secondary.singularity_K != 0.0),
	  belief_(c.robot, c.experiment.seed),
	  applied_(JointVectorX::Zero(c.robot.joints())),
	  in_flight_(static_cast<std::size_t>(c.experiment.latency_frames + 1), JointVectorX::Zero(c.robot.joints()))
{}

const robot::RobotKinematics& SimulatedPlant::sense()
{
	truth_ = robot_->kinematics(measure_, gradient_);
	return truth_;
}

Plant::Reading SimulatedPlant::read()
{
	const JointVectorX& q = belief_.readJoints(robot_->jointPositions());
	return {q, belief_.kinematics(*robot_, q, truth_, measure_, gradient_)};
}

void SimulatedPlant::command(const JointVectorX& qdot, double dt)
{
	const std::size_t slots = in_flight_.size();
	in_flight_[sent_ % slots] = qdot;
	// The slot after this frame's holds the command of latency frames ago.
	applied_ = robot_->step(in_flight_[(sent_ + 1) % slots], dt).qdot_applied;
	++sent_;
}

}  // namespace tfservo::experiment
