// NumPy arrays across the binding. Inputs are checked here, each failure a
// ValueError naming the argument ("actions must have shape (M, N) = (32, 100),
// got (32, 99)"); outputs are fresh arrays that the caller owns (no view into
// the environment's buffers, so nothing returned changes at a later call).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "env/batch.hpp"
#include "env/instance.hpp"

namespace mrta::python {

namespace py = pybind11;

// An integer array (any integer dtype; a list of ints too) of shape (rows, n)
// (rows < 0: any number of rows), named `dims` in messages ("(M, N)"), every
// entry a robot index in [0, robots) except column `ignored` (a shared depot's,
// -1 for none), whose value is not read.
Labels labels_from(py::handle array, const std::string& name, const char* dims, int rows, int n, int robots,
                   int ignored);

// A float array (float32 or float64) of shape (m, n, c) with finite entries.
Batch batch_from(py::handle array, const std::string& name, int m, int n, int c);

// A (rows, 2) array of finite numbers (any real dtype), rows >= 1 unless allow_empty.
Points points_from(py::handle array, const std::string& name, bool allow_empty = false);

// Fresh arrays of the given shape, row-major, from `data` (as many entries as the shape holds).
py::array_t<float> float32_array(const double* data, std::vector<py::ssize_t> shape);
py::array_t<double> float64_array(const double* data, std::vector<py::ssize_t> shape);
py::array_t<double> points_array(const Points& points);  // (rows, 2)

// "(32, 99)": an array's shape as Python prints it.
std::string shape_text(const py::array& array);

}  // namespace mrta::python
