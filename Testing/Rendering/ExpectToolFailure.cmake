# Runs the tool with ARGS (comma-separated) and requires exit code RC and TEXT in its output
# (a failure's, or with RC 0 a success's).
string(REPLACE "," ";" arguments "${ARGS}")
execute_process(COMMAND ${TOOL} ${arguments} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "exit ${rc}: ${out}${err}")
if (NOT rc STREQUAL "${RC}")
  message(FATAL_ERROR "expected exit code ${RC}, got ${rc}")
endif ()
string(FIND "${out}${err}" "${TEXT}" at)
if (at EQUAL -1)
  message(FATAL_ERROR "expected the message '${TEXT}'")
endif ()
