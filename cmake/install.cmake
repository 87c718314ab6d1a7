# cmake --install: the library, its headers, the command line and skelhexConfig.cmake, so that
# another project can find_package(skelhex CONFIG) and link skelhex::skelhex.
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

set(SKELHEX_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/skelhex)

install(TARGETS skelhex EXPORT skelhexTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/skelhex DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
if(SKELHEX_BUILD_CLI)
  install(TARGETS skelhex_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(EXPORT skelhexTargets NAMESPACE skelhex:: DESTINATION ${SKELHEX_CMAKE_INSTALL_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/skelhexConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/skelhexConfig.cmake
                              INSTALL_DESTINATION ${SKELHEX_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/skelhexConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/skelhexConfig.cmake ${PROJECT_BINARY_DIR}/skelhexConfigVersion.cmake
        DESTINATION ${SKELHEX_CMAKE_INSTALL_DIR})
