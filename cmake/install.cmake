# Install rules: `cmake --install build --prefix P` installs
#   component Runtime:     bin/mirsplan-server, bin/mirsplan (when built)
#   component Development: the public headers, the libraries and the CMake
#                          package, for find_package(mirsplan 0.2) and
#                          mirsplan::core, ::import, ::api, ::synthetic,
#                          ::thread_pool.
# The Dockerfile installs the Runtime component with these same rules.
include(CMakePackageConfigHelpers)

set(MIRSPLAN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mirsplan)

install(TARGETS mirsplan_core mirsplan_import mirsplan_api mirsplan_synthetic mirsplan_thread_pool
        EXPORT mirsplanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Development)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/mirsplan ${PROJECT_SOURCE_DIR}/api/include/mirsplan
        ${PROJECT_BINARY_DIR}/core/include/mirsplan
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT Development
        FILES_MATCHING PATTERN "*.h")
install(EXPORT mirsplanTargets NAMESPACE mirsplan:: DESTINATION ${MIRSPLAN_INSTALL_CMAKEDIR}
        COMPONENT Development)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mirsplanConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/mirsplanConfig.cmake
                              INSTALL_DESTINATION ${MIRSPLAN_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the API, so 0.2 accepts 0.2.* only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mirsplanConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mirsplanConfig.cmake ${PROJECT_BINARY_DIR}/mirsplanConfigVersion.cmake
        DESTINATION ${MIRSPLAN_INSTALL_CMAKEDIR} COMPONENT Development)

foreach(program mirsplan-server mirsplan)
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
  endif()
endforeach()
