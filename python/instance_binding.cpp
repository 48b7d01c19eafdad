// mrta.Instance (env/instance.hpp) and where instances come from:
//   Instance(waypoints (N, 2), starts (K, 2) | None, name): the caller's, in its own units
//   load_instance(path): a .tsp, .json or .csv file (env/loaders.hpp)
//   generate(n, seed, clusters=0, spread=0.05, family=""): uniform, NumPy-exact
//     (numpy.random.default_rng(seed).random((n, 2))), or Gaussian blobs (env/generators.hpp),
//     or instance (family, n, seed) of `mrta bench shift` (benchmarks/suite/shift_families.hpp)
//   Instance.save(path): the JSON format, which `mrta solve --instance` reads
// Its arrays (waypoints, starts) are float64 copies.
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "benchmarks/suite/shift_families.hpp"
#include "env/generators.hpp"
#include "env/instance.hpp"
#include "env/loaders.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"

namespace mrta::python {

void bind_instance(py::module_& m) {
  py::class_<Instance>(m, "Instance", "N waypoints (and optional K docks) in the instance's own units")
      .def(py::init([](py::handle waypoints, py::handle starts, std::string name) {
             Instance instance;
             instance.name = std::move(name);
             instance.waypoints = points_from(waypoints, "waypoints");
             instance.starts = starts.is_none() ? Points(0, 2) : points_from(starts, "starts");
             return instance;
           }),
           py::arg("waypoints"), py::arg("starts") = py::none(), py::arg("name") = "array")
      .def_property_readonly("name", [](const Instance& i) { return i.name; })
      .def_property_readonly("waypoints", [](const Instance& i) { return points_array(i.waypoints); })
      .def_property_readonly("starts", [](const Instance& i) { return points_array(i.starts); })
      .def_property_readonly("edge_weight", [](const Instance& i) { return std::string(to_string(i.edge_weight)); })
      .def("__len__", &Instance::size)
      .def("__repr__",
           [](const Instance& i) {
             return "<mrta.Instance '" + i.name + "': " + std::to_string(i.size()) + " waypoints, " +
                    std::to_string(i.starts.rows()) + " starts>";
           })
      .def("save", [](const Instance& i, const std::filesystem::path& path) { save_json(i, path); }, py::arg("path"));

  m.def("load_instance", [](const std::filesystem::path& path) { return load_instance(path); }, py::arg("path"),
        "An instance file: .tsp (TSPLIB), .json or .csv");
  m.def(
      "generate",
      [](int n, std::uint64_t seed, int clusters, double spread, const std::string& family) {
        if (n < 1) throw py::value_error("n must be >= 1, got " + std::to_string(n));
        if (clusters < 0) throw py::value_error("clusters must be >= 0 (0: uniform), got " + std::to_string(clusters));
        if (!family.empty() && clusters > 0)
          throw py::value_error("family '" + family + "' and clusters=" + std::to_string(clusters) +
                                ": give one of them, not both");
        if (!family.empty()) return bench::shift_instance(family, n, seed);
        return clusters > 0 ? clustered_instance(n, seed, {clusters, spread}) : uniform_instance(n, seed);
      },
      py::arg("n"), py::kw_only(), py::arg("seed") = 0, py::arg("clusters") = 0, py::arg("spread") = ClusteredDef{}.spread,
      py::arg("family") = "",
      "n waypoints, uniform on [0,1)^2 exactly as numpy.random.default_rng(seed).random((n, 2)), from Gaussian "
      "blobs, or instance (family, n, seed) of `mrta bench shift`, waypoint 0 its shared depot");
}

}  // namespace mrta::python
