#include "experiments/controllers/trained_actors.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "experiments/controllers/built_in_controllers.h"
#include "experiments/controllers/controller_resources.h"
#include "tests/experiments/experiment_fixtures.h"

namespace rcdpr::experiments {
namespace {

using cdpr::Agent;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

cdpr::ControllerBlocks NoBlocks(const ControllerResources&) { return {}; }

TEST(TrainedActors, LoadsWhatTheControllersDeclareOnce) {
  const ControllerRegistry registry = BuiltInControllers();
  const TrainedActors actors =
      TrainedActors::Load(test::ShippedPolicies(), {&registry.Get("pi4"), &registry.Get("pi1"), &registry.Get("pi0")},
                          test::ShippedExperimentConfig());
  EXPECT_EQ(actors.Get("slider.policy").action_size(), 4);
  EXPECT_EQ(actors.AgentOf("tension-slider.policy"), Agent::kTension);
  EXPECT_EQ(actors.Get("tau.policy").observation_size(), cdpr::kObservationSize);
  EXPECT_THAT([&] { actors.Get("end-to-end.policy"); },
              ThrowsMessage<std::logic_error>(HasSubstr("no actor 'end-to-end.policy' was loaded")));
}

TEST(TrainedActors, AFolderOfTrainingSeedsGivesItsLowestSeed) {
  const ControllerRegistry registry = BuiltInControllers();
  const std::string shipped = test::ShippedPolicies();  // seed-0, seed-1, ...
  const TrainedActors actors = TrainedActors::Load(shipped, {&registry.Get("pi1")}, test::ShippedExperimentConfig());
  EXPECT_EQ(actors.directory(), shipped + "/seed-0");
  const TrainedActors direct =
      TrainedActors::Load(shipped + "/xy-only", {&registry.Get("pi1")}, test::ShippedExperimentConfig());
  EXPECT_EQ(direct.directory(), shipped + "/xy-only");
  // Two trainings: the actors differ.
  learning::ActorPolicy seed_0 = actors.Get("tau.policy");
  learning::ActorPolicy xy_only = direct.Get("tau.policy");
  const Eigen::VectorXd observation = Eigen::VectorXd::Zero(cdpr::kObservationSize);
  Eigen::VectorXd action_0(4), action_xy(4);
  seed_0.CalcAction(observation, action_0);
  xy_only.CalcAction(observation, action_xy);
  EXPECT_GT((action_0 - action_xy).norm(), 1e-6);
}

TEST(TrainedActors, NamesAMissingFileAndWhatIsNeeded) {
  const ControllerRegistry registry = BuiltInControllers();
  EXPECT_THAT(
      [&] {
        TrainedActors::Load("/nonexistent", {&registry.Get("pi3"), &registry.Get("pi2")},
                            test::ShippedExperimentConfig());
      },
      ThrowsMessage<std::runtime_error>(
          HasSubstr("/nonexistent/tension-priors.policy: no such policy file (the chosen controllers need "
                    "tension-priors.policy, end-to-end.policy; make them with rcdpr train)")));
}

TEST(TrainedActors, RejectsAnActorOfTheWrongShapeAndConflictingDeclarations) {
  const ControllerDefinition wide{
      "wide", "tau.policy declared as end-to-end", {{{"tau.policy", Agent::kEndToEnd}}}, NoBlocks};
  EXPECT_THAT([&] { TrainedActors::Load(test::ShippedPolicies(), {&wide}, test::ShippedExperimentConfig()); },
              ThrowsMessage<std::runtime_error>(HasSubstr(
                  "tau.policy': wrong shape: the policy maps 22 observations to 4 actions (expected 22 and 8)")));
  const ControllerDefinition a{"a", "x", {{{"tau.policy", Agent::kTau}}}, NoBlocks};
  const ControllerDefinition b{"b", "x", {{{"tau.policy", Agent::kTension}}}, NoBlocks};
  EXPECT_THAT(
      [&] {
        TrainedActors::Load(test::ShippedPolicies(), {&a, &b}, test::ShippedExperimentConfig());
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr(
          "policy file 'tau.policy' is declared as agent tau by controller a and as agent tension by controller b")));
}

TEST(ControllerResources, HandsOutOnlyWhatWasDeclared) {
  const ExperimentConfig& config = test::ShippedExperimentConfig();
  const ControllerRegistry registry = BuiltInControllers();
  const ControllerDefinition& pi1 = registry.Get("pi1");
  const TrainedActors actors =
      TrainedActors::Load(test::ShippedPolicies(), {&pi1, &registry.Get("pi2")}, test::ShippedExperimentConfig());
  const ControllerResources resources(config, pi1, actors, nullptr);
  EXPECT_EQ(resources.MakePolicyBlock("tau.policy", "mine")->get_name(), "mine");
  EXPECT_THAT(
      [&] { resources.MakePolicyBlock("end-to-end.policy", "x"); },
      ThrowsMessage<std::logic_error>(HasSubstr(
          "controller 'pi1' uses the actor 'end-to-end.policy' but does not declare it in ControllerNeeds::actors")));
  EXPECT_THAT([&] { resources.MakeSliderPriors(); },
              ThrowsMessage<std::logic_error>(HasSubstr(
                  "controller 'pi1' uses the slider priors but does not declare ControllerNeeds::slider_priors")));
  EXPECT_EQ(resources.MakeFixedSliders()->get_name(), "fixed_sliders");
  EXPECT_EQ(resources.MakeComputedTorque()->get_name(), "computed_torque");
  // Without a shared solve the priors are solved online.
  const ControllerResources online(config, registry.Get("pi0"), actors, nullptr);
  EXPECT_EQ(online.MakeSliderPriors()->get_name(), "slider_prior");
  EXPECT_FALSE(online.played_back_priors());
}

}  // namespace
}  // namespace rcdpr::experiments
