#include "systems/framework/instruction_set.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace rcdpr::systems {
namespace {

using ::testing::AnyOf;
using ::testing::Eq;

bool OnlySse2(const char*) { return false; }
bool AllButAvx512Bw(const char* feature) { return std::string(feature) != "avx512bw"; }
bool Everything(const char*) { return true; }

TEST(InstructionSet, NamesWhatTheCpuLacks) {
  EXPECT_EQ(internal::DescribeMissingInstructions("avx512", AllButAvx512Bw),
            "rcdpr: this build uses avx512 vector instructions, and this CPU lacks AVX-512BW; rebuild rcdpr on it "
            "(or with -DRCDPR_SIMD=avx2 or -DRCDPR_SIMD=default)");
  EXPECT_EQ(internal::DescribeMissingInstructions("avx2", OnlySse2),
            "rcdpr: this build uses avx2 vector instructions, and this CPU lacks AVX2, FMA; rebuild rcdpr on it "
            "(or with -DRCDPR_SIMD=avx2 or -DRCDPR_SIMD=default)");
  EXPECT_EQ(internal::DescribeMissingInstructions("avx2", AllButAvx512Bw), "");
  EXPECT_EQ(internal::DescribeMissingInstructions("avx512", Everything), "");
  EXPECT_EQ(internal::DescribeMissingInstructions("default", OnlySse2), "");
}

// The build runs where it was built (CMake picks the widest set the build machine runs).
TEST(InstructionSet, ThisCpuRunsThisBuild) {
  EXPECT_THAT(std::string(BuildInstructionSet()), AnyOf(Eq("avx512"), Eq("avx2"), Eq("default")));
  EXPECT_EQ(MissingInstructions(), "");
}

}  // namespace
}  // namespace rcdpr::systems
