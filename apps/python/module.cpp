// The compiled part of the Python package `lightpack` (docs/python.md); lightpack/__init__.py
// re-exports it.
#include "bindings.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/context.hpp"

#include <pybind11/pybind11.h>

#include <cstring>
#include <exception>
#include <string>

namespace lightpack::python {

namespace {

// The module's exception classes: made once, kept for the life of the interpreter.
PyObject* errorClass = nullptr;
PyObject* inputErrorClass = nullptr;
PyObject* contextErrorClass = nullptr;

PyObject* newException(py::module_& module, const char* name, const char* doc, py::tuple bases) {
  const std::string qualified = std::string("lightpack.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  module.attr(name) = py::reinterpret_borrow<py::object>(type);
  return type;  // the reference PyErr_NewExceptionWithDoc gave is the one kept
}

void addErrorClasses(py::module_& module) {
  const py::handle exception(PyExc_Exception), valueError(PyExc_ValueError), runtimeError(PyExc_RuntimeError);
  errorClass = newException(module, "Error", "Every error lightpack raises; its message is the one the command-line tool prints.",
                            py::make_tuple(exception));
  const py::handle error(errorClass);
  inputErrorClass = newException(module, "InputError",
                                 "A bad scene file, light, value or option: the message names the problem and where it is.",
                                 py::make_tuple(error, valueError));
  contextErrorClass = newException(module, "ContextError", "No usable OpenGL 3.3 core context could be made.",
                                   py::make_tuple(error, runtimeError));
}

// Messages may quote bytes of a file that are not UTF-8 ("last read: '\x89'"): kept as escapes.
void raise(PyObject* type, const char* message) {
  PyObject* text = PyUnicode_DecodeUTF8(message, static_cast<Py_ssize_t>(std::strlen(message)), "backslashreplace");
  PyErr_SetObject(type, text);
  Py_XDECREF(text);
}

}  // namespace

void addErrorTranslation() {
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const gl::ContextError& e) {
      raise(contextErrorClass, e.what());
    } catch (const Error& e) {
      raise(inputErrorClass, e.what());
    }
  });
}

void warn(const std::string& message) {
  if (PyErr_WarnEx(PyExc_UserWarning, message.c_str(), 1) != 0) throw py::error_already_set();
}

}  // namespace lightpack::python

PYBIND11_MODULE(_lightpack, module) {
  namespace lp = lightpack::python;
  module.doc() = "lightpack: real-time multi-light shading with OpenGL, from Python (docs/python.md)";
  module.attr("__version__") = LIGHTPACK_VERSION;
  lp::addErrorClasses(module);
  lp::addErrorTranslation();
  lp::addLights(module);
  lp::addMaterials(module);
  lp::addReference(module);
  lp::addScenes(module);
  lp::addRendering(module);
}
