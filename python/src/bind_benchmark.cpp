// _coopdyn._benchmark: the C++ side of bench/python_overhead.py — the same call timed in a C++
// loop inside the Python process, so that the Python and C++ timings can be interleaved and share
// the machine's slow spells. Not part of the package's API.
#include <chrono>

#include "arrays.hpp"
#include "bindings.hpp"
#include "coopdyn/algorithms/dynamics.hpp"
#include "robot_data.hpp"

namespace coopdyn::python {

void bindBenchmark(py::module_& m) {
  py::module_ benchmark = m.def_submodule("_benchmark", "C++ timing loops for bench/python_overhead.py");
  benchmark.def(
      "rnea_seconds_per_call",
      [](const RobotModel& model, PythonRobotData& data, py::handle q, py::handle v, py::handle a, long calls) {
        const Eigen::Index n = model.nv();
        const VectorArgument q_in(q, n, "q"), v_in(v, n, "v"), a_in(a, n, "a");
        const auto start = std::chrono::steady_clock::now();
        for (long k = 0; k < calls; ++k) rnea(model, *data.data, q_in.map(), v_in.map(), a_in.map());
        const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
        return elapsed.count() / static_cast<double>(calls);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("a"), py::arg("calls"),
      "Seconds per rnea call, timed in C++ over `calls` calls.");
}

}  // namespace coopdyn::python
