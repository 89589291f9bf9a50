#pragma once

#include <string>

namespace rcdpr::systems {

// The vector instructions this build of rcdpr was compiled for (CMake's RCDPR_SIMD, recorded in
// the installed package as RCDPR_SIMD too): "avx512" (AVX-512 F, DQ, VL, BW with AVX2 and FMA),
// "avx2" (AVX2 and FMA) or "default" (the compiler's baseline, SSE2). Eigen's fixed-size types
// change their layout with them, so everything linked together must be built alike.
const char* BuildInstructionSet();

// Empty when this CPU runs every instruction the build uses; else one line saying which it lacks
// and how to rebuild. A program linked with rcdpr::systems checks this before main (a constructor
// compiled for the baseline instruction set), prints the line and exits with status 1, rather than
// dying later of an illegal instruction.
std::string MissingInstructions();

namespace internal {
// MissingInstructions for a build of `build` on a CPU whose features (GCC's names: "avx512f",
// "avx512dq", "avx512vl", "avx512bw", "avx2", "fma") `cpu_has` reports.
std::string DescribeMissingInstructions(const std::string& build, bool (*cpu_has)(const char* feature));
}  // namespace internal

}  // namespace rcdpr::systems
