# Embeds a text file as a C++ string constant at build time.
# cmake -DIN=file -DOUT=file.cpp -DNAMESPACE=ns -DSYMBOL=name -DHEADER=header.h -P embed_text.cmake
file(READ "${IN}" body)
file(WRITE "${OUT}.tmp" "// Generated from ${IN} by cmake/embed_text.cmake. Do not edit.\n#include \"${HEADER}\"\n\nnamespace ${NAMESPACE} {\nconst char* const ${SYMBOL} = R\"EMBED(${body})EMBED\";\n}\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
