#include "learning/off_policy/off_policy_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

namespace rcdpr::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The defaults of the reference main.py (Fujimoto et al. 2018).
TEST(OffPolicyConfig, DefaultsAreTheReferenceImplementation) {
  const OffPolicyConfig config;
  EXPECT_EQ(config.batch_size, 256);
  EXPECT_EQ(config.buffer_capacity, 1000000);
  EXPECT_EQ(config.warmup_steps, 25000);
  EXPECT_EQ(config.evaluation_period_steps, 5000);
  EXPECT_EQ(config.updates_per_step, 1);
  EXPECT_EQ(config.actor_start_steps, 0);  // not a setting of the reference: its actor trains from the start
  EXPECT_EQ(config.seed, 0u);
  EXPECT_NO_THROW(config.Validate());
}

TEST(OffPolicyConfig, FieldsRoundTripExactly) {
  OffPolicyConfig config;
  config.evaluation_seeds = {};
  config.evaluation_period_steps = 0;
  config.seed = 18446744073709551615ULL;
  config.max_env_steps = 123456789012LL;
  const OffPolicyConfig copy = OffPolicyConfig::FromFields(config.ToFields());
  EXPECT_EQ(copy.ToFields(), config.ToFields());
  EXPECT_EQ(copy.seed, config.seed);
  EXPECT_EQ(copy.max_env_steps, config.max_env_steps);
  EXPECT_TRUE(copy.evaluation_seeds.empty());
  EXPECT_EQ(config.ToFields().back(), (std::pair<std::string, std::string>{"seed", "18446744073709551615"}));
}

TEST(OffPolicyConfig, FromFieldsRejectsBadInput) {
  auto fields = OffPolicyConfig().ToFields();
  auto missing = fields;
  missing.pop_back();
  EXPECT_THAT([&] { OffPolicyConfig::FromFields(missing); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("missing field 'seed'")));
  auto unknown = fields;
  unknown.emplace_back("tau", "1");
  EXPECT_THAT([&] { OffPolicyConfig::FromFields(unknown); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("unknown field 'tau'")));
  auto negative_seed = fields;
  negative_seed.back().second = "-1";
  EXPECT_THAT(
      [&] { OffPolicyConfig::FromFields(negative_seed); },
      ThrowsMessage<std::invalid_argument>(HasSubstr("field 'seed' is malformed (expected an unsigned integer")));
}

// Integer fields parse only decimal integers in their type's range: no wrapped or truncated value.
TEST(OffPolicyConfig, FromFieldsRejectsNonIntegersAndOverflow) {
  for (const char* text : {"1e3", "3.5", "4294967297", "2147483648", "0x10", ""}) {
    auto fields = OffPolicyConfig().ToFields();
    fields[0].second = text;  // batch_size
    EXPECT_THAT([&] { OffPolicyConfig::FromFields(fields); },
                ThrowsMessage<std::invalid_argument>(HasSubstr("field 'batch_size' is malformed")))
        << text;
  }
}

// Every integer field has a range: a typo cannot ask for a buffer beyond the machine's memory.
// Checkpoints written before actor_start_steps existed were trained with its default.
TEST(OffPolicyConfig, FieldsAddedLaterTakeTheirDefaultInOlderSettings) {
  OffPolicyConfig config;
  config.seed = 4;
  config.actor_start_steps = 7;
  ConfigFields older;
  for (const auto& field : config.ToFields()) {
    if (field.first != "actor_start_steps") older.push_back(field);
  }
  OffPolicyConfig::AddFieldsAddedLater(&older);
  const OffPolicyConfig read = OffPolicyConfig::FromFields(older);
  EXPECT_EQ(read.actor_start_steps, 0);
  EXPECT_EQ(read.seed, 4u);
  ConfigFields current = config.ToFields();
  OffPolicyConfig::AddFieldsAddedLater(&current);
  EXPECT_EQ(current, config.ToFields());  // a field present is kept as it is
}

TEST(OffPolicyConfig, ValidateBoundsEveryIntegerField) {
  const auto error_of = [](const std::function<void(OffPolicyConfig*)>& edit) {
    OffPolicyConfig config;
    edit(&config);
    try {
      config.Validate();
    } catch (const FieldError& e) {
      return e.field() + ": " + e.what();
    }
    return std::string("no error");
  };
  EXPECT_THAT(error_of([](OffPolicyConfig* c) { c->buffer_capacity = 2000000000; }),
              HasSubstr("buffer_capacity: OffPolicyConfig::Validate: buffer_capacity is invalid (expected an integer "
                        "in [1, 10000000], got 2000000000)"));
  EXPECT_THAT(error_of([](OffPolicyConfig* c) { c->batch_size = 100000; }),
              HasSubstr("batch_size is invalid (expected an integer in [1, 65536], got 100000)"));
  EXPECT_THAT(error_of([](OffPolicyConfig* c) { c->episodes = 2000000; }),
              HasSubstr("episodes is invalid (expected an integer in [0, 1000000], got 2000000)"));
  EXPECT_THAT(error_of([](OffPolicyConfig* c) { c->updates_per_step = 101; }),
              HasSubstr("updates_per_step is invalid (expected an integer in [0, 100], got 101)"));
  EXPECT_THAT(error_of([](OffPolicyConfig* c) { c->warmup_steps = 20000000000; }),
              HasSubstr("warmup_steps is invalid (expected an integer in [0, 10000000000], got 20000000000)"));
  EXPECT_THAT(error_of([](OffPolicyConfig* c) { c->max_env_steps = -1; }), HasSubstr("max_env_steps: "));
  EXPECT_THAT(error_of([](OffPolicyConfig* c) { c->actor_start_steps = -1; }),
              HasSubstr("actor_start_steps is invalid (expected an integer in [0, 10000000000] (0: the actor trains "
                        "from the first update), got -1)"));
  EXPECT_THAT(error_of([](OffPolicyConfig* c) { c->evaluation_period_steps = -1; }),
              HasSubstr("evaluation_period_steps: "));
  EXPECT_THAT(error_of([](OffPolicyConfig* c) { c->evaluation_seeds = std::vector<uint64_t>(1001, 0); }),
              HasSubstr("evaluation_seeds is invalid (expected at most 1000 seeds, got 1001 seeds)"));
  EXPECT_THAT(error_of([](OffPolicyConfig* c) { c->evaluation_seeds.clear(); }),
              HasSubstr("evaluation_seeds is invalid (expected at least one seed when evaluation_period_steps > 0"));
}

}  // namespace
}  // namespace rcdpr::learning
