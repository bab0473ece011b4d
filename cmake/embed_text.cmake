# Embeds a text data file into a C++ source as a std::string_view constant, so that the numerical core parses
# its tables from memory and never reads a file at run time.
# Run as: cmake -DINPUT=<file> -DOUTPUT=<.cpp> -DSYMBOL=<qualified name, e.g. dragfleet::astro::data::kTab52a>
#            -P embed_text.cmake
# The symbol must be declared `extern const std::string_view` in a header of the consuming library.
foreach(var INPUT OUTPUT SYMBOL)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "embed_text.cmake: -D${var}=... is required")
  endif()
endforeach()
file(READ "${INPUT}" content)
string(FIND "${content}" ")dfembed\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )dfembed\"")
endif()
string(REGEX MATCH "^(.*)::([A-Za-z0-9_]+)$" _ "${SYMBOL}")
set(ns "${CMAKE_MATCH_1}")
set(name "${CMAKE_MATCH_2}")
get_filename_component(input_name "${INPUT}" NAME)
file(WRITE "${OUTPUT}" "// Generated from ${input_name} by cmake/embed_text.cmake; do not edit.\n#include <string_view>\n\nnamespace ${ns} {\nextern const std::string_view ${name};\nconst std::string_view ${name} = R\"dfembed(${content})dfembed\";\n}  // namespace ${ns}\n")
