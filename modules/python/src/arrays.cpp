#include "arrays.h"

#include <cstdint>

namespace tfservo::python
{
namespace
{
constexpr auto kDouble = static_cast<py::ssize_t>(sizeof(double));

std::string dtypeText(const py::array& a) { return py::str(static_cast<py::object>(a.dtype())); }

/// `object` as an array of numbers: itself when it holds native float64,
/// else converted (ints, unsigned, other floats, float64 of the other byte
/// order: '>f8' read as native bytes would be other numbers); ValueError for
/// anything else.
py::array numbers(py::handle object, const char* name, const std::string& expected)
{
	py::array a = py::array::ensure(object);
	if (!a)
		throw py::value_error(
			std::string(name) + ": expected an array of numbers of shape " + expected + ", got " +
			std::string(py::str(py::type::handle_of(object).attr("__name__"))));
	const char kind = a.dtype().kind();
	if (py::array_t<double>::check_(a)) return a;  // float64 in this machine's byte order
	if (kind == 'f' || kind == 'i' || kind == 'u') return py::array_t<double, py::array::forcecast>::ensure(a);
	throw py::value_error(
		std::string(name) + ": expected numbers (float64) of shape " + expected + ", got dtype " + dtypeText(a));
}

std::vector<Eigen::Index> shapeOf(const py::array& a)
{
	std::vector<Eigen::Index> shape;
	for (py::ssize_t i = 0; i < a.ndim(); ++i) shape.push_back(a.shape(i));
	return shape;
}

[[noreturn]] void wrongShape(const char* name, const std::string& expected, const py::array& a)
{
	throw py::value_error(std::string(name) + ": expected shape " + expected + ", got " + shapeText(shapeOf(a)));
}

/// Strides Eigen can step by: whole doubles, not negative, from an aligned
/// first double (a view at an odd byte offset of a buffer is not).
bool readable(const py::array& a)
{
	if (reinterpret_cast<std::uintptr_t>(a.data()) % alignof(double) != 0) return false;
	for (py::ssize_t i = 0; i < a.ndim(); ++i)
		if (a.strides(i) < 0 || a.strides(i) % kDouble != 0) return false;
	return true;
}

py::array readableCopy(py::array a)
{
	return readable(a) ? a : py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
}
}  // namespace

py::array textArray(const std::vector<std::string_view>& strings)
{
	const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(strings.size())};
	py::array out(py::dtype("O"), shape);
	auto** slots = static_cast<PyObject**>(out.mutable_data());
	for (std::size_t i = 0; i < strings.size(); ++i)
	{
		PyObject* text =
			PyUnicode_DecodeUTF8(strings[i].data(), static_cast<py::ssize_t>(strings[i].size()), "replace");
		if (!text) throw py::error_already_set();
		Py_XDECREF(slots[i]);
		slots[i] = text;
	}
	return out;
}

std::string shapeText(const std::vector<Eigen::Index>& shape)
{
	std::string text = "(";
	for (std::size_t i = 0; i < shape.size(); ++i)
	{
		if (i > 0) text += ", ";
		text += shape[i] == kAny ? "n" : std::to_string(shape[i]);
	}
	return text + (shape.size() == 1 ? ",)" : ")");
}

ArrayArg::ArrayArg(py::array array, Eigen::Index rows, Eigen::Index cols, Eigen::Index row_step, Eigen::Index col_step)
	: array_(std::move(array)),
	  view_(
		  static_cast<const double*>(array_.data()), rows, cols,
		  Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>(col_step, row_step))
{}

ArrayArg ArrayArg::vector(py::handle object, const char* name, Eigen::Index size)
{
	const std::string expected = shapeText({size});
	py::array a = numbers(object, name, expected);
	if (a.ndim() != 1 || (size != kAny && a.shape(0) != size)) wrongShape(name, expected, a);
	a = readableCopy(a);
	return ArrayArg(a, a.shape(0), 1, a.strides(0) / kDouble, a.shape(0));
}

ArrayArg ArrayArg::matrix(py::handle object, const char* name, Eigen::Index rows, Eigen::Index cols)
{
	const std::string expected = shapeText({rows, cols});
	py::array a = numbers(object, name, expected);
	if (a.ndim() != 2 || (rows != kAny && a.shape(0) != rows) || (cols != kAny && a.shape(1) != cols))
		wrongShape(name, expected, a);
	a = readableCopy(a);
	return ArrayArg(a, a.shape(0), a.shape(1), a.strides(0) / kDouble, a.strides(1) / kDouble);
}

ArrayArg ArrayArg::pairs(py::handle object, const char* name, Eigen::Index n)
{
	const std::string expected =
		shapeText({n, 2}) + " or " + (n == kAny ? std::string("(2n,)") : "(" + std::to_string(2 * n) + ",)");
	py::array a = numbers(object, name, expected);
	a = readableCopy(a);
	if (a.ndim() == 2 && a.shape(1) == 2 && (n == kAny || a.shape(0) == n))
		return ArrayArg(a, a.shape(0), 2, a.strides(0) / kDouble, a.strides(1) / kDouble);
	if (a.ndim() == 1 && a.shape(0) % 2 == 0 && (n == kAny || a.shape(0) == 2 * n))
		return ArrayArg(a, a.shape(0) / 2, 2, 2 * (a.strides(0) / kDouble), a.strides(0) / kDouble);
	wrongShape(name, expected, a);
}

}  // namespace tfservo::python
