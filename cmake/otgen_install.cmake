# `cmake --install`: the runtime library, its public headers (include/otgen/), the otgen CLI
# when built, and the CMake package that find_package(otgen) reads (targets otgen::runtime
# and otgen::cli).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(OTGEN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/otgen)

install(TARGETS otgen_runtime EXPORT otgenTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/otgen
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
if(OTGEN_BUILD_CLI)
  set_target_properties(otgen PROPERTIES EXPORT_NAME cli)
  install(TARGETS otgen EXPORT otgenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/otgen)

install(EXPORT otgenTargets NAMESPACE otgen:: DESTINATION ${OTGEN_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/otgenConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/otgenConfig.cmake
                              INSTALL_DESTINATION ${OTGEN_CMAKE_DIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/otgenConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/otgenConfig.cmake
              ${PROJECT_BINARY_DIR}/otgenConfigVersion.cmake
        DESTINATION ${OTGEN_CMAKE_DIR})
