# `cmake --install build --prefix P`: bin/exactgrasp, share/exactgrasp/suite, the public headers, the libraries, and the
# CMake package lib/cmake/exactgrasp (find_package(exactgrasp) → exactgrasp::engine, ::exact, ::fast, ::spatial,
# ::verify, ::fuzz and the umbrella exactgrasp::exactgrasp). docs/library.md.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(exactgrasp_libraries GLOBAL PROPERTY EXACTGRASP_LIBRARIES)
install(TARGETS ${exactgrasp_libraries} EXPORT exactgrasp-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS exactgrasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The frozen conformance suite (docs/suite.md): bin/exactgrasp finds it at ../share/exactgrasp/suite.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/suite/ DESTINATION ${CMAKE_INSTALL_DATADIR}/exactgrasp/suite)
foreach(folder engine exact fast verify spatial fuzz api)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()

set(EXACTGRASP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/exactgrasp)
install(EXPORT exactgrasp-targets NAMESPACE exactgrasp:: DESTINATION ${EXACTGRASP_CMAKE_DIR}
        FILE exactgrasp-targets.cmake)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/exactgrasp-config.cmake.in
                              ${PROJECT_BINARY_DIR}/exactgrasp-config.cmake
                              INSTALL_DESTINATION ${EXACTGRASP_CMAKE_DIR})
# 0.x: a minor version may change the API, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/exactgrasp-config-version.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/exactgrasp-config.cmake
              ${PROJECT_BINARY_DIR}/exactgrasp-config-version.cmake
        DESTINATION ${EXACTGRASP_CMAKE_DIR})
