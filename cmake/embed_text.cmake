# Writes a C++ source file that holds the text of INPUT as `const char* const <SYMBOL>` in
# namespace NAMESPACE (run with cmake -P at build time).
file(READ "${INPUT}" content)
set(delimiter "SLOPENAV_EMBED")
string(FIND "${content}" ")${delimiter}\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter ${delimiter}")
endif()
file(WRITE "${OUTPUT}" "// Generated from ${INPUT}; do not edit.\nnamespace ${NAMESPACE} {\nextern const char* const ${SYMBOL};\nconst char* const ${SYMBOL} = R\"${delimiter}(${content})${delimiter}\";\n}\n")
