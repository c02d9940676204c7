// Every exception the libraries throw becomes a swarmform exception (python/swarmform/errors.py):
// input errors a swarmform.InputError (a ValueError) with .file, .line, .message, the rest a
// subclass of swarmform.SwarmformError, never a bare RuntimeError.
#include <new>
#include <stdexcept>

#include "core/error.h"
#include "core/image_decode.h"
#include "python/bindings/bindings.h"

namespace swarmform::python {

namespace {

void raise(const char* type, py::tuple args) {
  const py::object cls = py::module_::import("swarmform.errors").attr(type);
  const py::object exc = cls(*args);
  PyErr_SetObject(cls.ptr(), exc.ptr());
}

}  // namespace

void bindErrors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::error_already_set&) {
      throw;  // a Python exception (from a Python planner or controller) goes on as it is
    } catch (const py::builtin_exception&) {
      throw;
    } catch (const core::InputError& e) {
      raise("InputError", py::make_tuple(e.what(), e.file(), e.line(), e.problem(), e.expected()));
    } catch (const core::ImageDecodeError& e) {
      raise("InputError", py::make_tuple(e.what(), "", 0, e.problem(), e.expected()));
    } catch (const std::invalid_argument& e) {
      raise("InputError", py::make_tuple(e.what(), "", 0, e.what(), ""));
    } catch (const std::out_of_range& e) {
      raise("OutOfRangeError", py::make_tuple(e.what()));
    } catch (const std::logic_error& e) {
      raise("InternalError", py::make_tuple(e.what()));
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, "swarmform: out of memory");
    } catch (const std::exception& e) {  // I/O failures writing outputs and the rest
      raise("SwarmformError", py::make_tuple(e.what()));
    }
  });
}

}  // namespace swarmform::python
