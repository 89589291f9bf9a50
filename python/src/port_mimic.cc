#include "python/src/port_mimic.h"

#include "diagrams/diagram_builder.h"
#include "systems/framework/leaf_system.h"

namespace rcdpr::python {
namespace {

class PortMimic final : public systems::LeafSystem {
 public:
  explicit PortMimic(const systems::System& original) : LeafSystem(original.get_name()) {
    for (int i = 0; i < original.num_input_ports(); ++i) {
      DeclareVectorInputPort(original.get_input_port(i).get_name(), original.get_input_port(i).size());
    }
    for (int o = 0; o < original.num_output_ports(); ++o) {
      systems::Prerequisites prerequisites = systems::Prerequisites::Nothing();
      for (int i = 0; i < original.num_input_ports(); ++i) {
        if (original.HasDirectFeedthrough(i, o)) prerequisites = prerequisites | systems::Prerequisites::Input(i);
      }
      DeclareVectorOutputPort(
          original.get_output_port(o).get_name(), original.get_output_port(o).size(),
          [](const systems::Context&, Eigen::Ref<Eigen::VectorXd> value) { value.setZero(); }, prerequisites);
    }
  }
};

}  // namespace

std::unique_ptr<systems::System> MakePortMimic(const systems::System* original) {
  if (original == nullptr) return nullptr;
  return std::make_unique<PortMimic>(*original);
}

std::unique_ptr<diagrams::Diagram> MakeDiagramMimic(const diagrams::Diagram& original) {
  diagrams::DiagramBuilder builder;
  const systems::System* mimic = builder.AddSystem(MakePortMimic(&original));
  for (int i = 0; i < original.num_input_ports(); ++i) {
    builder.ExportInput(mimic->get_input_port(i), original.get_input_port(i).get_name());
  }
  for (int o = 0; o < original.num_output_ports(); ++o) {
    builder.ExportOutput(mimic->get_output_port(o), original.get_output_port(o).get_name());
  }
  return builder.Build(original.get_name());
}

}  // namespace rcdpr::python
