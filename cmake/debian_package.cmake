# The Debian package, `cpack -G DEB` in the build folder: CPack's own DEB
# generator packs what `cmake --install` puts under /usr; this file adds what
# Debian's policy asks of every package and lintian checks (no errors):
# usr/share/doc/geofig/copyright in the machine-readable format, a compressed
# changelog, a compressed man page (cmake/install.cmake), root-owned files.
#
# The contact is the package's Maintainer; lintian refuses a host that is not
# a domain (localhost), so the default is the reserved example.org: a
# distributor building the package sets their own.
set(GEOFIG_DEB_CONTACT "The geofig authors <geofig@example.org>" CACHE STRING
    "Maintainer of the .deb: Name <address>")

# copyright (DEP-5): the licence text is LICENSE's own, indented as a
# multi-line field wants (a blank line becomes " ."), so the two cannot differ.
file(READ ${PROJECT_SOURCE_DIR}/LICENSE license)
string(FIND "${license}" "Permission is hereby granted" start)
string(SUBSTRING "${license}" ${start} -1 license)
string(STRIP "${license}" license)
string(REPLACE "\n\n" "\n.\n" license "${license}")
string(REPLACE "\n" "\n " license "${license}")
file(WRITE ${PROJECT_BINARY_DIR}/package/copyright
"Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/
Upstream-Name: geofig
Upstream-Contact: ${GEOFIG_DEB_CONTACT}

Files: *
Copyright: 2026 The geofig authors
License: Expat

License: Expat
 ${license}
")
install(FILES ${PROJECT_BINARY_DIR}/package/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})

# changelog.gz: the version is the project's; a version without a Debian
# revision makes a native package, whose changelog lintian wants under that
# name (not changelog.Debian.gz). gzip -9n: no name or time stamp inside, so
# the same build gives the same bytes.
configure_file(${PROJECT_SOURCE_DIR}/packaging/changelog.in ${PROJECT_BINARY_DIR}/package/changelog @ONLY)
execute_process(COMMAND gzip -9n -c ${PROJECT_BINARY_DIR}/package/changelog
                OUTPUT_FILE ${PROJECT_BINARY_DIR}/package/changelog.gz RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gzip of the Debian changelog failed")
endif()
install(FILES ${PROJECT_BINARY_DIR}/package/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})

# dpkg-shlibdeps finds the libraries geofig links; the ones it opens at run
# time (OSMesa, EGL and Mesa's llvmpipe driver) and the fonts are named here.
# The rasterizers are recommended: `check` of a PDF or SVG figure runs them.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME geofig)
set(CPACK_PACKAGE_VENDOR "The geofig authors")
set(CPACK_PACKAGE_CONTACT "${GEOFIG_DEB_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "figures of robotics geometry, headless on a CPU, with golden-image tests")
set(CPACK_PACKAGE_DESCRIPTION
    "geofig draws the figures of robotics geometry - bases and dual bases, affine\n\
frames, rigid motions, screw axes, rotation representations - from YAML scenes\n\
into PNG, PDF and SVG files, on Mesa's CPU renderer, and checks them against\n\
golden images.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6, libegl1, libegl-mesa0, libgl1-mesa-dri, fonts-lmodern")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "poppler-utils, librsvg2-bin, ffmpeg")
include(CPack)
