# Helpers shared by every folder: one library per top-level folder, warnings on, exported as rcdpr::<name>.

add_library(rcdpr_compile_options INTERFACE)
# -ffp-contract=off: no fused multiply-adds the source did not ask for, so that Debug and Release
# builds compute the same numbers (Eigen's kernels use FMA explicitly and are unaffected).
target_compile_options(rcdpr_compile_options INTERFACE -Wall -Wextra -Wpedantic -ffp-contract=off)
if(RCDPR_SANITIZE)
  target_compile_options(rcdpr_compile_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(rcdpr_compile_options INTERFACE -fsanitize=address,undefined)
endif()
install(TARGETS rcdpr_compile_options EXPORT rcdpr_commonTargets)

# Vector instructions. Eigen's fixed-size types change alignment with the instruction set, so the
# flags must be the same in every translation unit that shares them: they are PUBLIC (exported)
# and reach consumers of the package too. The widest set the build machine runs is used: AVX-512
# (F, DQ, VL, BW) with FMA, else AVX2 with FMA, else the compiler's default (SSE2).
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-mavx512f -mavx512dq -mavx512vl -mavx512bw -mavx2 -mfma")
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx512f\") && __builtin_cpu_supports(\"avx512dq\") && __builtin_cpu_supports(\"avx512vl\") && __builtin_cpu_supports(\"avx512bw\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
  RCDPR_HAVE_AVX512)
set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
  RCDPR_HAVE_AVX2_FMA)
unset(CMAKE_REQUIRED_FLAGS)
if(RCDPR_HAVE_AVX512)
  set(rcdpr_default_simd avx512)
elseif(RCDPR_HAVE_AVX2_FMA)
  set(rcdpr_default_simd avx2)
else()
  set(rcdpr_default_simd default)
endif()
set(RCDPR_SIMD ${rcdpr_default_simd} CACHE STRING "Vector instructions: avx512, avx2 or default (the widest the build machine runs)")
set_property(CACHE RCDPR_SIMD PROPERTY STRINGS avx512 avx2 default)
add_library(rcdpr_arch INTERFACE)
if(RCDPR_SIMD STREQUAL "avx512")
  target_compile_options(rcdpr_arch INTERFACE -mavx512f -mavx512dq -mavx512vl -mavx512bw -mavx2 -mfma)
  # GCC 12's AVX-512 headers leave _mm512_undefined_* values "uninitialised" on purpose, and
  # -Wuninitialized reports them wherever Eigen's AVX-512 kernels inline (GCC bug 105593, fixed in
  # GCC 13). Only those two warnings, only there.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(rcdpr_compile_options INTERFACE -Wno-uninitialized -Wno-maybe-uninitialized)
  endif()
elseif(RCDPR_SIMD STREQUAL "avx2")
  target_compile_options(rcdpr_arch INTERFACE -mavx2 -mfma)
endif()
message(STATUS "rcdpr: vector instructions ${RCDPR_SIMD}")
install(TARGETS rcdpr_arch EXPORT rcdpr_commonTargets)

# rcdpr_add_library(<name> SOURCES ... HEADERS ... DEPENDS ...)
# Creates target rcdpr_<name> with alias rcdpr::<name>; headers install under include/ keeping
# their path from the project root, so "systems/framework/context.h" works both in-tree and installed.
# Each library is its own export set (rcdpr_<name>Targets): the package's components.
function(rcdpr_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;HEADERS;DEPENDS" ${ARGN})
  add_library(rcdpr_${name} ${ARG_SOURCES} ${ARG_HEADERS})
  add_library(rcdpr::${name} ALIAS rcdpr_${name})
  set_target_properties(rcdpr_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME rcdpr_${name})
  target_include_directories(rcdpr_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(rcdpr_${name} PUBLIC ${ARG_DEPENDS} rcdpr_arch PRIVATE rcdpr_compile_options)
  install(TARGETS rcdpr_${name} EXPORT rcdpr_${name}Targets
    ARCHIVE DESTINATION lib LIBRARY DESTINATION lib RUNTIME DESTINATION bin)
  install(EXPORT rcdpr_${name}Targets NAMESPACE rcdpr:: DESTINATION lib/cmake/rcdpr)
  foreach(header ${ARG_HEADERS})
    file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${header})
    get_filename_component(directory ${relative} DIRECTORY)
    install(FILES ${header} DESTINATION include/${directory})
  endforeach()
endfunction()
