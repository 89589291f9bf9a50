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
install(TARGETS rcdpr_compile_options EXPORT rcdprTargets)

# Vector instructions. Eigen's fixed-size types change alignment with the instruction set, so the
# flags must be the same in every translation unit that shares them: they are PUBLIC (exported)
# and reach consumers of the package too. AVX2+FMA is used when the build machine runs it.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
  RCDPR_HAVE_AVX2_FMA)
unset(CMAKE_REQUIRED_FLAGS)
option(RCDPR_USE_AVX2 "Compile with -mavx2 -mfma (on when the build machine supports it)" ${RCDPR_HAVE_AVX2_FMA})
add_library(rcdpr_arch INTERFACE)
if(RCDPR_USE_AVX2)
  target_compile_options(rcdpr_arch INTERFACE -mavx2 -mfma)
endif()
install(TARGETS rcdpr_arch EXPORT rcdprTargets)

# rcdpr_add_library(<name> SOURCES ... HEADERS ... DEPENDS ...)
# Creates target rcdpr_<name> with alias rcdpr::<name>; headers install under include/ keeping
# their path from the project root, so "systems/framework/context.h" works both in-tree and installed.
function(rcdpr_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;HEADERS;DEPENDS" ${ARGN})
  add_library(rcdpr_${name} ${ARG_SOURCES} ${ARG_HEADERS})
  add_library(rcdpr::${name} ALIAS rcdpr_${name})
  set_target_properties(rcdpr_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME rcdpr_${name})
  target_include_directories(rcdpr_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(rcdpr_${name} PUBLIC ${ARG_DEPENDS} rcdpr_arch PRIVATE rcdpr_compile_options)
  install(TARGETS rcdpr_${name} EXPORT rcdprTargets
    ARCHIVE DESTINATION lib LIBRARY DESTINATION lib RUNTIME DESTINATION bin)
  foreach(header ${ARG_HEADERS})
    file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${header})
    get_filename_component(directory ${relative} DIRECTORY)
    install(FILES ${header} DESTINATION include/${directory})
  endforeach()
endfunction()
