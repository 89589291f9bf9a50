#pragma once

// A read-only NumPy view of doubles owned elsewhere, for values a Python caller may look at but not
// change behind their owner's back (a Context's state, a port's value, a log): `base` keeps the
// owner alive. Buffers a callback fills, and views of a context lent to a callback, are not made
// here (python/src/lent_objects.h).

#include <pybind11/numpy.h>

#include <Eigen/Core>

namespace rcdpr::python {

inline pybind11::array_t<double> ReadOnlyView(const double* data, Eigen::Index size, pybind11::handle base) {
  pybind11::array_t<double> view({size}, {static_cast<Eigen::Index>(sizeof(double))}, data, base);
  pybind11::detail::array_proxy(view.ptr())->flags &= ~pybind11::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

}  // namespace rcdpr::python
