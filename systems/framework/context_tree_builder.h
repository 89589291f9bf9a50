#pragma once

#include <memory>

#include "systems/framework/context.h"

namespace rcdpr::systems {

class System;

namespace internal {

// Builds the root Context of a System: one subcontext per subsystem, contiguous state storage,
// input values resolved through every diagram level, and the invalidation tickets (which cached
// outputs each change must clear, computed once from the wiring and the declared Prerequisites).
class ContextTreeBuilder {
 public:
  static std::unique_ptr<Context> Build(const System& system);
  // Restores defaults of state (abstract included), parameters and scratch in every leaf of
  // `context`.
  static void ResetToDefaults(Context* context);

 private:
  class DependencyGraph;
  static void ResetLeaf(Context* leaf);
};

}  // namespace internal
}  // namespace rcdpr::systems
