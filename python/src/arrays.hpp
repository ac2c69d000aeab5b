// NumPy arrays in and out of the bindings, in one place.
//
// In: an argument is a float64 array of exactly the documented shape. An ndarray of another
// dtype is refused (TypeError: "q: expected a float64 array, got int64") rather than converted
// behind the caller's back; a Python sequence of numbers is converted once (a copy), then checked
// like an array. A wrong shape is a ValueError: "q: expected shape (6,), got (5,)". A contiguous
// float64 array is read in place, without a copy.
//
// Out: results that live in a preallocated data object (RobotData::tau, ::M, ::J, …) are returned
// as views that keep the data object alive; every other result is a fresh array (a copy).
#pragma once

#include <string>

#include <Eigen/Core>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "coopdyn/spatial/spatial.hpp"

namespace coopdyn::python {

namespace py = pybind11;

/// A vector argument of n float64 entries (n < 0: any length), read in place when it is a
/// contiguous float64 array, else from the one copy it owns. Valid while the argument lives.
class VectorArgument {
 public:
  VectorArgument(py::handle argument, Eigen::Index n, const char* name);
  Eigen::Map<const Eigen::VectorXd> map() const { return {data_, size_}; }
  Eigen::Index size() const { return size_; }

 private:
  py::object converted_;  ///< the copy, when the argument was not already a contiguous float64 array
  const double* data_ = nullptr;
  Eigen::Index size_ = 0;
};

/// The same, copied: for an argument the library keeps (a field of a model or a state).
Eigen::VectorXd vectorCopy(py::handle argument, Eigen::Index n, const char* name);

/// A rows × cols float64 matrix argument (rows or cols < 0: any), copied into an Eigen matrix.
Eigen::MatrixXd matrixArgument(py::handle argument, Eigen::Index rows, Eigen::Index cols, const char* name);

/// A rigid transform from a 4 × 4 homogeneous matrix [R p; 0 0 0 1]: R must be a rotation (to
/// 1e-9) and the last row exact, else ValueError naming `name`.
Transform transformArgument(py::handle argument, const char* name);

/// The 4 × 4 homogeneous matrix of X (a copy).
py::array_t<double> homogeneousMatrix(const Transform& X);
/// A spatial motion or force as a 6-vector [linear; angular] (a copy).
py::array_t<double> sixVector(const Motion& m);
py::array_t<double> sixVector(const Force& f);

/// Views into memory `owner` keeps alive: a vector, and a column-major matrix.
py::array_t<double> vectorView(const double* data, Eigen::Index n, py::handle owner);
py::array_t<double> matrixView(const double* data, Eigen::Index rows, Eigen::Index cols, py::handle owner);
template <typename Derived>
py::array_t<double> view(const Eigen::PlainObjectBase<Derived>& x, py::handle owner) {
  if constexpr (Derived::ColsAtCompileTime == 1) {
    return vectorView(x.data(), x.size(), owner);
  } else {
    static_assert(!Derived::IsRowMajor, "views are of column-major matrices");
    return matrixView(x.data(), x.rows(), x.cols(), owner);
  }
}

/// "(6,)" or "(4, 4)": a shape as NumPy prints it.
std::string shapeText(std::initializer_list<Eigen::Index> shape);

}  // namespace coopdyn::python
