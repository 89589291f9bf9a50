#include "learning/common/random_generator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace rcdpr::learning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The engine itself is tested in tests/framework/random_generator_test.cc; here, its checkpoint form.
TEST(RandomGeneratorIo, StateRoundTripResumesTheSequence) {
  RandomGenerator a(123);
  for (int i = 0; i < 7; ++i) a.Normal();
  BinaryWriter writer;
  WriteRandomGenerator(a, &writer);
  EXPECT_EQ(writer.bytes().size(), 32u);
  BinaryReader reader(writer.bytes(), "test");
  RandomGenerator b(999);
  ReadRandomGenerator(&reader, "agent generator", &b);
  reader.ExpectEnd();
  for (int i = 0; i < 50; ++i) ASSERT_EQ(a.Normal(), b.Normal());
}

TEST(RandomGeneratorIo, RejectsTheAllZeroStateAndTruncation) {
  BinaryWriter writer;
  for (int i = 0; i < 4; ++i) writer.WriteU64(0);
  RandomGenerator generator(1);
  BinaryReader zero(writer.bytes(), "ckpt");
  EXPECT_THAT([&] { ReadRandomGenerator(&zero, "agent generator", &generator); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("ckpt: corrupt payload: agent generator is the invalid all-zero state")));
  BinaryReader short_reader(writer.bytes().substr(0, 20), "ckpt");
  EXPECT_THAT([&] { ReadRandomGenerator(&short_reader, "agent generator", &generator); },
              ThrowsMessage<std::runtime_error>(HasSubstr("truncated payload: agent generator needs 8 bytes")));
}

}  // namespace
}  // namespace rcdpr::learning
