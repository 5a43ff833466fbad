# SPDX-FileCopyrightText: 2026 Enliven contributors
# SPDX-License-Identifier: MIT
# What `cmake --install` puts in the prefix (docs/packaging.md):
#   lib/libenliven.a, lib/libenliven.so*    the C API (bridge/CMakeLists.txt)
#   include/enliven/enliven.h               its one header
#   bin/enliven                             the command line, with ENLIVEN_BUILD_TOOLS
#   lib/cmake/Enliven/                      find_package(Enliven) -> Enliven::enliven
#   lib/pkgconfig/enliven.pc                pkg-config enliven
# The CMake package and the .pc file find the prefix from where they are, so the installed
# tree can be moved (or staged with DESTDIR) as it is.
include(CMakePackageConfigHelpers)

set(ENLIVEN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Enliven)

install(FILES ${PROJECT_SOURCE_DIR}/bridge/include/enliven/enliven.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/enliven)

# One export set per library, so that EnlivenConfig.cmake can load the archive only when
# the libraries it needs are found, and the shared library alone needs nothing more.
install(TARGETS enliven_static EXPORT EnlivenStaticTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT EnlivenStaticTargets NAMESPACE Enliven:: DESTINATION ${ENLIVEN_INSTALL_CMAKEDIR})
if(TARGET enliven_shared)
  install(TARGETS enliven_shared EXPORT EnlivenSharedTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT EnlivenSharedTargets NAMESPACE Enliven:: DESTINATION ${ENLIVEN_INSTALL_CMAKEDIR})
endif()

if(TARGET enliven_cli)
  install(TARGETS enliven_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

configure_package_config_file(EnlivenConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/EnlivenConfig.cmake
  INSTALL_DESTINATION ${ENLIVEN_INSTALL_CMAKEDIR} NO_SET_AND_CHECK_MACRO)
# 0.x: a minor release may break the API, so only the same major.minor matches (as the
# SONAME, bridge/CMakeLists.txt).
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(_enl_compatibility SameMinorVersion)
else()
  set(_enl_compatibility SameMajorVersion)
endif()
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/EnlivenConfigVersion.cmake
  COMPATIBILITY ${_enl_compatibility})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/EnlivenConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/EnlivenConfigVersion.cmake
        DESTINATION ${ENLIVEN_INSTALL_CMAKEDIR})

# pkg-config: the prefix relative to the .pc file (${pcfiledir}, which pkg-config and pkgconf
# both define), unless the lib folder was given as an absolute path.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(ENLIVEN_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(ENLIVEN_PC_LIBDIR "${CMAKE_INSTALL_FULL_LIBDIR}")
  set(ENLIVEN_PC_INCLUDEDIR "${CMAKE_INSTALL_FULL_INCLUDEDIR}")
else()
  file(RELATIVE_PATH _enl_up "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
  string(REGEX REPLACE "/$" "" _enl_up "${_enl_up}")
  set(ENLIVEN_PC_PREFIX "\${pcfiledir}/${_enl_up}")
  set(ENLIVEN_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(ENLIVEN_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file(enliven.pc.in ${CMAKE_CURRENT_BINARY_DIR}/enliven.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/enliven.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
