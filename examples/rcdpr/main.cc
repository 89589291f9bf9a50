// rcdpr: the command-line tool, the experiments library's program over the built-in controllers
// (pi0-pi4 and the model-based ones). Every command (simulate, graph, prior, train, sweep,
// convert-policy, compare, animate) comes from experiments::ExperimentSubcommands, so a program of
// one's own with experiments::ExperimentMain offers the same ones.
#include "experiments/commands/experiment_main.h"
#include "experiments/controllers/built_in_controllers.h"

int main(int argc, char** argv) {
  const rcdpr::experiments::ControllerRegistry registry = rcdpr::experiments::BuiltInControllers();
  return rcdpr::experiments::ExperimentMain(argc, argv, registry);
}
