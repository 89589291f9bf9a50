#include "systems/framework/instruction_set.h"

#include <cstdio>
#include <cstdlib>

namespace rcdpr::systems {
namespace {

// Everything here runs before main, possibly on a CPU without the build's instructions: compiled
// for the x86-64 baseline whatever the rest of the library uses.
#define RCDPR_BASELINE __attribute__((target("arch=x86-64")))

RCDPR_BASELINE bool CpuHas(const char* feature) {
  const std::string name = feature;
  if (name == "avx512f") return __builtin_cpu_supports("avx512f");
  if (name == "avx512dq") return __builtin_cpu_supports("avx512dq");
  if (name == "avx512vl") return __builtin_cpu_supports("avx512vl");
  if (name == "avx512bw") return __builtin_cpu_supports("avx512bw");
  if (name == "avx2") return __builtin_cpu_supports("avx2");
  return name == "fma" && __builtin_cpu_supports("fma");
}

RCDPR_BASELINE std::string Missing() {
  __builtin_cpu_init();
  return internal::DescribeMissingInstructions(RCDPR_SIMD_NAME, CpuHas);
}

// Priority 101: before the default-priority static initializers of the rest of the program.
RCDPR_BASELINE __attribute__((constructor(101))) void CheckBeforeMain() {
  const std::string missing = Missing();
  if (missing.empty()) return;
  std::fprintf(stderr, "%s\n", missing.c_str());
  std::_Exit(1);
}

}  // namespace

namespace internal {

RCDPR_BASELINE std::string DescribeMissingInstructions(const std::string& build, bool (*cpu_has)(const char* feature)) {
  struct Feature {
    const char* name;
    const char* shown;
    bool avx2_builds;  // needed by "avx2" builds too (all are needed by "avx512" builds)
  };
  static const Feature kFeatures[] = {{"avx512f", "AVX-512F", false},   {"avx512dq", "AVX-512DQ", false},
                                      {"avx512vl", "AVX-512VL", false}, {"avx512bw", "AVX-512BW", false},
                                      {"avx2", "AVX2", true},           {"fma", "FMA", true}};
  std::string missing;
  for (const Feature& feature : kFeatures) {
    const bool needed = build == "avx512" || (build == "avx2" && feature.avx2_builds);
    if (needed && !cpu_has(feature.name)) missing += (missing.empty() ? "" : ", ") + std::string(feature.shown);
  }
  if (missing.empty()) return missing;
  return "rcdpr: this build uses " + build + " vector instructions, and this CPU lacks " + missing +
         "; rebuild rcdpr on it (or with -DRCDPR_SIMD=avx2 or -DRCDPR_SIMD=default)";
}

}  // namespace internal

const char* BuildInstructionSet() { return RCDPR_SIMD_NAME; }

std::string MissingInstructions() { return Missing(); }

}  // namespace rcdpr::systems
