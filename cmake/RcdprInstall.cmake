# Install rule and exported CMake package: find_package(rcdpr [COMPONENTS ...]) gives rcdpr::systems,
# rcdpr::diagrams, ... (each library's export set is installed by rcdpr_add_library).
include(CMakePackageConfigHelpers)

install(EXPORT rcdpr_commonTargets NAMESPACE rcdpr:: DESTINATION lib/cmake/rcdpr)
if(RCDPR_BUILD_EXAMPLES)
  install(EXPORT rcdpr_toolTargets NAMESPACE rcdpr:: DESTINATION lib/cmake/rcdpr)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rcdprConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rcdprConfig.cmake INSTALL_DESTINATION lib/cmake/rcdpr)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rcdprConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/rcdprConfig.cmake
  ${PROJECT_BINARY_DIR}/rcdprConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/RcdprSimulationTest.cmake
  ${PROJECT_SOURCE_DIR}/cmake/RcdprRunCommand.cmake
  DESTINATION lib/cmake/rcdpr)
