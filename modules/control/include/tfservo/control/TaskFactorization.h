#pragma once
/// What eq. (4)-(6) need of H = L J (m x N, m <= 8 rows): its rank r, its
/// pseudo-inverse H+ and an orthogonal N x N basis whose first r columns
/// span the row space of H (W is their transpose, W+ = W^T) and the others
/// Ker H.
///
/// The usual case without an SVD: the Householder QR of the N x m matrix
/// H^T = Q [R; 0] (m <= N, R upper triangular), so that H = R^T Q_m^T. When
/// |R|_F |R^-1|_F, an upper bound on the condition number s_max / s_min of
/// H (= that of R), stays below 1 / (2 rank_threshold), every singular
/// value exceeds rank_threshold s_max with a margin: the rank is m, Q's
/// columns are the basis and H+ = Q_m R^-T. Otherwise (possibly rank
/// deficient, or 8 rows on 6 or 7 joints) the SVD H = U S V^T decides with
/// vpServo's rule: r counts the singular values above rank_threshold times
/// the largest, the basis is V and H+ = V_r S_r^-1 U_r^T. Allocation-free.

#include <tfservo/control/features.h>
#include <tfservo/core/joints.h>

#include <Eigen/SVD>

namespace tfservo::control
{
template <int N>
class TaskFactorizationTpl
{
   public:
	using Vector = JointVector<N>;
	using Matrix = JointMatrix<N>;
	/// H+, N x m.
	using Pinv = Eigen::Matrix<double, N, Eigen::Dynamic, 0, N, kMaxRows>;

	/// A singular value of H counts when it exceeds rank_threshold times the
	/// largest one.
	explicit TaskFactorizationTpl(double rank_threshold = 1e-6) : rank_threshold_(rank_threshold) {}

	/// Factorizes H, which must be finite: on a non-finite H the SVD returns
	/// at once and leaves its outputs as they were (the controller refuses
	/// such an H first).
	void compute(const TaskJacobian<N>& H);

	int rank() const { return rank_; }
	/// Orthogonal; its first rank() columns span the row space of H.
	const Matrix& basis() const { return basis_; }
	const Pinv& pinv() const { return pinv_; }
	/// Whether the QR bound proved full row rank (no SVD was needed).
	bool fullRowRank() const { return full_row_rank_; }

	/// Eq. (4): W+ e1 = H+ error, and e1 = W H+ error (rank() rows).
	void primaryTask(const TaskVector& error, Vector& primary, TaskVector& e1) const;

	/// W+W, the orthogonal projector onto the row space of H, and I - W+W,
	/// onto Ker H: exactly zero when the rank is N (eq. (5) note: no
	/// secondary task at all).
	void projectors(Matrix& WpW, Matrix& I_WpW) const;

	/// dq1 = -lambda H+ (P - Pd) - H+ d(P - Pd)/dt_hat, the joint velocity of
	/// the primary task alone (Marey's term and SNS start from it), from
	/// primary = H+ (P - Pd).
	Vector primaryJointVelocity(double lambda, const Vector& primary, const TaskVector& target_motion) const;

   private:
	double rank_threshold_;
	int rank_ = 0;
	bool full_row_rank_ = false;
	Matrix basis_ = Matrix::Identity();
	Pinv pinv_;
	Eigen::JacobiSVD<TaskJacobian<N>> svd_;
};

}  // namespace tfservo::control
