# install.cmake: what `cmake --install` puts under the prefix.
#   lib/libshimmy.so.X.Y.Z (+ .so.X, .so)   the shared library
#   include/shimmy/*.h                      the public headers (<shimmy/shimmy.h> includes all)
#   lib/pkgconfig/shimmy.pc                 for pkg-config
#   lib/cmake/shimmy/                       for find_package(shimmy): target shimmy::shimmy
#   bin/shimmy, share/man/man1/shimmy.1     the command-line tool and its manual page
include(CMakePackageConfigHelpers)

install(TARGETS libshimmy EXPORT shimmyTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS shimmy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/shimmy DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/shimmy/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/shimmy)

# pkg-config: the dependencies are shared libraries that libshimmy.so links
# itself, so a program needs only -lshimmy; the .private fields serve --static.
# Relocatable: the prefix is found from the .pc file's own place, so that
# `cmake --install build --prefix P` gives a right file under any P.
file(RELATIVE_PATH SHIMMY_PC_TO_PREFIX
  /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" SHIMMY_PC_TO_PREFIX "${SHIMMY_PC_TO_PREFIX}")
configure_file(cmake/shimmy.pc.in shimmy.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/shimmy.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

set(SHIMMY_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/shimmy)
install(EXPORT shimmyTargets NAMESPACE shimmy:: DESTINATION ${SHIMMY_CMAKE_DIR})
configure_package_config_file(cmake/shimmyConfig.cmake.in shimmyConfig.cmake
  INSTALL_DESTINATION ${SHIMMY_CMAKE_DIR})
write_basic_package_version_file(shimmyConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/shimmyConfig.cmake
  ${PROJECT_BINARY_DIR}/shimmyConfigVersion.cmake DESTINATION ${SHIMMY_CMAKE_DIR})

# The manual page, made from the help texts of the command and its commands.
add_custom_command(OUTPUT shimmy.1
  COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/manpage.py $<TARGET_FILE:shimmy> shimmy.1
  DEPENDS shimmy ${PROJECT_SOURCE_DIR}/scripts/manpage.py
  COMMENT "Writing the manual page shimmy.1")
add_custom_target(manpage ALL DEPENDS shimmy.1)
install(FILES ${PROJECT_BINARY_DIR}/shimmy.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
