#pragma once

// How Python objects and C++ owners share the systems of a diagram.
//
// A system made in Python is owned by its Python object until a C++ owner takes it: a
// DiagramBuilder (AddSystem), then the Diagram that Build() moves it into, or a ClosedLoop or an
// environment. TakeSystem moves the C++ object out of the Python object's holder; from then on the
// Python object is a view of a system the owner deletes, and it keeps the owner's Python object
// alive (as does every port or context made from it). A block written in Python also needs its
// Python object for as long as the C++ block lives (its overrides and callbacks are there), so
// the owner keeps it alive too. That is a cycle, and it is made of attributes that Python's
// garbage collector sees: the block's `_rcdpr_owner` and the owner's list `_rcdpr_owned`, so that
// a whole diagram that Python drops is collected. A C++ block has no Python part to keep: its
// Python object keeps the owner alive by a plain reference (pybind11's keep_alive), and the owner
// holds nothing back.
//
// (Of the system classes only Diagram, which Python does not subclass, carries a __dict__: with
// pybind11 2.10 on Python 3.11 the garbage collector visits the __dict__ of a Python subclass of
// a dynamic_attr class twice and then never collects a cycle through it, so LeafSystem has none
// and its Python subclasses get Python's own.)

#include <pybind11/pybind11.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "systems/framework/system.h"

namespace rcdpr::python {

// Moves the system of `system` (a Python object of a systems::System) to the C++ owner whose Python
// object is `owner`, and links the two as above. Throws std::logic_error when the system is owned
// by C++ already (added to a builder before). The owner must not fail afterwards: it would delete
// the system under its Python object (check first, as port_mimic.h does).
std::unique_ptr<systems::System> TakeSystem(pybind11::handle system, pybind11::handle owner);

// Moves the C++ object of `object` (a Python object of a T bound with std::unique_ptr<T> as its
// holder, of T itself or a class derived from it by single inheritance) out of its holder: the
// Python object becomes a view. Throws std::logic_error naming `what` when it is not owned by
// Python any more.
template <class T>
std::unique_ptr<T> TakeHolder(pybind11::handle object, const std::string& what) {
  T& cpp = object.cast<T&>();
  auto* instance = reinterpret_cast<pybind11::detail::instance*>(object.ptr());
  pybind11::detail::value_and_holder holder = instance->get_value_and_holder();
  if (!instance->owned || !holder.holder_constructed()) {
    throw std::logic_error(what + " is owned by C++ already (given to a builder, diagram or simulator before)");
  }
  auto& unique = holder.holder<std::unique_ptr<T>>();
  if (unique.get() != &cpp) throw std::logic_error("TakeHolder: unexpected holder of " + what);
  std::unique_ptr<T> taken(unique.release());
  unique.~unique_ptr<T>();
  holder.set_holder_constructed(false);
  instance->owned = false;
  return taken;
}

// Hands everything `from` owns over to `to` (DiagramBuilder::Build: the builder's systems now
// belong to the diagram), and makes `from` keep `to` alive.
void TransferOwned(pybind11::handle from, pybind11::handle to);

}  // namespace rcdpr::python
