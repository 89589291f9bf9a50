#include "python/src/ownership.h"

namespace py = pybind11;

namespace rcdpr::python {
namespace {

constexpr const char* kOwner = "_rcdpr_owner";
constexpr const char* kOwned = "_rcdpr_owned";

py::list OwnedList(py::handle owner) {
  if (!py::hasattr(owner, kOwned)) owner.attr(kOwned) = py::list();
  return owner.attr(kOwned).cast<py::list>();
}

// Records that `owner` (a Python object) keeps the C++ object of `object` alive, as ownership.h
// describes: attributes for objects with a __dict__, a keep_alive reference for the others.
void LinkOwner(py::handle object, py::handle owner) {
  if (!py::hasattr(object, "__dict__")) {
    py::detail::keep_alive_impl(object, owner);
    return;
  }
  object.attr(kOwner) = owner;
  OwnedList(owner).append(object);
}

}  // namespace

std::unique_ptr<systems::System> TakeSystem(py::handle system, py::handle owner) {
  const std::string what = "system '" + system.cast<systems::System&>().get_name() + "'";
  std::unique_ptr<systems::System> taken = TakeHolder<systems::System>(system, what);
  LinkOwner(system, owner);
  return taken;
}

void TransferOwned(py::handle from, py::handle to) {
  py::list owned = OwnedList(from);
  py::list target = OwnedList(to);
  for (py::handle system : owned) {
    system.attr(kOwner) = to;
    target.append(system);
  }
  from.attr(kOwned) = py::list();
  from.attr("_rcdpr_built") = to;
}

}  // namespace rcdpr::python
