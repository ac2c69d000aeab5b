// The extension module _coopdyn, wrapped by the package `coopdyn` (python/coopdyn/__init__.py).
// The library's errors become Python's: InputError → coopdyn.InputError (a ValueError, with the
// file, line, column and field), ContractError → ValueError, NumericalError →
// coopdyn.NumericalError (an ArithmeticError), InfeasibleError → coopdyn.InfeasibleError (a
// NumericalError).
#include "bindings.hpp"

#include "coopdyn/common/error.hpp"

namespace {

using namespace coopdyn;
namespace py = pybind11;

}  // namespace

PYBIND11_MODULE(_coopdyn, m) {
  m.doc() = "coopdyn's C++ library: several robots handling one object together (see the package coopdyn)";
  m.attr("__version__") = COOPDYN_VERSION_STRING;

  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<NumericalError> numerical_error(m, "NumericalError", PyExc_ArithmeticError);
  static py::exception<InfeasibleError> infeasible_error(m, "InfeasibleError", numerical_error.ptr());
  input_error.doc() = "A user's input is wrong; str() is 'file:line:col: field: message', the parts in .file, .line, .column, .field.";
  numerical_error.doc() = "A well-posed problem cannot be solved as posed (a singular grasp, an unreachable pose).";
  infeasible_error.doc() = "The physics forbids it: no forces within the limits realise the request.";
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const InputError& error) {
      py::object instance = py::handle(input_error.ptr())(error.what());
      const InputLocation& where = error.location();
      instance.attr("file") = where.file;
      instance.attr("line") = where.line;
      instance.attr("column") = where.column;
      instance.attr("field") = where.field;
      instance.attr("message") = error.message();
      PyErr_SetObject(input_error.ptr(), instance.ptr());
    } catch (const InfeasibleError& error) {
      PyErr_SetString(infeasible_error.ptr(), error.what());
    } catch (const NumericalError& error) {
      PyErr_SetString(numerical_error.ptr(), error.what());
    } catch (const ContractError& error) {
      PyErr_SetString(PyExc_ValueError, error.message().c_str());
    }
  });

  coopdyn::python::bindModel(m);
  coopdyn::python::bindAlgorithms(m);
  coopdyn::python::bindFastCalls(m);
  coopdyn::python::bindCooperative(m);
  coopdyn::python::bindDistribution(m);
  coopdyn::python::bindMobility(m);
  coopdyn::python::bindScenarios(m);
  coopdyn::python::bindBenchmark(m);
}
