#include <gtest/gtest.h>

#include "cdpr/closed_loop/closed_loop.h"
#include "cdpr/controllers/computed_torque_controller.h"
#include "systems/analysis/simulator.h"
#include "systems/primitives/constant_vector_source.h"
#include "tests/test_utilities/default_config.h"

namespace rcdpr::systems {
namespace {

using cdpr::CdprConfig;
using cdpr::CdprModel;
using cdpr::ComputedTorqueController;

// Branching a simulation: the rCDPR closed loop (computed torque, measurement noise drawn from
// random engines in scratch) run to t1, its context cloned, and both the original and a
// new simulator on the clone continued to t2. Determinism makes the two branches equal to the
// last bit: same state, same log, same noise draws.
class SimulatorBranch : public ::testing::Test {
 protected:
  SimulatorBranch() : config_(test::DefaultConfig()), loop_(config_, Blocks(config_)) {}

  static cdpr::ControllerBlocks Blocks(const CdprConfig& config) {
    cdpr::ControllerBlocks blocks;
    blocks.slider = std::make_unique<ConstantVectorSource>(Eigen::Vector4d::Zero());
    blocks.tension = std::make_unique<ComputedTorqueController>(CdprModel(config.robot), config.controller,
                                                                config.simulation.control_period_s);
    return blocks;
  }

  void ExpectBranchReproducesOriginal(const IntegratorConfig& integrator);

  CdprConfig config_;
  cdpr::ClosedLoop loop_;
};

// With the fixed-step RK4 of the configuration and with CVODE's variable-step BDF (whose
// history restarts at each control update, which changes the held tensions).
TEST_F(SimulatorBranch, ClonedBranchReproducesTheOriginalBitForBit) {
  for (IntegratorType type : {IntegratorType::kRungeKutta4, IntegratorType::kCvodeBdf}) {
    SCOPED_TRACE(type == IntegratorType::kRungeKutta4 ? "rk4" : "cvode-bdf");
    IntegratorConfig integrator = config_.simulation.integrator;
    integrator.type = type;
    ExpectBranchReproducesOriginal(integrator);
  }
}

void SimulatorBranch::ExpectBranchReproducesOriginal(const IntegratorConfig& integrator) {
  Simulator original(loop_.diagram(), nullptr, integrator);
  loop_.PrepareEpisode(&original.get_mutable_context(), 5, Eigen::Vector4d::Zero());
  const double t1 = 1.0;
  const double t2 = 2.5;
  original.AdvanceTo(t1);

  Simulator branch(loop_.diagram(), original.get_context().Clone(), integrator);
  branch.set_publish_at_initialization(false);  // the original published at t1 already
  original.AdvanceTo(t2);
  branch.AdvanceTo(t2);

  EXPECT_EQ(branch.get_context().get_time(), original.get_context().get_time());
  const Eigen::VectorXd original_state = original.get_context().get_continuous_state();
  const Eigen::VectorXd branch_state = branch.get_context().get_continuous_state();
  EXPECT_EQ(branch_state, original_state);  // exact, not approximate
  const Eigen::Map<const Eigen::MatrixXd> original_log = loop_.GetLog(original.get_context()).data();
  const Eigen::Map<const Eigen::MatrixXd> branch_log = loop_.GetLog(branch.get_context()).data();
  ASSERT_EQ(branch_log.cols(), original_log.cols());
  EXPECT_EQ(branch_log, original_log);
  EXPECT_EQ(loop_.GetLog(branch.get_context()).sample_times(), loop_.GetLog(original.get_context()).sample_times());
  // The measured pose carries noise, so equal logs mean the branch drew the same numbers.
  const int measured_x = cdpr::ClosedLoop::LogRow("x_m");
  EXPECT_NE(original_log.row(measured_x), original_log.row(cdpr::ClosedLoop::LogRow("x")));
}

TEST_F(SimulatorBranch, ContinuingTheCloneLeavesTheOriginalUntouched) {
  Simulator original(loop_.diagram(), nullptr, config_.simulation.integrator);
  loop_.PrepareEpisode(&original.get_mutable_context(), 6, Eigen::Vector4d::Zero());
  original.AdvanceTo(0.5);
  const Eigen::VectorXd state_at_clone = original.get_context().get_continuous_state();
  const int samples_at_clone = loop_.GetLog(original.get_context()).num_samples();

  Simulator branch(loop_.diagram(), original.get_context().Clone(), config_.simulation.integrator);
  branch.AdvanceTo(1.5);
  EXPECT_EQ(original.get_context().get_time(), 0.5);
  EXPECT_EQ(Eigen::VectorXd(original.get_context().get_continuous_state()), state_at_clone);
  EXPECT_EQ(loop_.GetLog(original.get_context()).num_samples(), samples_at_clone);
  EXPECT_GT(loop_.GetLog(branch.get_context()).num_samples(), samples_at_clone);
}

}  // namespace
}  // namespace rcdpr::systems
