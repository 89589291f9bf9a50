#pragma once

// NumPy views of Eigen vectors without copies: a writable view for the buffers that callbacks
// fill (outputs, derivatives, next discrete states), a read-only one for values a Python caller
// may look at but not change behind the Context's back (input values, state). A view refers to
// memory owned elsewhere: `base` keeps that owner alive (none: valid only during a callback).

#include <pybind11/numpy.h>

#include <Eigen/Core>

namespace rcdpr::python {

inline pybind11::array_t<double> WritableView(Eigen::Ref<Eigen::VectorXd> vector,
                                              pybind11::handle base = pybind11::none()) {
  return pybind11::array_t<double>({vector.size()}, {static_cast<Eigen::Index>(sizeof(double))}, vector.data(), base);
}

inline pybind11::array_t<double> ReadOnlyView(const double* data, Eigen::Index size, pybind11::handle base) {
  pybind11::array_t<double> view({size}, {static_cast<Eigen::Index>(sizeof(double))}, data, base);
  pybind11::detail::array_proxy(view.ptr())->flags &= ~pybind11::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

}  // namespace rcdpr::python
