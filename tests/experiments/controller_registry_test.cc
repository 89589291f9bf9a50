#include "experiments/controllers/controller_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "experiments/controllers/built_in_controllers.h"
#include "experiments/controllers/controller_resources.h"

namespace rcdpr::experiments {
namespace {

using cdpr::Agent;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

cdpr::ControllerBlocks ComputedTorqueBlocks(const ControllerResources& resources) {
  cdpr::ControllerBlocks blocks;
  blocks.slider = resources.MakeFixedSliders();
  blocks.tension = resources.MakeComputedTorque();
  return blocks;
}

TEST(ControllerRegistry, HoldsThePaperPoliciesWithWhatTheyNeed) {
  const ControllerRegistry registry = BuiltInControllers();
  EXPECT_EQ(registry.Names(), (std::vector<std::string>{"pi0", "pi1", "pi2", "pi3", "pi4", "computed-torque",
                                                        "ct-integral", "ct-slider-agent", "pi1-dagger", "pi1-finetuned",
                                                        "pi3-dagger", "pi4-dagger", "pi1-dr", "pi4-dr", "lqr"}));
  EXPECT_EQ(registry.DefaultComparison(),
            (std::vector<std::string>{"pi0", "pi1", "pi2", "pi3", "pi4", "computed-torque", "ct-integral",
                                      "ct-slider-agent", "pi1-dagger", "pi1-finetuned", "pi3-dagger", "pi4-dagger"}));
  // The domain-randomised agents run their own files, on the same sliders as pi1 and pi4.
  EXPECT_EQ(registry.Get("pi1-dr").needs.actors.front().file, "tau-dr.policy");
  EXPECT_EQ(registry.Get("pi4-dr").needs.actors.back().file, "tension-slider-dr.policy");
  EXPECT_EQ(registry.Get("pi4-dr").needs.actors.front().file, "slider.policy");
  const ControllerNeeds& pi0 = registry.Get("pi0").needs;
  EXPECT_TRUE(pi0.slider_priors);
  EXPECT_TRUE(pi0.actors.empty());
  EXPECT_EQ(pi0.slider_start, SliderStart::kInitialPoint);
  const ControllerNeeds& pi1 = registry.Get("pi1").needs;
  ASSERT_EQ(pi1.actors.size(), 1u);
  EXPECT_EQ(pi1.actors[0].file, "tau.policy");
  EXPECT_EQ(pi1.actors[0].agent, Agent::kTau);
  EXPECT_EQ(pi1.slider_start, SliderStart::kZero);
  const ControllerNeeds& pi4 = registry.Get("pi4").needs;
  ASSERT_EQ(pi4.actors.size(), 2u);
  EXPECT_EQ(pi4.actors[0].agent, Agent::kSlider);
  EXPECT_EQ(pi4.actors[1].file, "tension-slider.policy");
  EXPECT_FALSE(pi4.slider_priors);
  EXPECT_TRUE(registry.Get("pi3").needs.slider_priors);
  // The baselines of pi1's and pi4's cost run on their sliders.
  const ControllerNeeds& ct = registry.Get("computed-torque").needs;
  EXPECT_TRUE(ct.actors.empty());
  EXPECT_FALSE(ct.slider_priors);
  EXPECT_EQ(ct.slider_start, pi1.slider_start);
  const ControllerNeeds& ct_slider = registry.Get("ct-slider-agent").needs;
  ASSERT_EQ(ct_slider.actors.size(), 1u);
  EXPECT_EQ(ct_slider.actors[0].file, pi4.actors[0].file);
  EXPECT_EQ(ct_slider.actors[0].agent, Agent::kSlider);
  EXPECT_EQ(ct_slider.slider_start, pi4.slider_start);
  EXPECT_FALSE(registry.Get("lqr").compared_by_default);
}

TEST(ControllerRegistry, AUserControllerJoinsAfterThePapers) {
  ControllerRegistry registry = BuiltInControllers();
  registry.Register({"my-ct_2.0", "computed torque, registered by a user", {}, ComputedTorqueBlocks});
  EXPECT_TRUE(registry.Has("my-ct_2.0"));
  EXPECT_EQ(registry.DefaultComparison().back(), "my-ct_2.0");
  EXPECT_EQ(registry.Get("my-ct_2.0").description, "computed torque, registered by a user");
}

TEST(ControllerRegistry, RejectsBadRegistrations) {
  ControllerRegistry registry = BuiltInControllers();
  auto rejects = [&](ControllerDefinition definition, const std::string& message) {
    EXPECT_THAT([&] { registry.Register(definition); }, ThrowsMessage<std::invalid_argument>(HasSubstr(message)))
        << definition.name;
  };
  rejects({"", "x", {}, ComputedTorqueBlocks}, "a name is letters, digits");
  rejects({"my pd", "x", {}, ComputedTorqueBlocks}, "controller 'my pd': a name is letters, digits");
  rejects({"a,b", "x", {}, ComputedTorqueBlocks}, "a name is letters, digits");
  rejects({"open-loop", "x", {}, ComputedTorqueBlocks}, "reserved for simulate's replay");
  rejects({"pi3", "x", {}, ComputedTorqueBlocks}, "controller 'pi3' is already registered");
  rejects({"mine", "", {}, ComputedTorqueBlocks}, "needs a one-line description");
  rejects({"mine", "two\nlines", {}, ComputedTorqueBlocks}, "needs a one-line description");
  rejects({"mine", "x", {}, nullptr}, "needs a factory");
  rejects({"mine", "x", {{{"", Agent::kTau}}}, ComputedTorqueBlocks}, "an actor without a file name");
  EXPECT_EQ(registry.Names().size(), BuiltInControllers().Names().size());
}

TEST(ControllerRegistry, NamesTheRegisteredControllersForAnUnknownOne) {
  EXPECT_THAT([] { BuiltInControllers().Get("pi9"); }, ThrowsMessage<std::invalid_argument>(HasSubstr(
                                                           "no controller 'pi9' (registered: pi0, pi1, pi2, pi3, pi4, "
                                                           "computed-torque, ct-integral, ct-slider-agent, pi1-dagger, "
                                                           "pi1-finetuned, pi3-dagger, pi4-dagger, pi1-dr, pi4-dr, "
                                                           "lqr)")));
}

}  // namespace
}  // namespace rcdpr::experiments
