#include "python/src/lent_objects.h"

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

#include "python/src/arrays.h"
#include "systems/framework/leaf_system.h"

namespace py = pybind11;

namespace rcdpr::python {
namespace {

// The views lent to the callbacks running now, one list per call, innermost last (the GIL guards it).
std::vector<std::vector<py::object>>& Lendings() {
  static std::vector<std::vector<py::object>> lendings;
  return lendings;
}

std::vector<py::object>* LendingOf(py::handle view) {
  for (auto& lending : Lendings()) {
    for (const py::object& lent : lending) {
      if (lent.ptr() == view.ptr()) return &lending;
    }
  }
  return nullptr;
}

// What an expired view refers to instead of its context: the context of a system with nothing
// declared, made once and never freed. Every binding that takes a Context sees a valid object (a
// cleared pointer would not do: pybind11 takes a null value pointer for an object still to be
// constructed and allocates one), ContextOf refuses it by name, and the framework's own checks
// refuse it as another system's context, naming it.
class ExpiredContextSystem final : public systems::LeafSystem {
 public:
  ExpiredContextSystem() : LeafSystem("expired context (lent to a callback that has returned)") {}
};

systems::Context* ExpiredContext() {
  static systems::Context* const expired = (new ExpiredContextSystem)->CreateDefaultContext().release();
  return expired;
}

// Makes `view` refer to ExpiredContext(): it leaves pybind11's registry (a later view of the same
// context is a new object) and points at the sentinel.
void Expire(py::handle view) {
  auto* instance = reinterpret_cast<py::detail::instance*>(view.ptr());
  const py::detail::type_info* type = py::detail::get_type_info(typeid(systems::Context));
  py::detail::value_and_holder value = instance->get_value_and_holder(type);
  if (value.instance_registered()) {
    py::detail::deregister_instance(instance, value.value_ptr(), type);
    value.set_instance_registered(false);
  }
  value.value_ptr() = ExpiredContext();
}

const systems::Context* PointerOf(py::handle context) {
  auto* instance = reinterpret_cast<py::detail::instance*>(context.ptr());
  if (!py::isinstance<systems::Context>(context)) {
    throw py::type_error("expected an rcdpr.systems.Context, got " + std::string(py::str(py::type::of(context))));
  }
  const auto* pointer = static_cast<const systems::Context*>(instance->get_value_and_holder().value_ptr());
  if (pointer == ExpiredContext()) {
    throw std::logic_error(
        "this Context was lent to a callback and expired when the callback returned (its owner reuses or frees "
        "it); keep the values you need instead (context.get_time(), np.array(port.Eval(context)))");
  }
  return pointer;
}

}  // namespace

py::object CallWithLentContext(const systems::Context& context, const char* callback,
                               const std::function<py::object(py::handle)>& call, const systems::System* block) {
  py::object made = py::cast(&context, py::return_value_policy::reference);
  if (Py_REFCNT(made.ptr()) > 1) return call(made);  // a view Python had before: not lent by this call
  const py::handle view = made;
  Lendings().emplace_back();
  Lendings().back().push_back(std::move(made));  // the lending's list holds the only reference
  auto give_back = [] {
    std::vector<py::object> lent = std::move(Lendings().back());
    Lendings().pop_back();
    // Subcontext views (lent later) first: one dropped here releases its hold on its parent's view.
    bool kept = false;
    for (auto each = lent.rbegin(); each != lent.rend(); ++each) {
      if (Py_REFCNT(each->ptr()) > 1) {
        Expire(*each);
        kept = true;
      }
      *each = py::object();
    }
    return kept;
  };
  py::object result;
  try {
    result = call(view);
  } catch (...) {
    give_back();
    throw;
  }
  if (give_back()) {
    const std::string who = block != nullptr ? "LeafSystem '" + block->get_name() + "': " + callback : callback;
    throw std::logic_error(who +
                           " kept the Context it was given (it is lent for the call only and has expired); keep the "
                           "values you need instead (context.get_time(), np.array(port.Eval(context)))");
  }
  return result;
}

void LendWith(py::handle parent, py::handle view) {
  std::vector<py::object>* lending = LendingOf(parent);
  if (lending != nullptr && LendingOf(view) == nullptr) lending->push_back(py::reinterpret_borrow<py::object>(view));
}

void FillThroughCopy(Eigen::Ref<Eigen::VectorXd> buffer, const std::function<void(py::handle)>& call) {
  py::array_t<double> array(buffer.size(), buffer.data());  // without a base: a copy NumPy owns
  call(array);
  std::copy(array.data(), array.data() + buffer.size(), buffer.data());
}

const systems::Context& ContextOf(py::handle context) { return *PointerOf(context); }

systems::Context& MutableContextOf(py::handle context) { return const_cast<systems::Context&>(*PointerOf(context)); }

py::array_t<double> ValuesIn(py::handle context, const double* data, Eigen::Index size) {
  if (LendingOf(context) == nullptr) return ReadOnlyView(data, size, context);
  return py::array_t<double>(size, data);  // without a base: a copy NumPy owns
}

}  // namespace rcdpr::python
