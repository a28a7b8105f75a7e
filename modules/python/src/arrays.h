#pragma once
/// numpy arrays across the binding. In: each argument's shape is checked,
/// and float64 data of any strides is read where it lies (no copy); other
/// numbers are converted once. A wrong shape, or a dtype that holds no
/// numbers, raises ValueError naming the argument and the expected shape.
/// Out: new arrays that own their data.

#include <Eigen/Core>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <string_view>
#include <vector>

namespace tfservo::python
{
namespace py = pybind11;

/// Any count along an axis.
constexpr Eigen::Index kAny = -1;

/// A float64 view of a Python object as a matrix (vectors: one column).
class ArrayArg
{
   public:
	using View = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>>;

	/// A 1-D array of `size` numbers (kAny: any).
	static ArrayArg vector(py::handle object, const char* name, Eigen::Index size);
	/// A 2-D array rows x cols (kAny: any).
	static ArrayArg matrix(py::handle object, const char* name, Eigen::Index rows, Eigen::Index cols);
	/// Either an (n, 2) array or a flat (2n,) one, as n rows of 2.
	static ArrayArg pairs(py::handle object, const char* name, Eigen::Index n);

	const View& view() const { return view_; }
	Eigen::Index rows() const { return view_.rows(); }
	Eigen::Index cols() const { return view_.cols(); }
	double operator()(Eigen::Index i, Eigen::Index j = 0) const { return view_(i, j); }

   private:
	ArrayArg(py::array array, Eigen::Index rows, Eigen::Index cols, Eigen::Index row_step, Eigen::Index col_step);

	py::array array_;  ///< keeps the data alive
	View view_;
};

/// A numpy array of str objects (dtype object, as pandas keeps text) from
/// UTF-8 strings, made here rather than through a list: a fixed-width
/// '<Un' array of a campaign's overrides would take 80 MB. A byte that is
/// no UTF-8 becomes U+FFFD.
py::array textArray(const std::vector<std::string_view>& strings);

/// The shape as Python writes it: "(6, 7)", "(12,)", "(n, 2)".
std::string shapeText(const std::vector<Eigen::Index>& shape);

/// Copies into a new float64 array: 1-D for a vector, 2-D (C order) otherwise.
template <class Derived>
py::array_t<double> toArray(const Eigen::DenseBase<Derived>& m, bool vector = Derived::ColsAtCompileTime == 1)
{
	if (vector)
	{
		py::array_t<double> out(m.size());
		double* data = out.mutable_data();
		for (Eigen::Index i = 0; i < m.size(); ++i) data[i] = m.derived().coeff(i);
		return out;
	}
	py::array_t<double> out({m.rows(), m.cols()});
	auto cell = out.template mutable_unchecked<2>();
	for (Eigen::Index i = 0; i < m.rows(); ++i)
		for (Eigen::Index j = 0; j < m.cols(); ++j) cell(i, j) = m.derived().coeff(i, j);
	return out;
}

}  // namespace tfservo::python
