# Writes geofig.1 with help2man: the top-level help, then a section per
# command from `geofig COMMAND --help`. Run by cmake/install.cmake.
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
string(APPEND include_text "[SEE ALSO]\nThe scene language and the limits: /usr/share/doc/geofig/scene-language.md, limits.md.\n")
get_filename_component(dir ${OUT} DIRECTORY)
file(MAKE_DIRECTORY ${dir})
file(WRITE ${dir}/commands.h2m "${include_text}")
execute_process(COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section 1
                        --name "figures of robotics geometry, headless, with golden-image tests"
                        --include ${dir}/commands.h2m --output ${OUT} ${GEOFIG}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed")
endif()
