#pragma once
/// ViSP as the peer of the controller's tests and benchmarks: a vpServo set
/// up on the same inputs as a TaskFunctionController step (EYEINHAND_L_cVe_eJe,
/// PSEUDO_INVERSE, cVe = I, eJe = our camera Jacobian, so that ViSP's task
/// Jacobian J1 = L cVe eJe is our H), and the conversions.

#include <tfservo/control/TaskFunctionController.h>

#include <visp3/visual_features/vpFeatureLine.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/vs/vpServo.h>

#include <array>
#include <memory>

namespace tfservo::control::test
{
template <int R, int C>
vpMatrix toVisp(const Eigen::Matrix<double, R, C>& m)
{
	vpMatrix r(R, C);
	for (int i = 0; i < R; ++i)
		for (int j = 0; j < C; ++j) r[i][j] = m(i, j);
	return r;
}

template <int R>
vpColVector toVisp(const Eigen::Matrix<double, R, 1>& v)
{
	vpColVector r(R);
	for (int i = 0; i < R; ++i) r[i] = v[i];
	return r;
}

template <int R = kDefaultJoints>
JointVector<R> fromVisp(const vpColVector& v)
{
	JointVector<R> r;
	for (int i = 0; i < R; ++i) r[i] = v[i];
	return r;
}

template <int R = kDefaultJoints>
JointMatrix<R> fromVisp(const vpMatrix& m)
{
	JointMatrix<R> r;
	for (int i = 0; i < R; ++i)
		for (int j = 0; j < R; ++j) r(i, j) = m[i][j];
	return r;
}

/// The vpServo of a task as `p` evaluates it (interaction desired or
/// current, configured or true depth, constant or adaptive gain). The
/// features live here: vpServo keeps pointers to them.
struct ViSPServo
{
	vpServo servo;
	std::array<vpFeaturePoint, kMaxFeatures> points, points_star;
	std::array<vpFeatureLine, kMaxFeatures> lines, lines_star;

	/// J: the camera Jacobian, 6 x N.
	template <int N>
	ViSPServo(const Task& task, const ControllerParamsTpl<N>& p, const Eigen::Matrix<double, 6, N>& J)
	{
		const bool use_true = p.depth_source == DepthSource::True;
		const Eigen::Vector4d cfg_plane(0, 0, 1, -p.depth_m);
		servo.setServo(vpServo::EYEINHAND_L_cVe_eJe);
		servo.setInteractionMatrixType(
			p.interaction == InteractionMode::Desired ? vpServo::DESIRED : vpServo::CURRENT, vpServo::PSEUDO_INVERSE);
		if (p.gain == GainMode::Constant)
			servo.setLambda(p.lambda);
		else
			servo.setLambda(p.lambda_at_zero, p.lambda_at_infinity, p.lambda_slope_at_zero);
		servo.set_cVe(vpVelocityTwistMatrix());
		servo.set_eJe(toVisp(J));
		for (int i = 0; i < task.size(); ++i)
		{
			const Feature& f = task[i];
			if (f.kind == FeatureKind::Point)
			{
				points[i].buildFrom(f.s[0], f.s[1], use_true ? f.Z : p.depth_m);
				points_star[i].buildFrom(f.s_star[0], f.s_star[1], use_true ? f.Z_star : p.depth_m);
				servo.addFeature(points[i], points_star[i]);
			}
			else
			{
				const Eigen::Vector4d pl = use_true ? f.plane : cfg_plane;
				const Eigen::Vector4d pld = use_true ? f.plane_star : cfg_plane;
				lines[i].buildFrom(f.s[0], f.s[1], pl[0], pl[1], pl[2], pl[3]);
				lines_star[i].buildFrom(f.s_star[0], f.s_star[1], pld[0], pld[1], pld[2], pld[3]);
				servo.addFeature(lines[i], lines_star[i]);
			}
		}
	}
	ViSPServo(const ViSPServo&) = delete;
	ViSPServo& operator=(const ViSPServo&) = delete;
};

}  // namespace tfservo::control::test
