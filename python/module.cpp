// The _mrta extension module (import it as `mrta`, python/mrta/__init__.py).
// Every mrta::Error becomes mrta.Error, a ValueError with the same message.
#include <pybind11/pybind11.h>

#include "env/error.hpp"
#include "python/bindings.hpp"

PYBIND11_MODULE(_mrta, m) {
  m.doc() = "mrta's C++ core: the batched task-allocation environment, solvers and registries";
  pybind11::register_exception<mrta::Error>(m, "Error", PyExc_ValueError);
  mrta::python::bind_instance(m);
  mrta::python::bind_env(m);
  mrta::python::bind_solve(m);
  mrta::python::bind_registry(m);
}
