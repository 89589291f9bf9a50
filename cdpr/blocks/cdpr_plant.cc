#include "cdpr/blocks/cdpr_plant.h"

#include <cmath>
#include <stdexcept>

namespace rcdpr::cdpr {
namespace {

// State layout: pose, velocity, then (elastic cables) rest lengths and their rates.
constexpr int kRestLengths = 6;
constexpr int kRestLengthRates = kRestLengths + kNumCables;

const ElasticCables& Checked(const ElasticCables& cables) {
  const bool valid = cables.axial_stiffness_n > 0.0 && std::isfinite(cables.axial_stiffness_n) &&
                     cables.damping_n_s_per_m >= 0.0 && std::isfinite(cables.damping_n_s_per_m) &&
                     cables.winch_mass_kg > 0.0 && std::isfinite(cables.winch_mass_kg) &&
                     cables.winch_damping_n_s_per_m >= 0.0 && std::isfinite(cables.winch_damping_n_s_per_m);
  if (!valid) {
    throw std::invalid_argument(
        "CdprPlant: elastic cables need an axial stiffness EA > 0 N, a damping >= 0 N s/m, a winch mass > 0 kg and "
        "a winch damping >= 0 N s/m");
  }
  return cables;
}

}  // namespace

CdprPlant::CdprPlant(const CdprModel& model)
    : systems::LeafSystem("plant"),
      model_(model),
      inverse_mass_(model.mass_matrix().diagonal().cwiseInverse()),
      damping_(model.damping_matrix().diagonal()) {
  DeclareVectorInputPort("tensions", kNumCables);
  DeclareVectorInputPort("sliders", kNumCables);
  const double centre_m = 0.5 * model.parameters().frame_side_m;
  Eigen::VectorXd initial = Eigen::VectorXd::Zero(6);
  initial.head<2>().setConstant(centre_m);
  DeclareContinuousState(initial);
  DeclareVectorOutputPort("pose", 3, &CdprPlant::CalcPose, systems::Prerequisites::ContinuousState());
  DeclareVectorOutputPort("velocity", 3, &CdprPlant::CalcVelocity, systems::Prerequisites::ContinuousState());
  DeclareVectorOutputPort("pose_quality", 2, &CdprPlant::CalcPoseQualityOutput,
                          systems::Prerequisites::ContinuousState() | systems::Prerequisites::Input(1));
}

CdprPlant::CdprPlant(const CdprModel& model, const ElasticCables& cables)
    : systems::LeafSystem("plant"),
      model_(model),
      inverse_mass_(model.mass_matrix().diagonal().cwiseInverse()),
      damping_(model.damping_matrix().diagonal()),
      elastic_(true),
      cables_(Checked(cables)) {
  DeclareVectorInputPort("tensions", kNumCables);
  DeclareVectorInputPort("sliders", kNumCables);
  const double centre_m = 0.5 * model.parameters().frame_side_m;
  Eigen::VectorXd initial = Eigen::VectorXd::Zero(kRestLengthRates + kNumCables);
  initial.head<2>().setConstant(centre_m);
  // Rest lengths of cables at the frame centre pulling tension_min, sliders at 0 (SetCablesAtRest
  // sets those of an episode's start).
  const Eigen::Vector4d lengths = model.CalcCableLengths(initial.head<3>(), Eigen::Vector4d::Zero());
  for (int i = 0; i < kNumCables; ++i) {
    initial[kRestLengths + i] = RestLengthFor(cables, lengths[i], model.parameters().tension_min_n);
  }
  DeclareContinuousState(initial);
  DeclareVectorOutputPort("pose", 3, &CdprPlant::CalcPose, systems::Prerequisites::ContinuousState());
  DeclareVectorOutputPort("velocity", 3, &CdprPlant::CalcVelocity, systems::Prerequisites::ContinuousState());
  DeclareVectorOutputPort("pose_quality", 2, &CdprPlant::CalcPoseQualityOutput,
                          systems::Prerequisites::ContinuousState() | systems::Prerequisites::Input(1));
  DeclareVectorOutputPort(
      "cable_tensions", kNumCables,
      [this](const systems::Context& context, Eigen::Ref<Eigen::VectorXd> tensions) {
        PullingMap unused;
        tensions.head<kNumCables>() = CalcCableTensions(context, &unused);
      },
      systems::Prerequisites::ContinuousState() | systems::Prerequisites::Input(1));
}

void CdprPlant::SetPose(systems::Context* context, const Eigen::Vector3d& pose, const Eigen::Vector3d& velocity) const {
  if (context == nullptr) throw std::invalid_argument("CdprPlant::SetPose: context is null");
  ValidateContext(*context, "CdprPlant::SetPose");
  auto state = context->get_mutable_continuous_state();
  state.head<3>() = pose;
  state.segment<3>(3) = velocity;
}

void CdprPlant::SetCablesAtRest(systems::Context* context, const Eigen::Vector4d& sliders_m, double tension_n) const {
  ValidateContext(*context, "CdprPlant::SetCablesAtRest");
  if (!elastic_)
    throw std::logic_error("CdprPlant::SetCablesAtRest: the cables of system '" + get_name() + "' are rigid");
  auto state = context->get_mutable_continuous_state();
  const Eigen::Vector4d lengths = model_.CalcCableLengths(state.head<3>(), sliders_m);
  for (int i = 0; i < kNumCables; ++i) state[kRestLengths + i] = RestLengthFor(cables_, lengths[i], tension_n);
  state.segment<kNumCables>(kRestLengthRates).setZero();
}

Eigen::Vector4d CdprPlant::CalcCableTensions(const systems::Context& context, PullingMap* pulling_map) const {
  const auto state = context.get_continuous_state();
  const Eigen::Vector3d pose = state.head<3>();
  const Eigen::Vector4d sliders = get_input_port(1).Eval(context);
  *pulling_map = model_.CalcPullingMap(pose, sliders);
  const Eigen::Vector4d lengths = model_.CalcCableLengths(pose, sliders);
  // P^T = -dL/dx_e: the cables lengthen at -P^T x_e' (the sliders hold between their updates).
  const Eigen::Vector4d length_rates = -(pulling_map->transpose() * state.segment<3>(3));
  Eigen::Vector4d tensions;
  for (int i = 0; i < kNumCables; ++i) {
    tensions[i] =
        ElasticCableTension(cables_, lengths[i], state[kRestLengths + i], length_rates[i], state[kRestLengthRates + i]);
  }
  return tensions;
}

void CdprPlant::DoCalcTimeDerivatives(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> derivatives) const {
  const auto state = context.get_continuous_state();
  const Eigen::Vector3d pose = state.head<3>();
  const Eigen::Vector3d velocity = state.segment<3>(3);
  const Eigen::Vector4d tensions = get_input_port(0).Eval(context);
  if (!elastic_) {
    const Eigen::Vector4d sliders = get_input_port(1).Eval(context);
    const Eigen::Vector3d wrench = model_.CalcPullingMap(pose, sliders) * tensions;
    derivatives.head<3>() = velocity;
    derivatives.tail<3>() = inverse_mass_.cwiseProduct(wrench - damping_.cwiseProduct(velocity));
    return;
  }
  PullingMap pulling_map;
  const Eigen::Vector4d pulled = CalcCableTensions(context, &pulling_map);
  derivatives.head<3>() = velocity;
  derivatives.segment<3>(3) = inverse_mass_.cwiseProduct(pulling_map * pulled - damping_.cwiseProduct(velocity));
  derivatives.segment<kNumCables>(kRestLengths) = state.segment<kNumCables>(kRestLengthRates);
  for (int i = 0; i < kNumCables; ++i) {
    derivatives[kRestLengthRates + i] = WinchAcceleration(cables_, pulled[i], tensions[i], state[kRestLengthRates + i]);
  }
}

void CdprPlant::CalcPose(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> pose) const {
  pose = context.get_continuous_state().head<3>();
}

void CdprPlant::CalcVelocity(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> velocity) const {
  velocity = context.get_continuous_state().segment<3>(3);
}

void CdprPlant::CalcPoseQualityOutput(const systems::Context& context, Eigen::Ref<Eigen::VectorXd> quality) const {
  const PoseQuality q =
      model_.CalcPoseQuality(context.get_continuous_state().head<3>(), get_input_port(1).Eval(context));
  quality << q.kappa, q.lambda;
}

}  // namespace rcdpr::cdpr
