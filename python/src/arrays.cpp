#include "arrays.hpp"

#include <cmath>
#include <sstream>

namespace coopdyn::python {

namespace {

constexpr int kFloat64 = py::detail::npy_api::NPY_DOUBLE_;

// The array's dtype as NumPy names it ("int64", "float32").
std::string dtypeName(py::handle array) { return py::str(array.attr("dtype")); }

std::string shapeOf(const py::detail::PyArray_Proxy* a) {
  std::ostringstream text;
  text << "(";
  for (int k = 0; k < a->nd; ++k) text << (k ? ", " : "") << a->dimensions[k];
  text << (a->nd == 1 ? ",)" : ")");
  return text.str();
}

bool isFloat64(const py::detail::PyArray_Proxy* a) {
  const auto* descr = py::detail::array_descriptor_proxy(a->descr);
  return descr->type_num == kFloat64 && descr->byteorder != '>';
}

// The argument as an ndarray: itself when it is one (a float64 one, else TypeError), or a float64
// copy of a sequence of numbers.
py::object asFloat64Array(py::handle argument, const char* name) {
  if (py::isinstance<py::array>(argument)) {
    if (!isFloat64(py::detail::array_proxy(argument.ptr()))) {
      throw py::type_error(std::string(name) + ": expected a float64 array, got " + dtypeName(argument));
    }
    return py::reinterpret_borrow<py::object>(argument);
  }
  if (argument.is_none() || py::isinstance<py::str>(argument) || py::isinstance<py::bytes>(argument)) {
    throw py::type_error(std::string(name) + ": expected a float64 array, got " +
                         std::string(py::str(argument.get_type().attr("__name__"))));
  }
  try {
    return py::array_t<double, py::array::c_style | py::array::forcecast>(py::reinterpret_borrow<py::object>(argument));
  } catch (const py::error_already_set&) {
    throw py::type_error(std::string(name) + ": expected a float64 array or a sequence of numbers, got " +
                         std::string(py::str(argument.get_type().attr("__name__"))));
  }
}

void demandShape(const py::detail::PyArray_Proxy* a, std::initializer_list<Eigen::Index> shape, const char* name) {
  bool fits = a->nd == static_cast<int>(shape.size());
  int k = 0;
  for (Eigen::Index n : shape) {
    if (fits && n >= 0 && a->dimensions[k] != n) fits = false;
    ++k;
  }
  if (!fits) throw py::value_error(std::string(name) + ": expected shape " + shapeText(shape) + ", got " + shapeOf(a));
}

}  // namespace

std::string shapeText(std::initializer_list<Eigen::Index> shape) {
  std::ostringstream text;
  text << "(";
  int k = 0;
  for (Eigen::Index n : shape) {
    text << (k++ ? ", " : "");
    if (n >= 0) {
      text << n;
    } else {
      text << "n";
    }
  }
  text << (shape.size() == 1 ? ",)" : ")");
  return text.str();
}

VectorArgument::VectorArgument(py::handle argument, Eigen::Index n, const char* name) {
  // The common case first, with no new reference: a contiguous float64 vector of the right size.
  if (py::isinstance<py::array>(argument)) {
    const auto* a = py::detail::array_proxy(argument.ptr());
    if (isFloat64(a) && a->nd == 1 && (n < 0 || a->dimensions[0] == n) && a->strides[0] == sizeof(double)) {
      data_ = reinterpret_cast<const double*>(a->data);
      size_ = a->dimensions[0];
      return;
    }
  }
  converted_ = asFloat64Array(argument, name);
  demandShape(py::detail::array_proxy(converted_.ptr()), {n}, name);
  converted_ = py::array_t<double, py::array::c_style | py::array::forcecast>(converted_);
  const auto* a = py::detail::array_proxy(converted_.ptr());
  data_ = reinterpret_cast<const double*>(a->data);
  size_ = a->dimensions[0];
}

Eigen::VectorXd vectorCopy(py::handle argument, Eigen::Index n, const char* name) {
  return VectorArgument(argument, n, name).map();
}

Eigen::MatrixXd matrixArgument(py::handle argument, Eigen::Index rows, Eigen::Index cols, const char* name) {
  const py::object array = asFloat64Array(argument, name);
  const auto* a = py::detail::array_proxy(array.ptr());
  demandShape(a, {rows, cols}, name);
  const Eigen::Index r = a->dimensions[0], c = a->dimensions[1];
  using Strides = Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>;
  const Eigen::Map<const Eigen::MatrixXd, 0, Strides> in(reinterpret_cast<const double*>(a->data), r, c,
                                                         Strides(a->strides[1] / 8, a->strides[0] / 8));
  if (a->strides[0] % 8 != 0 || a->strides[1] % 8 != 0) {
    return matrixArgument(py::array_t<double, py::array::c_style | py::array::forcecast>(array), rows, cols, name);
  }
  return in;
}

Transform transformArgument(py::handle argument, const char* name) {
  const Eigen::Matrix4d X = matrixArgument(argument, 4, 4, name);
  const Eigen::Matrix3d R = X.topLeftCorner<3, 3>();
  if (!X.allFinite()) throw py::value_error(std::string(name) + ": expected finite entries");
  if (X.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    throw py::value_error(std::string(name) + ": expected a homogeneous transform, its last row [0, 0, 0, 1]");
  }
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-9 || R.determinant() < 0) {
    throw py::value_error(std::string(name) + ": expected a rotation in the upper-left 3 × 3 block (orthonormal, det +1)");
  }
  return Transform(R, X.topRightCorner<3, 1>());
}

py::array_t<double> homogeneousMatrix(const Transform& X) {
  py::array_t<double> out({4, 4});
  auto m = out.mutable_unchecked<2>();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      m(i, j) = i == 3 ? (j == 3 ? 1.0 : 0.0) : (j == 3 ? X.translation()[i] : X.rotation()(i, j));
    }
  }
  return out;
}

namespace {
py::array_t<double> stacked(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
  py::array_t<double> out(6);
  auto v = out.mutable_unchecked<1>();
  for (int k = 0; k < 3; ++k) {
    v(k) = linear[k];
    v(k + 3) = angular[k];
  }
  return out;
}
}  // namespace

py::array_t<double> sixVector(const Motion& m) { return stacked(m.linear(), m.angular()); }
py::array_t<double> sixVector(const Force& f) { return stacked(f.linear(), f.angular()); }

py::array_t<double> vectorView(const double* data, Eigen::Index n, py::handle owner) {
  return py::array_t<double>({n}, {static_cast<Eigen::Index>(sizeof(double))}, data, owner);
}

py::array_t<double> matrixView(const double* data, Eigen::Index rows, Eigen::Index cols, py::handle owner) {
  const auto s = static_cast<Eigen::Index>(sizeof(double));
  return py::array_t<double>({rows, cols}, {s, s * rows}, data, owner);
}

}  // namespace coopdyn::python
