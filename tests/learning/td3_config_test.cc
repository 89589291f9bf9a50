#include "learning/td3/td3_config.h"

#include <functional>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rcdpr::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The defaults of the reference TD3.py / main.py (Fujimoto et al. 2018), hidden sizes aside.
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
  EXPECT_EQ(config.batch_size, 256);
  EXPECT_EQ(config.buffer_capacity, 1000000);
  EXPECT_EQ(config.warmup_steps, 25000);
  EXPECT_EQ(config.evaluation_period_steps, 5000);
  EXPECT_EQ(config.updates_per_step, 1);
  EXPECT_EQ(config.actor_hidden_sizes, (std::vector<int>{64, 64}));
  EXPECT_NO_THROW(config.Validate());
}

TEST(Td3Config, TableIPresets) {
  struct Expected {
    const char* agent;
    int episodes;
    double critic_lr;
    double actor_lr;
    int buffer;
    int batch;
  };
  for (const Expected& row : {Expected{"tau", 500, 1e-3, 1e-3, 10000, 512},
                              Expected{"end-to-end", 5000, 1e-3, 1e-3, 100000, 2048},
                              Expected{"slider", 500, 1e-3, 1e-5, 50000, 1024},
                              Expected{"tension", 1000, 1e-3, 1e-5, 50000, 2048}}) {
    SCOPED_TRACE(row.agent);
    const Td3Config config = Td3Config::FromTableI(row.agent);
    EXPECT_EQ(config.episodes, row.episodes);
    EXPECT_EQ(config.critic_learning_rate, row.critic_lr);
    EXPECT_EQ(config.actor_learning_rate, row.actor_lr);
    EXPECT_EQ(config.buffer_capacity, row.buffer);
    EXPECT_EQ(config.batch_size, row.batch);
    EXPECT_EQ(config.tau, 0.005);
    EXPECT_NO_THROW(config.Validate());
  }
  EXPECT_THAT([] { Td3Config::FromTableI("sliders"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("unknown agent 'sliders' (expected one of tau, end-to-end, slider, tension)")));
}

TEST(Td3Config, FieldsRoundTripExactly) {
  Td3Config config;
  config.actor_hidden_sizes = {32, 16, 8};
  config.critic_hidden_sizes = {7};
  config.critic_hidden_activation = Activation::kTanh;
  config.actor_learning_rate = 1e-5;
  config.discount = 0.1 + 0.2;  // not representable in few digits
  config.evaluation_seeds = {};
  config.evaluation_period_steps = 0;
  config.seed = 18446744073709551615ULL;
  config.max_env_steps = 123456789012LL;
  const Td3Config copy = Td3Config::FromFields(config.ToFields());
  EXPECT_EQ(copy.ToFields(), config.ToFields());
  EXPECT_EQ(copy.discount, config.discount);
  EXPECT_EQ(copy.seed, config.seed);
  EXPECT_EQ(copy.actor_hidden_sizes, config.actor_hidden_sizes);
  EXPECT_EQ(copy.critic_hidden_activation, Activation::kTanh);
  EXPECT_TRUE(copy.evaluation_seeds.empty());
}

TEST(Td3Config, FromFieldsRejectsBadInput) {
  auto fields = Td3Config().ToFields();
  auto missing = fields;
  missing.pop_back();
  EXPECT_THAT([&] { Td3Config::FromFields(missing); }, ThrowsMessage<std::invalid_argument>(HasSubstr("missing field 'seed'")));
  auto unknown = fields;
  unknown.emplace_back("learning_rate", "1");
  EXPECT_THAT([&] { Td3Config::FromFields(unknown); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("unknown field 'learning_rate'")));
  auto malformed = fields;
  malformed[15].second = "25x";
  EXPECT_THAT([&] { Td3Config::FromFields(malformed); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("field 'batch_size' is malformed (expected an integer, got '25x')")));
}

TEST(Td3Config, ValidateNamesTheField) {
  Td3Config config;
  config.policy_delay = 0;
  EXPECT_THAT([&] { config.Validate(); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("Td3Config::Validate: policy_delay is invalid (expected an integer in [1, 1000], got 0)")));
  config = Td3Config();
  config.tau = 1.5;
  EXPECT_THAT([&] { config.Validate(); }, ThrowsMessage<std::invalid_argument>(HasSubstr("tau is invalid")));
  config = Td3Config();
  config.critic_hidden_sizes = {64, -1};
  EXPECT_THAT([&] { config.Validate(); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "critic_hidden_sizes is invalid (expected at most 8 sizes in [1, 4096], got 64,-1)")));
}

// Every integer field has a range: a typo cannot ask for a buffer beyond the machine's memory.
TEST(Td3Config, ValidateBoundsEveryIntegerField) {
  const auto error_of = [](const std::function<void(Td3Config*)>& edit) {
    Td3Config config;
    edit(&config);
    try {
      config.Validate();
    } catch (const Td3FieldError& e) {
      return e.field() + ": " + e.what();
    }
    return std::string("no error");
  };
  EXPECT_THAT(error_of([](Td3Config* c) { c->buffer_capacity = 2000000000; }),
              HasSubstr("buffer_capacity: Td3Config::Validate: buffer_capacity is invalid (expected an integer in [1, "
                        "10000000], got 2000000000)"));
  EXPECT_THAT(error_of([](Td3Config* c) { c->batch_size = 100000; }),
              HasSubstr("batch_size is invalid (expected an integer in [1, 65536], got 100000)"));
  EXPECT_THAT(error_of([](Td3Config* c) { c->actor_hidden_sizes = {64, 100000}; }),
              HasSubstr("actor_hidden_sizes is invalid (expected at most 8 sizes in [1, 4096], got 64,100000)"));
  EXPECT_THAT(error_of([](Td3Config* c) { c->actor_hidden_sizes = std::vector<int>(9, 8); }),
              HasSubstr("actor_hidden_sizes: "));
  EXPECT_THAT(error_of([](Td3Config* c) { c->episodes = 2000000; }),
              HasSubstr("episodes is invalid (expected an integer in [0, 1000000], got 2000000)"));
  EXPECT_THAT(error_of([](Td3Config* c) { c->updates_per_step = 101; }),
              HasSubstr("updates_per_step is invalid (expected an integer in [0, 100], got 101)"));
  EXPECT_THAT(error_of([](Td3Config* c) { c->warmup_steps = 20000000000; }),
              HasSubstr("warmup_steps is invalid (expected an integer in [0, 10000000000], got 20000000000)"));
  EXPECT_THAT(error_of([](Td3Config* c) { c->max_env_steps = -1; }), HasSubstr("max_env_steps: "));
  EXPECT_THAT(error_of([](Td3Config* c) { c->evaluation_period_steps = -1; }), HasSubstr("evaluation_period_steps: "));
  EXPECT_THAT(error_of([](Td3Config* c) { c->policy_delay = 1001; }), HasSubstr("policy_delay: "));
  EXPECT_THAT(error_of([](Td3Config* c) { c->evaluation_seeds = std::vector<uint64_t>(1001, 0); }),
              HasSubstr("evaluation_seeds is invalid (expected at most 1000 seeds, got 1001 seeds)"));
  for (const char* agent : {"tau", "end-to-end", "slider", "tension"}) EXPECT_NO_THROW(Td3Config::FromTableI(agent).Validate());
}

// Integer fields parse only decimal integers in their type's range: no wrapped or truncated value.
TEST(Td3Config, FromFieldsRejectsNonIntegersAndOverflow) {
  for (const char* text : {"1e3", "3.5", "4294967297", "2147483648", "0x10", ""}) {
    auto fields = Td3Config().ToFields();
    fields[15].second = text;  // batch_size
    EXPECT_THAT([&] { Td3Config::FromFields(fields); },
                ThrowsMessage<std::invalid_argument>(HasSubstr("field 'batch_size' is malformed"))) << text;
  }
}

}  // namespace
}  // namespace rcdpr::learning
