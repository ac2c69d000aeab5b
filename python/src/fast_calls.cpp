// The speed work of the Python package, fenced here (docs/python.md, "Speed").
//
// pybind11's dispatcher costs about half a microsecond per call on the project's machine — as
// much as the PUMA 560's whole RNEA. The hottest single-robot calls (rnea, aba, crba,
// nonlinear_effects, gravity_torques) are therefore also bound as plain CPython vectorcall
// functions: a call with positional arguments only, a RobotModel, its RobotData and contiguous
// float64 arrays of the right size runs the algorithm directly and returns the data object's
// cached view. Anything else — keywords, a list, a wrong shape, an error in the algorithm — goes
// to the pybind11 binding of the same name, which converts, checks and raises as documented.
// The fast path changes nothing a caller can observe but the time.
#include <array>
#include <string>

#include "arrays.hpp"
#include "bindings.hpp"
#include "coopdyn/algorithms/dynamics.hpp"
#include "robot_data.hpp"

namespace coopdyn::python {

namespace {

using VectorMap = Eigen::Map<const Eigen::VectorXd>;

// The C++ object behind a bound instance of T, or null when the argument is not one.
template <typename T>
T* boundInstance(PyObject* argument) {
  py::detail::type_caster_generic caster(typeid(T));
  if (!caster.load(argument, false)) return nullptr;
  return static_cast<T*>(caster.value);
}

// A contiguous float64 vector of n entries, mapped; false for anything else.
bool contiguousVector(PyObject* argument, Eigen::Index n, const double** data) {
  if (!py::isinstance<py::array>(argument)) return false;
  const auto* a = py::detail::array_proxy(argument);
  const auto* descr = py::detail::array_descriptor_proxy(a->descr);
  if (descr->type_num != py::detail::npy_api::NPY_DOUBLE_ || descr->byteorder == '>' || a->nd != 1 ||
      a->dimensions[0] != n || a->strides[0] != sizeof(double)) {
    return false;
  }
  *data = reinterpret_cast<const double*>(a->data);
  return true;
}

// One algorithm: how many joint vectors it takes, and what it writes and returns.
struct Rnea {
  static constexpr int kVectors = 3;
  static const py::object& run(const RobotModel& model, PythonRobotData& d, const std::array<VectorMap, 3>& x) {
    rnea(model, *d.data, x[0], x[1], x[2]);
    return d.tau;
  }
};
struct Aba {
  static constexpr int kVectors = 3;
  static const py::object& run(const RobotModel& model, PythonRobotData& d, const std::array<VectorMap, 3>& x) {
    aba(model, *d.data, x[0], x[1], x[2]);
    return d.ddq;
  }
};
struct NonlinearEffects {
  static constexpr int kVectors = 2;
  static const py::object& run(const RobotModel& model, PythonRobotData& d, const std::array<VectorMap, 2>& x) {
    nonLinearEffects(model, *d.data, x[0], x[1]);
    return d.tau;
  }
};
struct GravityTorques {
  static constexpr int kVectors = 1;
  static const py::object& run(const RobotModel& model, PythonRobotData& d, const std::array<VectorMap, 1>& x) {
    gravityTorques(model, *d.data, x[0]);
    return d.tau;
  }
};
struct Crba {
  static constexpr int kVectors = 1;
  static const py::object& run(const RobotModel& model, PythonRobotData& d, const std::array<VectorMap, 1>& x) {
    crba(model, *d.data, x[0]);
    return d.M;
  }
};

// The pybind11 binding each fast function hands over to, and the fast function's definition.
template <typename Call>
struct Registration {
  static inline PyObject* binding = nullptr;
  static inline std::string doc;
  static inline PyMethodDef method{};
};

template <typename Call, std::size_t... k>
bool mapVectors(PyObject* const* args, Eigen::Index n, std::array<const double*, Call::kVectors>& data,
                std::index_sequence<k...>) {
  return (contiguousVector(args[2 + k], n, &data[k]) && ...);
}

template <typename Call>
PyObject* fastCall(PyObject*, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  if (kwnames == nullptr && nargs == 2 + Call::kVectors) {
    try {
      const RobotModel* model = boundInstance<RobotModel>(args[0]);
      PythonRobotData* data = model ? boundInstance<PythonRobotData>(args[1]) : nullptr;
      std::array<const double*, Call::kVectors> vectors{};
      if (data && mapVectors<Call>(args, model->nv(), vectors, std::make_index_sequence<Call::kVectors>{})) {
        const auto maps = [&]<std::size_t... k>(std::index_sequence<k...>) {
          return std::array<VectorMap, Call::kVectors>{VectorMap(vectors[k], model->nv())...};
        }(std::make_index_sequence<Call::kVectors>{});
        PyObject* result = Call::run(*model, *data, maps).ptr();
        Py_INCREF(result);
        return result;
      }
    } catch (...) {
      // The binding runs it again and says what is wrong.
    }
  }
  return PyObject_Vectorcall(Registration<Call>::binding, args, static_cast<std::size_t>(nargs), kwnames);
}

template <typename Call>
void replaceWithFastCall(py::module_& m, const char* name) {
  using R = Registration<Call>;
  const py::object binding = m.attr(name);
  R::binding = binding.inc_ref().ptr();  // held for the life of the process, as the module's functions are
  R::doc = py::str(binding.attr("__doc__"));
  R::method = {name, reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&fastCall<Call>)),
               METH_FASTCALL | METH_KEYWORDS, R::doc.c_str()};
  const py::object fast = py::reinterpret_steal<py::object>(PyCFunction_NewEx(&R::method, nullptr, m.attr("__name__").ptr()));
  if (!fast) throw py::error_already_set();
  m.attr(name) = fast;
}

}  // namespace

void bindFastCalls(py::module_& m) {
  replaceWithFastCall<Rnea>(m, "rnea");
  replaceWithFastCall<Aba>(m, "aba");
  replaceWithFastCall<NonlinearEffects>(m, "nonlinear_effects");
  replaceWithFastCall<GravityTorques>(m, "gravity_torques");
  replaceWithFastCall<Crba>(m, "crba");
}

}  // namespace coopdyn::python
