# Writes the README that is installed (cmake/install.cmake): the repository's
# README without its "## Gallery" section, whose images are the test suite's
# goldens and are not installed, and with its links into docs/ made relative
# to the one doc folder where README and docs/*.md are installed side by side.
# cmake -DIN=README.md -DOUT=FILE -P installed_readme.cmake
file(READ "${IN}" text)
string(FIND "${text}" "\n## Gallery\n" gallery)
if(gallery LESS 0)
  message(FATAL_ERROR "${IN} has no '## Gallery' section")
endif()
string(SUBSTRING "${text}" 0 ${gallery} before)
string(SUBSTRING "${text}" ${gallery} -1 rest)
string(SUBSTRING "${rest}" 1 -1 rest)
string(FIND "${rest}" "\n## " next)
if(next LESS 0)
  set(after "")
else()
  string(SUBSTRING "${rest}" ${next} -1 after)
endif()
string(STRIP "${before}" before)
set(text "${before}\n\nThe gallery of the figures is in the README of the source repository.\n${after}")
string(REPLACE "](docs/" "](" text "${text}")
string(REPLACE "[docs/" "[" text "${text}")
file(WRITE "${OUT}" "${text}")
