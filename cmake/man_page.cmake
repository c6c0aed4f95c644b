# Writes geofig.1 with help2man: the top-level help, then a section per
# command from `geofig COMMAND --help`. Run by cmake/install.cmake; OUT keeps
# %GEOFIG_DOCDIR% for the install to fill in.
execute_process(COMMAND ${GEOFIG} --help OUTPUT_VARIABLE top RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "geofig --help failed")
endif()
string(REGEX MATCHALL "\n  ([a-z]+) " lines "${top}")
set(include_text "[COMMANDS]\n")
foreach(line IN LISTS lines)
  string(STRIP "${line}" command)
  execute_process(COMMAND ${GEOFIG} ${command} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    string(REPLACE "\\" "\\\\" help "${help}")
    string(APPEND include_text ".SS geofig ${command}\n.nf\n${help}.fi\n")
  endif()
endforeach()
# The doc folder is the install's (cmake/install_man_page.cmake fills it in).
string(APPEND include_text "[SEE ALSO]\nThe README, the scene language and the limits, in %GEOFIG_DOCDIR%: README.md, scene-language.md, limits.md.\n")
get_filename_component(dir ${OUT} DIRECTORY)
file(MAKE_DIRECTORY ${dir})
file(WRITE ${dir}/commands.h2m "${include_text}")
# --locale: the help is UTF-8 ("…", "×"); in help2man's default C locale
# each byte of such a character became a "?".
execute_process(COMMAND ${HELP2MAN} --no-info --no-discard-stderr --locale=C.UTF-8 --section 1
                        --name "figures of robotics geometry, headless, with golden-image tests"
                        --include ${dir}/commands.h2m --output ${OUT} ${GEOFIG}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed")
endif()
# Non-ASCII characters become groff's named glyphs, which every output device
# has: a UTF-8 terminal shows the glyph, `man` in the C locale a stand-in
# ("..." for "…"), where the raw character would vanish there.
file(READ ${OUT} page)
foreach(pair "…|..." "×|\\(mu" "—|\\(em" "–|\\(en" "′|\\(fm" "″|\\(sd" "→|\\(->" "←|\\(<-" "≤|\\(<=" "≥|\\(>=" "°|\\(de")
  string(REPLACE "|" ";" pair "${pair}")
  list(GET pair 0 from)
  list(GET pair 1 to)
  string(REPLACE "${from}" "${to}" page "${page}")
endforeach()
file(WRITE ${OUT} "${page}")
