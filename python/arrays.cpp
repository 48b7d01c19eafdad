#include "python/arrays.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace mrta::python {

namespace {

py::array as_array(py::handle object, const std::string& name, const char* what) {
  py::array array = py::array::ensure(object);
  if (!array) throw py::value_error(name + " must be " + what + ", got " + std::string(py::str(object.get_type())));
  return array;
}

void expect_shape(const py::array& array, const std::string& name, std::vector<py::ssize_t> shape, const char* names) {
  // A negative entry of `shape` takes any length >= 1.
  bool ok = array.ndim() == static_cast<py::ssize_t>(shape.size());
  for (std::size_t d = 0; ok && d < shape.size(); ++d) {
    const py::ssize_t length = array.shape(static_cast<py::ssize_t>(d));
    ok = shape[d] < 0 ? length >= 1 : length == shape[d];
  }
  if (ok) return;
  std::string expected = "(";
  for (std::size_t d = 0; d < shape.size(); ++d)
    expected += (d ? ", " : "") + (shape[d] < 0 ? std::string("any") : std::to_string(shape[d]));
  if (shape.size() == 1) expected += ",";
  throw py::value_error(name + " must have shape " + names + " = " + expected + "), got " + shape_text(array));
}

}  // namespace

std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d) text += (d ? ", " : "") + std::to_string(array.shape(d));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

Labels labels_from(py::handle object, const std::string& name, const char* dims, int rows, int n, int robots,
                   int ignored) {
  py::array array = as_array(object, name, "an integer array");
  const char kind = array.dtype().kind();
  if (kind != 'i' && kind != 'u')
    throw py::value_error(name + " must have an integer dtype (robot indices), got " + std::string(py::str(array.dtype())));
  expect_shape(array, name, {rows, n}, dims);
  if (rows < 0) rows = static_cast<int>(array.shape(0));
  const auto values = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(array);
  const std::int64_t* data = values.data();
  Labels labels(rows, n);
  for (int r = 0; r < rows; ++r)
    for (int i = 0; i < n; ++i) {
      const std::int64_t label = data[static_cast<std::size_t>(r) * n + i];
      if (i != ignored && (label < 0 || label >= robots))
        throw py::value_error(name + "[" + std::to_string(r) + ", " + std::to_string(i) + "] = " + std::to_string(label) +
                              " is not a robot index in [0, " + std::to_string(robots) + ")");
      labels(r, i) = i == ignored ? 0 : static_cast<int>(label);
    }
  return labels;
}

Batch batch_from(py::handle object, const std::string& name, int m, int n, int c) {
  py::array array = as_array(object, name, "a float array");
  if (array.dtype().kind() != 'f')
    throw py::value_error(name + " must have a float dtype (float32 or float64), got " + std::string(py::str(array.dtype())));
  expect_shape(array, name, {m, n, c}, "(M, N, K)");
  const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  Batch batch(m, n, c);
  std::copy(values.data(), values.data() + values.size(), batch.data.data());
  if (!batch.data.allFinite()) throw py::value_error(name + " contains NaN or infinity");
  return batch;
}

Points points_from(py::handle object, const std::string& name, bool allow_empty) {
  py::array array = as_array(object, name, "a (rows, 2) array of coordinates");
  const char kind = array.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error(name + " must hold numbers, got dtype " + std::string(py::str(array.dtype())));
  if (array.ndim() != 2 || array.shape(1) != 2 || (!allow_empty && array.shape(0) == 0))
    throw py::value_error(name + " must have shape (rows, 2)" + (allow_empty ? "" : " with rows >= 1") + ", got " +
                          shape_text(array));
  const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  Points points(array.shape(0), 2);
  for (py::ssize_t i = 0; i < array.shape(0); ++i) {
    points(i, 0) = values.at(i, 0);
    points(i, 1) = values.at(i, 1);
  }
  if (!points.allFinite()) throw py::value_error(name + " contains NaN or infinity");
  return points;
}

py::array_t<float> float32_array(const double* data, std::vector<py::ssize_t> shape) {
  py::array_t<float> out(shape);
  float* dst = out.mutable_data();
  for (py::ssize_t i = 0; i < out.size(); ++i) dst[i] = static_cast<float>(data[i]);
  return out;
}

py::array_t<double> float64_array(const double* data, std::vector<py::ssize_t> shape) {
  py::array_t<double> out(shape);
  std::copy(data, data + out.size(), out.mutable_data());
  return out;
}

py::array_t<double> points_array(const Points& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.rows()), py::ssize_t{2}});
  auto view = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    view(i, 0) = points(i, 0);
    view(i, 1) = points(i, 1);
  }
  return out;
}

}  // namespace mrta::python
