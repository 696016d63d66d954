include(CMakePackageConfigHelpers)
install(TARGETS abut EXPORT abutTargets)
install(EXPORT abutTargets NAMESPACE abut:: DESTINATION lib/cmake/abut)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/abutConfig.cmake.in
  ${PROJECT_BINARY_DIR}/abutConfig.cmake INSTALL_DESTINATION lib/cmake/abut)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/abutConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/abutConfig.cmake ${PROJECT_BINARY_DIR}/abutConfigVersion.cmake
  DESTINATION lib/cmake/abut)

# find_package(abut) against the build tree too (-Dabut_DIR=<build dir>): the same
# config file beside an export of the build-tree targets (headers from the sources).
export(EXPORT abutTargets NAMESPACE abut:: FILE ${PROJECT_BINARY_DIR}/abutTargets.cmake)

# The contract test suites (typed GoogleTest suites a user's own element, law,
# integrator, ... instantiates) and the helpers they use; the user links GTest.
file(GLOB abut_contract_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/contracts/*.hpp)
install(FILES ${abut_contract_headers} DESTINATION include/abut/tests/contracts)
