// stride.Error (a RuntimeError) and stride.InputError (also a ValueError): the C++ InputError with the message the
// CLI prints after "error: ", and its file, field and problem as attributes. Other std::runtime_error become
// stride.Error, std::invalid_argument ValueError.
#include <pybind11/pybind11.h>

#include <stdexcept>

#include "planner/core/input_error.h"
#include "python/bindings.h"

namespace stride::py {

namespace pyb = pybind11;

void bindErrors(pyb::module_& m) {
  // Created once and never freed (exception types live as long as the interpreter).
  static PyObject* error =
      PyErr_NewExceptionWithDoc("stride._stride.Error", "Base class of stride's errors.", PyExc_RuntimeError, nullptr);
  static PyObject* input_error = PyErr_NewExceptionWithDoc(
      "stride._stride.InputError",
      "Bad input (a scene, an option, a file): the message the CLI prints after 'error: ' (its exit code 2). "
      "Attributes: file, field, problem.",
      pyb::make_tuple(pyb::handle(error), pyb::handle(PyExc_ValueError)).ptr(), nullptr);
  m.attr("Error") = pyb::handle(error);
  m.attr("InputError") = pyb::handle(input_error);
  pyb::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      pyb::object exc = pyb::handle(input_error)(e.what());
      exc.attr("file") = e.file(), exc.attr("field") = e.field(), exc.attr("problem") = e.problem();
      PyErr_SetObject(input_error, exc.ptr());
    } catch (const pyb::builtin_exception& e) {
      e.set_error();  // pybind11's own (cast_error, stop_iteration, ...): their Python types
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::runtime_error& e) {
      PyErr_SetString(error, e.what());
    }
  });
}

}  // namespace stride::py
