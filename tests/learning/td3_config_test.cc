#include "learning/td3/td3_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

namespace rcdpr::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The defaults of the reference TD3.py (Fujimoto et al. 2018), hidden sizes aside.
TEST(Td3Config, DefaultsAreTheReferenceImplementation) {
  const Td3Config config;
  EXPECT_EQ(config.discount, 0.99);
  EXPECT_EQ(config.tau, 0.005);
  EXPECT_EQ(config.policy_noise, 0.2);
  EXPECT_EQ(config.noise_clip, 0.5);
  EXPECT_EQ(config.policy_delay, 2);
  EXPECT_EQ(config.exploration_noise, 0.1);
  EXPECT_EQ(config.actor_learning_rate, 3e-4);
  EXPECT_EQ(config.critic_learning_rate, 3e-4);
  EXPECT_EQ(config.actor_hidden_sizes, (std::vector<int>{64, 64}));
  EXPECT_NO_THROW(config.Validate());
}

TEST(Td3Config, FieldsRoundTripExactly) {
  Td3Config config;
  config.actor_hidden_sizes = {32, 16, 8};
  config.critic_hidden_sizes = {7};
  config.critic_hidden_activation = Activation::kTanh;
  config.actor_learning_rate = 1e-5;
  config.discount = 0.1 + 0.2;  // not representable in few digits
  const Td3Config copy = Td3Config::FromFields(config.ToFields());
  EXPECT_EQ(copy.ToFields(), config.ToFields());
  EXPECT_EQ(copy.discount, config.discount);
  EXPECT_EQ(copy.actor_hidden_sizes, config.actor_hidden_sizes);
  EXPECT_EQ(copy.critic_hidden_activation, Activation::kTanh);
}

// The order checkpoints have always held them in (the loop's fields follow); a field added later
// comes last (anchor_alpha; a checkpoint without it was written with its default, 0).
TEST(Td3Config, FieldsInTheCheckpointsOrder) {
  std::vector<std::string> names;
  for (const auto& [name, value] : Td3Config().ToFields()) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"actor_hidden_sizes", "critic_hidden_sizes", "actor_hidden_activation",
                                             "critic_hidden_activation", "discount", "tau", "policy_noise",
                                             "noise_clip", "policy_delay", "exploration_noise", "actor_learning_rate",
                                             "critic_learning_rate", "adam_beta1", "adam_beta2", "adam_epsilon",
                                             "anchor_alpha"}));
  ConfigFields older = Td3Config().ToFields();
  older.pop_back();
  Td3Config::AddFieldsAddedLater(&older);
  EXPECT_EQ(older, Td3Config().ToFields());
  EXPECT_TRUE(Td3Config::HasField("tau"));
  EXPECT_FALSE(Td3Config::HasField("batch_size"));
}

TEST(Td3Config, FromFieldsRejectsBadInput) {
  auto fields = Td3Config().ToFields();
  auto missing = fields;
  missing.pop_back();
  EXPECT_THAT([&] { Td3Config::FromFields(missing); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("missing field 'anchor_alpha'")));
  auto unknown = fields;
  unknown.emplace_back("learning_rate", "1");
  EXPECT_THAT([&] { Td3Config::FromFields(unknown); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("unknown field 'learning_rate'")));
  auto twice = fields;
  twice.push_back(fields.front());
  EXPECT_THAT([&] { Td3Config::FromFields(twice); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("field 'actor_hidden_sizes' given twice")));
  auto malformed = fields;
  malformed[8].second = "2x";  // policy_delay
  EXPECT_THAT([&] { Td3Config::FromFields(malformed); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "Td3Config::FromFields: field 'policy_delay' is malformed (expected an integer, got '2x')")));
  auto activation = fields;
  activation[2].second = "sigmoid";
  EXPECT_THAT([&] { Td3Config::FromFields(activation); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("expected identity, relu or tanh, got 'sigmoid'")));
}

TEST(Td3Config, ValidateNamesTheField) {
  const auto error_of = [](const std::function<void(Td3Config*)>& edit) {
    Td3Config config;
    edit(&config);
    try {
      config.Validate();
    } catch (const FieldError& e) {
      return e.field() + ": " + e.what();
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of([](Td3Config* c) { c->policy_delay = 0; }),
            "policy_delay: Td3Config::Validate: policy_delay is invalid (expected an integer in [1, 1000], got 0)");
  EXPECT_THAT(error_of([](Td3Config* c) { c->policy_delay = 1001; }), HasSubstr("policy_delay: "));
  EXPECT_THAT(error_of([](Td3Config* c) { c->tau = 1.5; }), HasSubstr("tau is invalid"));
  EXPECT_THAT(error_of([](Td3Config* c) {
                c->critic_hidden_sizes = {64, -1};
              }),
              HasSubstr("critic_hidden_sizes is invalid (expected at most 8 sizes in [1, 4096], got 64,-1)"));
  EXPECT_THAT(error_of([](Td3Config* c) {
                c->actor_hidden_sizes = {64, 100000};
              }),
              HasSubstr("actor_hidden_sizes is invalid (expected at most 8 sizes in [1, 4096], got 64,100000)"));
  EXPECT_THAT(error_of([](Td3Config* c) { c->actor_hidden_sizes = std::vector<int>(9, 8); }),
              HasSubstr("actor_hidden_sizes: "));
  EXPECT_THAT(error_of([](Td3Config* c) { c->noise_clip = -1.0; }), HasSubstr("noise_clip: "));
  EXPECT_THAT(error_of([](Td3Config* c) { c->adam_beta2 = 1.0; }), HasSubstr("adam_beta2: "));
}

}  // namespace
}  // namespace rcdpr::learning
