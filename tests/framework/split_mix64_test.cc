#include "systems/framework/split_mix64.h"

#include <gtest/gtest.h>

namespace rcdpr::systems {
namespace {

// The first outputs for seed 1234567, as Vigna's reference splitmix64.c gives them (checked
// against an independent transcription of it in Python), and for seed 0 (0xe220a8397b1dcdaf).
TEST(SplitMix64, MatchesTheReferenceOutputs) {
  SplitMix64 mixer(1234567);
  EXPECT_EQ(mixer.Next(), 6457827717110365317ULL);
  EXPECT_EQ(mixer.Next(), 3203168211198807973ULL);
  EXPECT_EQ(mixer.Next(), 9817491932198370423ULL);
  EXPECT_EQ(mixer.Next(), 4593380528125082431ULL);
  EXPECT_EQ(mixer.Next(), 16408922859458223821ULL);
  EXPECT_EQ(SplitMix64(0).Next(), 0xe220a8397b1dcdafULL);
}

TEST(SplitMix64, NthOutputSkipsAhead) {
  SplitMix64 mixer(987654321);
  for (std::uint64_t n = 0; n < 20; ++n) EXPECT_EQ(SplitMix64::NthOutput(987654321, n), mixer.Next()) << n;
  EXPECT_EQ(SplitMix64::NthOutput(1234567, 4), 16408922859458223821ULL);
}

}  // namespace
}  // namespace rcdpr::systems
