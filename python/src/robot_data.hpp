// RobotData as the Python package holds it. The data object is shared (std::shared_ptr) between
// this wrapper and the views of its result fields, each made once, read-only, when the wrapper
// is: returning a result costs a new reference, not a new array. A view keeps the data alive
// through a capsule of its own, not through the wrapper, so that wrapper and views make no
// reference cycle; a view kept after the wrapper is gone still reads the last result.
#pragma once

#include <memory>

#include <pybind11/pybind11.h>

#include "coopdyn/model/robot_data.hpp"

namespace coopdyn::python {

namespace py = pybind11;

struct PythonRobotData {
  explicit PythonRobotData(const RobotModel& model);

  std::shared_ptr<RobotData> data;
  py::object tau;            ///< view of data->tau, (nv,)
  py::object ddq;            ///< view of data->ddq, (nv,)
  py::object M;              ///< view of data->M, (nv, nv), column-major
  py::object C;              ///< view of data->C, (nv, nv)
  py::object J;              ///< view of data->J, (6, nv)
  py::object joint_inertia;  ///< view of data->joint_inertia, (nv,)
};

}  // namespace coopdyn::python
