#include "tfservo/control/TaskFactorization.h"

#include <cmath>

namespace tfservo::control
{
namespace
{
/// The QR route of the header for m = M rows: Q (the basis) and H+ when the
/// bound proves the rank M; false (nothing decided) otherwise, including for
/// non-finite input.
template <int M, int N>
bool fullRowRankByQr(
	const TaskJacobian<N>& H, double rank_threshold, JointMatrix<N>& Q, typename TaskFactorizationTpl<N>::Pinv& Hpinv)
{
	static_assert(M <= N);
	Eigen::Matrix<double, N, M> A = H.transpose();
	Eigen::Matrix<double, N, M> v;	// Householder vectors, v(j, j) = 1
	Eigen::Matrix<double, M, 1> tau;
	for (int j = 0; j < M; ++j)
	{
		// LAPACK's dlarfg: (I - tau v v^T) A(j:N, j) = (beta, 0, ...).
		const double x0 = A(j, j);
		double tail2 = 0;
		for (int i = j + 1; i < N; ++i) tail2 += A(i, j) * A(i, j);
		v.col(j).setZero();
		v(j, j) = 1;
		if (tail2 == 0)
		{
			tau[j] = 0;
			continue;
		}
		const double beta = -std::copysign(std::sqrt(x0 * x0 + tail2), x0);
		tau[j] = (beta - x0) / beta;
		const double scale = 1.0 / (x0 - beta);
		for (int i = j + 1; i < N; ++i) v(i, j) = A(i, j) * scale;
		A(j, j) = beta;
		for (int k = j + 1; k < M; ++k)
		{
			double d = 0;
			for (int i = j; i < N; ++i) d += v(i, j) * A(i, k);
			d *= tau[j];
			for (int i = j; i < N; ++i) A(i, k) -= d * v(i, j);
		}
	}
	const Eigen::Matrix<double, M, M> R = A.template topRows<M>().template triangularView<Eigen::Upper>();
	for (int j = 0; j < M; ++j)
		if (R(j, j) == 0.0) return false;
	const Eigen::Matrix<double, M, M> Rinv =
		R.template triangularView<Eigen::Upper>().solve(Eigen::Matrix<double, M, M>::Identity());
	const double cond_bound = R.norm() * Rinv.norm();
	if (!(cond_bound * rank_threshold < 0.5)) return false;	 // NaN too

	// Q = (I - tau_0 v_0 v_0^T) ... (I - tau_{M-1} v_{M-1} v_{M-1}^T).
	Q.setIdentity();
	for (int j = M - 1; j >= 0; --j)
		for (int k = j; k < N; ++k)
		{
			double d = 0;
			for (int i = j; i < N; ++i) d += v(i, j) * Q(i, k);
			d *= tau[j];
			for (int i = j; i < N; ++i) Q(i, k) -= d * v(i, j);
		}
	Hpinv.resize(N, M);
	Hpinv.noalias() = Q.template leftCols<M>() * Rinv.transpose();
	return true;
}
}  // namespace

template <int N>
void TaskFactorizationTpl<N>::compute(const TaskJacobian<N>& H)
{
	const int m = static_cast<int>(H.rows());
	full_row_rank_ = false;
	switch (m)
	{
		case 2: full_row_rank_ = fullRowRankByQr<2, N>(H, rank_threshold_, basis_, pinv_); break;
		case 4: full_row_rank_ = fullRowRankByQr<4, N>(H, rank_threshold_, basis_, pinv_); break;
		case 6: full_row_rank_ = fullRowRankByQr<6, N>(H, rank_threshold_, basis_, pinv_); break;
		default: break;
	}
	rank_ = m;
	if (full_row_rank_) return;
	// Possibly rank deficient: the SVD decides. The full V also spans Ker H.
	svd_.compute(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
	const auto& sv = svd_.singularValues();
	// min(m, N) of them: 8 rows (4 corners) on 6 or 7 joints have fewer
	// singular values than rows.
	const int values = static_cast<int>(sv.size());
	rank_ = 0;
	if (values > 0 && sv[0] > 0.0)
		while (rank_ < values && sv[rank_] > rank_threshold_ * sv[0]) ++rank_;
	// H+ = V_r S_r^-1 U_r^T.
	const auto& U = svd_.matrixU();
	basis_ = svd_.matrixV();
	pinv_.setZero(N, m);
	for (int k = 0; k < rank_; ++k) pinv_.noalias() += (basis_.col(k) / sv[k]) * U.col(k).transpose();
}

template <int N>
void TaskFactorizationTpl<N>::primaryTask(const TaskVector& error, Vector& primary, TaskVector& e1) const
{
	primary.noalias() = pinv_ * error;
	e1.resize(rank_);
	e1.noalias() = basis_.leftCols(rank_).transpose() * primary;
}

template <int N>
void TaskFactorizationTpl<N>::projectors(Matrix& WpW, Matrix& I_WpW) const
{
	if (rank_ == N)
	{
		WpW.setIdentity();
		I_WpW.setZero();
		return;
	}
	WpW.noalias() = basis_.leftCols(rank_) * basis_.leftCols(rank_).transpose();
	I_WpW.noalias() = basis_.rightCols(N - rank_) * basis_.rightCols(N - rank_).transpose();
}

template <int N>
JointVector<N> TaskFactorizationTpl<N>::primaryJointVelocity(
	double lambda, const Vector& primary, const TaskVector& target_motion) const
{
	Vector dq1 = -lambda * primary;
	dq1.noalias() -= pinv_ * target_motion;
	return dq1;
}

// The gantry's 6 joints and a 7-joint arm (TaskFunctionControllerTpl).
template class TaskFactorizationTpl<6>;
template class TaskFactorizationTpl<7>;

}  // namespace tfservo::control
