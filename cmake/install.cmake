# What `cmake --install` puts under the prefix, and the .deb CPack makes of it
# (`cpack -G DEB` in the build folder). The binary needs nothing of the source
# tree at run time: shaders and the lecture style are compiled in; the fonts
# and Mesa come from the system (the .deb's Depends).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS geofig RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The CMake package: find_package(geofig CONFIG) in a lecturer's own project.
set(GEOFIG_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/geofig)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/geofigConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/geofigConfig.cmake
  INSTALL_DESTINATION ${GEOFIG_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/geofigConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/geofigConfig.cmake ${PROJECT_BINARY_DIR}/package/geofigConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/GeofigGolden.cmake ${PROJECT_SOURCE_DIR}/cmake/GeofigFigures.cmake
              ${PROJECT_SOURCE_DIR}/cmake/GeofigExecutable.cmake
        DESTINATION ${GEOFIG_CMAKE_DIR})

# Bash completion: commands and options read from geofig's own --help, so it
# never falls behind the parser.
install(FILES ${PROJECT_SOURCE_DIR}/packaging/geofig.bash-completion
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME geofig)
# The documents, beside the licence. The installed README is the repository's
# without its gallery: the gallery shows the golden images of the test suite,
# which a package has no business carrying (several MiB of 300 dpi PNGs), and
# its links into docs/ point at the same folder once installed
# (cmake/installed_readme.cmake).
set(readme ${PROJECT_BINARY_DIR}/package/README.md)
add_custom_command(OUTPUT ${readme}
  COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/README.md -DOUT=${readme}
          -P ${PROJECT_SOURCE_DIR}/cmake/installed_readme.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/cmake/installed_readme.cmake
  COMMENT "README for installing, without the gallery")
add_custom_target(geofig_readme ALL DEPENDS ${readme})
install(FILES ${readme} ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/docs/scene-language.md
              ${PROJECT_SOURCE_DIR}/docs/limits.md ${PROJECT_SOURCE_DIR}/docs/workloads.md
              ${PROJECT_SOURCE_DIR}/docs/decisions.md ${PROJECT_SOURCE_DIR}/docs/serve.md
              ${PROJECT_SOURCE_DIR}/docs/first-figure.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The man page, made from the help of geofig and of each command by help2man
# (scripts/setup.sh test installs it); without help2man the build says so and
# goes on. Its SEE ALSO names the doc folder of the prefix it is installed
# into, known only at install time (`cmake --install build --prefix DIR`), so
# the build writes it with a placeholder and the install fills it in and
# compresses it (gzip -9n, as Debian's policy wants).
find_program(GEOFIG_HELP2MAN help2man)
if(GEOFIG_HELP2MAN)
  set(man ${PROJECT_BINARY_DIR}/man/geofig.1.in)
  add_custom_command(OUTPUT ${man}
    COMMAND ${CMAKE_COMMAND} -DGEOFIG=$<TARGET_FILE:geofig> -DHELP2MAN=${GEOFIG_HELP2MAN} -DOUT=${man}
            -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
    DEPENDS geofig ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
    COMMENT "Man page from geofig --help (help2man)")
  add_custom_target(geofig_man ALL DEPENDS ${man})
  set(installed_man ${PROJECT_BINARY_DIR}/man/install/geofig.1)
  install(CODE "set(GEOFIG_MAN_IN [[${man}]])\nset(GEOFIG_MAN_OUT [[${installed_man}]])\nset(GEOFIG_DOCDIR [[${CMAKE_INSTALL_DOCDIR}]])")
  install(SCRIPT ${PROJECT_SOURCE_DIR}/cmake/install_man_page.cmake)
  install(FILES ${installed_man}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man page (scripts/setup.sh test installs it)")
endif()

include(${PROJECT_SOURCE_DIR}/cmake/debian_package.cmake)
