// An experiment program of one's own: the paper's controllers and a PD controller of this project,
// with rcdpr's commands (compare, robustness, simulate, graph) and their flags, table, CSV and figures.
#include "experiments/commands/experiment_main.h"
#include "experiments/controllers/built_in_controllers.h"
#include "experiments/controllers/controller_resources.h"
#include "pd_tension_controller.h"

using namespace rcdpr;

int main(int argc, char** argv) {
  experiments::ControllerRegistry registry = experiments::BuiltInControllers();
  registry.Register({"my_pd",
                     "PD on the pose error + minimum-norm tensions, sliders at 0",
                     {},
                     [](const experiments::ControllerResources& resources) {
                       cdpr::ControllerBlocks blocks;
                       blocks.slider = resources.MakeFixedSliders();
                       blocks.tension =
                           std::make_unique<PdTensionController>(resources.model(), resources.control_period_s());
                       return blocks;
                     }});
  return experiments::ExperimentMain(argc, argv, registry);
}
