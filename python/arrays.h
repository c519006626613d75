#pragma once
// NumPy arrays in and out: point lists as (n, 2) float64 arrays, series as 1-D arrays, rows of numbers as (T, k).
#include <pybind11/numpy.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "planner/geometry/vec2.h"

namespace stride::py {

using DoubleArray = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

/// (n, 2) array of the points.
inline DoubleArray pointsArray(const std::vector<Vec2>& points) {
  DoubleArray a({static_cast<pybind11::ssize_t>(points.size()), pybind11::ssize_t{2}});
  auto r = a.mutable_unchecked<2>();
  for (size_t i = 0; i < points.size(); ++i) r(i, 0) = points[i].x(), r(i, 1) = points[i].y();
  return a;
}

/// The points of an (n, 2) array (anything NumPy converts to one); std::invalid_argument (ValueError) naming
/// `what` for another shape.
inline std::vector<Vec2> arrayPoints(const DoubleArray& a, const std::string& what) {
  if (a.ndim() != 2 || a.shape(1) != 2) throw std::invalid_argument(what + ": expected an (n, 2) array of points");
  auto r = a.unchecked<2>();
  std::vector<Vec2> points;
  for (pybind11::ssize_t i = 0; i < r.shape(0); ++i) points.emplace_back(r(i, 0), r(i, 1));
  return points;
}

/// 1-D array of the values.
template <class T>
pybind11::array_t<T> seriesArray(const std::vector<T>& v) {
  return pybind11::array_t<T>(static_cast<pybind11::ssize_t>(v.size()), v.data());
}

/// (rows, k) array filled by row(i, out): out points at k doubles.
template <class F>
DoubleArray tableArray(size_t rows, size_t k, F&& row) {
  DoubleArray a({static_cast<pybind11::ssize_t>(rows), static_cast<pybind11::ssize_t>(k)});
  double* d = a.mutable_data();
  for (size_t i = 0; i < rows; ++i) row(i, d + i * k);
  return a;
}

}  // namespace stride::py
