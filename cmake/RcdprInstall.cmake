# Install rule and exported CMake package: find_package(rcdpr) gives rcdpr::systems, rcdpr::diagrams, ...
include(CMakePackageConfigHelpers)

install(EXPORT rcdprTargets NAMESPACE rcdpr:: DESTINATION lib/cmake/rcdpr)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rcdprConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rcdprConfig.cmake INSTALL_DESTINATION lib/cmake/rcdpr)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rcdprConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/rcdprConfig.cmake
  ${PROJECT_BINARY_DIR}/rcdprConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/RcdprSimulationTest.cmake
  DESTINATION lib/cmake/rcdpr)
