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
              ${PROJECT_SOURCE_DIR}/cmake/GeofigGolden.cmake
        DESTINATION ${GEOFIG_CMAKE_DIR})

# Bash completion: commands and options read from geofig's own --help, so it
# never falls behind the parser.
install(FILES ${PROJECT_SOURCE_DIR}/packaging/geofig.bash-completion
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME geofig)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/scene-language.md ${PROJECT_SOURCE_DIR}/docs/limits.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The man page, made from the help of geofig and of each command by help2man
# (scripts/setup.sh installs it); without help2man the build says so and goes on.
find_program(GEOFIG_HELP2MAN help2man)
if(GEOFIG_HELP2MAN)
  set(man ${PROJECT_BINARY_DIR}/man/geofig.1)
  add_custom_command(OUTPUT ${man}
    COMMAND ${CMAKE_COMMAND} -DGEOFIG=$<TARGET_FILE:geofig> -DHELP2MAN=${GEOFIG_HELP2MAN} -DOUT=${man}
            -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
    DEPENDS geofig ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
    COMMENT "Man page from geofig --help (help2man)")
  add_custom_target(geofig_man ALL DEPENDS ${man})
  install(FILES ${man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man page (scripts/setup.sh installs it)")
endif()

# The Debian package. dpkg-shlibdeps finds the libraries geofig links; the ones
# it opens at run time (OSMesa, EGL and Mesa's llvmpipe driver) and the fonts
# are named here.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME geofig)
set(CPACK_PACKAGE_VENDOR "geofig")
set(CPACK_PACKAGE_CONTACT "geofig maintainers <geofig@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "figures of robotics geometry, headless on a CPU, with golden-image tests")
set(CPACK_PACKAGE_DESCRIPTION
    "geofig draws the figures of robotics geometry - bases and dual bases, affine frames, rigid motions, screw axes, rotation representations - from YAML scenes into PNG files, on Mesa's CPU renderer, and checks them against golden images.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6, libegl1, libegl-mesa0, libgl1-mesa-dri, fonts-lmodern")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg")
include(CPack)
