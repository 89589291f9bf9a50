#pragma once

// What a Python callback borrows from C++ for one call: the Context it is given (a simulator's, an
// environment's, a subcontext of either) and the buffer it fills (an output, the next discrete
// state, the time derivatives). Neither may outlive the call in Python's hands: its C++ owner reuses
// or frees it afterwards, and a Python object still pointing there would read or write memory that
// is no longer the callback's (a block that kept its output buffer changed the cached output later,
// and wrote into freed memory once the diagram was gone).
//
// A buffer is lent as a NumPy array of its own, holding the buffer's values and copied back when
// the callback returns: an array the block keeps is Python's own and reaches nothing in C++.
// A Context is lent as a Python view made for the call. While it is lent, every array read through
// it (port values, state, parameters) is a copy; when the call returns, a view that Python still
// holds (self.context = context) is expired: it refers to a sentinel context, using it raises an error, and the
// call itself fails naming the callback. A view that existed before the call (of a context Python
// owns, or lent by an enclosing call) is left as it is.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <functional>
#include <string>

#include <Eigen/Core>

#include "systems/framework/context.h"

namespace rcdpr::python {

// Calls `call` with a lent view of `context` and returns what it returns. The error raised when
// the callback kept the view names it: "LeafSystem '<block's name>': <callback>" for a block's
// (`block` given), else `callback` alone (built only then: this runs at every call).
pybind11::object CallWithLentContext(const systems::Context& context, const char* callback,
                                     const std::function<pybind11::object(pybind11::handle)>& call,
                                     const systems::System* block = nullptr);

// Calls `call` with a NumPy array holding `buffer`'s values and copies the array back into `buffer`.
void FillThroughCopy(Eigen::Ref<Eigen::VectorXd> buffer, const std::function<void(pybind11::handle)>& call);

// Lends `view` (a view of a subcontext of `parent`) with `parent` when `parent` is lent: it expires with it.
void LendWith(pybind11::handle parent, pybind11::handle view);

// The Context of a Python Context object; throws std::logic_error when it is a lent view that expired.
const systems::Context& ContextOf(pybind11::handle context);
systems::Context& MutableContextOf(pybind11::handle context);

// A read-only NumPy view of `size` doubles at `data` that `context` (a Python Context object) owns,
// or a copy of them while `context` is lent to a callback.
pybind11::array_t<double> ValuesIn(pybind11::handle context, const double* data, Eigen::Index size);

}  // namespace rcdpr::python
