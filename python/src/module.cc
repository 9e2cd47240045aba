// The _vprbench extension: the engine's evaluation, data loading, techniques and runs, for `import vprbench`
// (python/vprbench/__init__.py re-exports these; docs/python.md). Every long call releases the GIL; every
// vprbench::Error reaches Python as vprbench.Error with the CLI's one-line message.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "vprbench/core/error.h"
#include "vprbench/core/version.h"
#include "vprbench/pipeline/interrupt_watch.h"

namespace py = pybind11;

PYBIND11_MODULE(_vprbench, m) {
  m.doc() = "vprbench's C++ engine (use the package: import vprbench)";
  m.attr("__version__") = vprbench::kVersion;
  static py::exception<vprbench::Error> error(m, "Error");
  error.doc() = "Bad input or failed work, with the one-line message the vprbench CLI prints.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const vprbench::pipeline::RunInterrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const vprbench::Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });
  vprbench::python::bind_data(m);
  vprbench::python::bind_evaluate(m);
  vprbench::python::bind_techniques(m);
  vprbench::python::bind_run(m);
}
