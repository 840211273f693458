// Shared helpers of the Python bindings: NumPy in (any float64-convertible layout, converted
// once to a C-contiguous float64 copy) and out (fresh arrays, or read-only views whose base
// keeps their owner alive).
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <string>

#include "rodyn/core/error.hpp"

namespace rodyn {
namespace py_bind {

namespace py = pybind11;

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// A 1-D array of n values (any float64-convertible input) as an Eigen vector (a copy).
inline Eigen::VectorXd vector_in(const Array& a, Eigen::Index n, const char* what) {
  if (a.ndim() != 1 || a.shape(0) != n)
    throw SizeError(std::string(what) + ": expected a 1-D array of " + std::to_string(n) +
                    " values, got shape " +
                    std::string(py::str(py::tuple(
                        py::cast(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))))));
  return Eigen::Map<const Eigen::VectorXd>(a.data(), n);
}

/// A 2-D (N, cols) array as a row-major matrix (a copy).
inline RowMatrix matrix_in(const Array& a, Eigen::Index cols, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != cols)
    throw SizeError(std::string(what) + ": expected a 2-D array (N, " + std::to_string(cols) +
                    "), got " + std::to_string(a.ndim()) + " dimensions" +
                    (a.ndim() == 2 ? " with " + std::to_string(a.shape(1)) + " columns" : ""));
  return Eigen::Map<const RowMatrix>(a.data(), a.shape(0), cols);
}

/// A fresh NumPy copy of a vector or matrix.
inline py::array copy_out(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}
inline py::array copy_out(const Eigen::MatrixXd& A) {
  py::array_t<double> out({A.rows(), A.cols()});
  auto r = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < A.cols(); ++j) r(i, j) = A(i, j);
  return out;
}
/// A row-major N × k matrix as an (N, k) array.
inline py::array copy_rows(const RowMatrix& X) {
  py::array_t<double> out({X.rows(), X.cols()});
  std::copy(X.data(), X.data() + X.size(), out.mutable_data());
  return out;
}
/// N × (rows·cols) row-major rows as an (N, rows, cols) array.
inline py::array copy_out3(const RowMatrix& X, Eigen::Index rows, Eigen::Index cols) {
  py::array_t<double> out({X.rows(), rows, cols});
  std::copy(X.data(), X.data() + X.size(), out.mutable_data());
  return out;
}

/// A read-only view of a column-major matrix (or vector) owned by `owner`: its base keeps the
/// owner (and whatever the owner keeps) alive; writing into it raises.
inline py::array view(const Eigen::MatrixXd& A, py::handle owner) {
  py::array a(py::dtype::of<double>(), {A.rows(), A.cols()},
              {static_cast<py::ssize_t>(sizeof(double)),
               static_cast<py::ssize_t>(sizeof(double) * A.rows())},
              A.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}
inline py::array view(const Eigen::VectorXd& v, py::handle owner) {
  py::array a(py::dtype::of<double>(), {v.size()}, {static_cast<py::ssize_t>(sizeof(double))},
              v.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

void bind_errors(py::module_& m);
void bind_model(py::module_& m);
void bind_dynamics(py::module_& m);
void bind_batch(py::module_& m);
void bind_sim(py::module_& m);

}  // namespace py_bind
}  // namespace rodyn
