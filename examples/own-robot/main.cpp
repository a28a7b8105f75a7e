/// Embedding the task-function controller: a 6R arm of your own (not the
/// gantry), its camera Jacobian computed here from its kinematics, its own
/// joint limits; the controller centres a point in the image while the
/// activation-threshold cost keeps the joints away from their limits.
#include <tfservo/control/TaskFunctionController.h>

#include <Eigen/Geometry>
#include <cstdio>

using namespace tfservo;

/// Home-pose joint axes and points on them (world frame), product of
/// exponentials; the camera looks along +x at the flange.
const Eigen::Vector3d kAxis[6] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
const Eigen::Vector3d kPoint[6] = {{0, 0, 0}, {0, 0, 0.3}, {0, 0, 0.7}, {0, 0, 0.7}, {0.4, 0, 0.7}, {0.4, 0, 0.7}};

/// The camera pose wMc and its Jacobian: camera twist (v, w) in the camera
/// frame per joint rate, the convention of control::RobotState.
Eigen::Isometry3d camera(const Vector6d& q, Matrix6d& J)
{
	Eigen::Isometry3d wMc = Eigen::Isometry3d::Identity(), T = Eigen::Isometry3d::Identity();
	wMc.translation() = Eigen::Vector3d(0.5, 0, 0.7);
	wMc.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // camera z = world x
	Eigen::Vector3d w[6], p[6];
	for (int i = 0; i < 6; ++i)
	{
		w[i] = T.linear() * kAxis[i];  // axis i moved by the joints before it
		p[i] = T * kPoint[i];
		T = T * Eigen::Translation3d(kPoint[i]) * Eigen::AngleAxisd(q[i], kAxis[i]) * Eigen::Translation3d(-kPoint[i]);
	}
	wMc = T * wMc;
	const Eigen::Matrix3d cRw = wMc.linear().transpose();
	for (int i = 0; i < 6; ++i)
		J.col(i) << cRw * w[i].cross(wMc.translation() - p[i]), cRw * w[i];
	return wMc;
}

int main()
{
	JointLimits limits;	 // rad
	limits.q_min << -2.9, -1.5, -2.0, -0.6, -1.9, -3.0;
	limits.q_max << 2.9, 1.5, 2.0, 0.6, 1.9, 3.0;
	control::ControllerParams params;  // thresholds cost (eq. 15-18), rho 0.1
	params.lambda = 1.0;
	params.depth_source = control::DepthSource::True;
	control::TaskFunctionController controller(params, limits);

	const Eigen::Vector3d target(1.6, 0.5, 0.4);  // a point in the world (m)
	Vector6d q;
	q << 0.1, 0.2, -0.3, 0.55, 0.1, 0;	// q4 near its upper limit
	const double dt = 0.04;
	controller.reset(q, 0);
	control::RobotState robot;
	double error = 0;
	for (int k = 0; k <= 400; ++k)
	{
		robot.q = q;
		const Eigen::Vector3d P = camera(q, robot.J).inverse() * target;  // camera frame
		robot.det_J = robot.J.determinant();  // (ddet_dq: singularity cost off)
		control::Task task;
		task.add(control::Feature::point(P.head<2>() / P.z(), Eigen::Vector2d::Zero(), P.z(), P.z()));
		const control::StepReport& r = controller.step(task, robot, k * dt);
		error = r.error.norm();
		if (k % 50 == 0)
			std::printf("k %3d  |P - Pd| %.2e  min joint margin %.3f  h_s %.2e  q4 %.3f rad\n", k, r.error.norm(), limits.margin(q).minCoeff(), r.cost.h, q[3]);
		q += dt * r.qdot;
	}
	const Vector6d margin = limits.margin(q);
	std::printf("joint margins (distance to the nearest limit / range): %.3f %.3f %.3f %.3f %.3f %.3f\n", margin[0], margin[1], margin[2], margin[3], margin[4], margin[5]);
	// Centred, with every joint inside its limits.
	return error < 1e-4 && limits.contains(q) ? 0 : 1;
}
