#include "examples/rcdpr/graph_command.h"

#include <iostream>

#include "diagrams/closed_loop.h"
#include "examples/rcdpr/command_line.h"
#include "examples/rcdpr/tool_config.h"
#include "examples/rcdpr/tool_paths.h"
#include "systems/controllers/computed_torque_controller.h"
#include "systems/primitives/constant_vector_source.h"

namespace rcdpr::tool {

int RunGraph(const std::vector<std::string>& arguments) {
  CommandLine line("graph",
                   "Prints the closed-loop rCDPR diagram (model-based controller, fixed sliders) as GraphViz text;\n"
                   "render it with: rcdpr graph | dot -Tsvg > loop.svg",
                   {{"config", "FILE", "robot configuration (YAML)", ShippedPath("config/default.yaml")}});
  if (!line.Parse(arguments)) {
    std::cout << line.Usage();
    return 0;
  }
  const systems::CdprConfig config = LoadToolConfig(line.Get("config")).cdpr;
  diagrams::ControllerBlocks blocks;
  auto fixed = std::make_unique<systems::ConstantVectorSource>(Eigen::Vector4d::Zero());
  fixed->set_name("fixed_sliders");
  blocks.slider = std::move(fixed);
  blocks.tension = std::make_unique<systems::ComputedTorqueController>(systems::CdprModel(config.robot), config.controller,
                                                                       config.simulation.control_period_s);
  const diagrams::ClosedLoop loop(config, std::move(blocks));
  std::cout << loop.diagram().GetGraphvizString();
  return 0;
}

}  // namespace rcdpr::tool
