# Run by `cmake --install` (cmake/install.cmake sets GEOFIG_MAN_IN, the page
# help2man wrote with %GEOFIG_DOCDIR% for its doc folder, GEOFIG_MAN_OUT and
# GEOFIG_DOCDIR): names the doc folder of the prefix being installed into, and
# compresses the page with gzip -9n (no name or time stamp: the same bytes
# every time), as Debian's policy wants of every man page.
set(docdir "${GEOFIG_DOCDIR}")
if(NOT IS_ABSOLUTE "${docdir}")
  set(docdir "${CMAKE_INSTALL_PREFIX}/${docdir}")
endif()
file(READ "${GEOFIG_MAN_IN}" page)
string(REPLACE "%GEOFIG_DOCDIR%" "${docdir}" page "${page}")
file(WRITE "${GEOFIG_MAN_OUT}" "${page}")
execute_process(COMMAND gzip -9nf "${GEOFIG_MAN_OUT}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gzip of the man page failed")
endif()
