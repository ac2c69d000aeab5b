// The parts of the extension module, one per layer of the library (docs/python.md).
#pragma once

#include <pybind11/pybind11.h>

namespace coopdyn::python {

namespace py = pybind11;

void bindModel(py::module_& m);          ///< RobotModel, RobotData, URDF, DH, the catalogue
void bindAlgorithms(py::module_& m);     ///< kinematics, Jacobians, RNEA, CRBA, ABA, energies, IK
void bindCooperative(py::module_& m);    ///< the cooperative model, data, state; closed-chain dynamics
void bindDistribution(py::module_& m);   ///< load distribution: criteria and limits
void bindMobility(py::module_& m);       ///< linked mobile robots: force family, cones, sweeps
void bindScenarios(py::module_& m);      ///< scenario files, runs, simulation and control loops
void bindFastCalls(py::module_& m);      ///< vectorcall fast paths of the hottest algorithms (after bindAlgorithms)
void bindBenchmark(py::module_& m);      ///< _benchmark: C++ timing loops for bench/python_overhead.py

}  // namespace coopdyn::python
