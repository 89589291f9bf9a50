#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/learning/cdpr_environment.h"

namespace rcdpr::experiments {

class ControllerResources;

// Where a controller's sliders stand when an episode starts.
enum class SliderStart {
  kZero,          // at 0, the classic fixed robot (pi1)
  kInitialPoint,  // the paper's initial-point optimisation: the cold prior at the first desired pose
};

// A trained actor that a controller runs: its policy file (relative to the experiment's policies
// folder, or absolute) and the agent of Table I it was trained as, which fixes its observation and
// action sizes and how its actions split over the closed loop's commands.
struct ActorFile {
  std::string file;
  cdpr::Agent agent;
};

// What a controller needs from an experiment, declared once so that every command provides it:
// the comparison loads the actors once, solves the priors once per reference for all controllers
// that need them, and starts each controller's sliders where it says.
struct ControllerNeeds {
  std::vector<ActorFile> actors;
  bool slider_priors = false;  // the Ipopt slider priors l_s*(x_d) along the reference
  SliderStart slider_start = SliderStart::kZero;
};

// One controller of the closed loop (docs/adding_a_controller.md): a name, what it is, what it needs, and a
// factory that fills the closed loop's slots from the experiment's resources. The factory returns
// a slider block and a tension block, or one combined block (cdpr::ControllerBlocks); both
// slots must be filled.
struct ControllerDefinition {
  std::string name;         // letters, digits, '-', '_' and '.'
  std::string description;  // one line, e.g. "dpi_tau o dpi*_ls: tension agent on the Ipopt priors"
  ControllerNeeds needs;
  std::function<cdpr::ControllerBlocks(const ControllerResources& resources)> make_blocks;
  // Part of a comparison that names no controllers (compare's default --only).
  bool compared_by_default = true;
};

// The controllers an experiment program knows, in registration order: the paper's pi0-pi4
// (experiments::BuiltInControllers) and any a user adds. Every command (compare, simulate, graph)
// takes its controllers from a registry; nothing else lists them.
class ControllerRegistry {
 public:
  // Throws std::invalid_argument for an empty, malformed or duplicate name, the reserved name
  // "open-loop" (simulate's replay of recorded inputs), an empty description or no factory.
  void Register(ControllerDefinition definition);

  bool Has(const std::string& name) const;
  // Throws std::invalid_argument listing the registered names when `name` is not one of them.
  const ControllerDefinition& Get(const std::string& name) const;
  const std::vector<ControllerDefinition>& definitions() const { return definitions_; }
  std::vector<std::string> Names() const;
  std::vector<std::string> DefaultComparison() const;

 private:
  std::vector<ControllerDefinition> definitions_;
};

// The name simulate gives its replay of recorded inputs; no controller may take it.
inline constexpr const char* kOpenLoopReplay = "open-loop";

}  // namespace rcdpr::experiments
