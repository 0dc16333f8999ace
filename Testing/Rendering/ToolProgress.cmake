# The tool's progress bar: drawn on a terminal (the tool run under script(1), which gives
# it a pseudo-terminal), absent when its output is piped, with the same ordinary lines
# either way.
#
#   cmake -DTOOL=slicecast -DDATA=volume -DOUT=dir -P ToolProgress.cmake
set(arguments render ${DATA} --no-gl --frames 4 --size 64 -o ${OUT}/progress.png)
string(REPLACE ";" " " command "${TOOL};${arguments}")
execute_process(COMMAND script -qfec "${command}" /dev/null
  RESULT_VARIABLE rc OUTPUT_VARIABLE terminal ERROR_VARIABLE err)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "on a terminal: the tool failed (${rc}): ${terminal}${err}")
endif ()
execute_process(COMMAND ${TOOL} ${arguments} RESULT_VARIABLE rc OUTPUT_VARIABLE piped ERROR_VARIABLE piped_err)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "piped: the tool failed (${rc}): ${piped}${piped_err}")
endif ()

set(bar "rendering \\[[#.]+\\] +[0-9]+% frame [1-4]/4")
string(REGEX MATCHALL "${bar}" drawn "${terminal}")
list(LENGTH drawn count)
message(STATUS "on a terminal: ${count} bars drawn, e.g. '${drawn}'")
if (count LESS 4)
  message(FATAL_ERROR "on a terminal: expected a bar for each of the 4 frames, got ${count}")
endif ()
if ("${piped}${piped_err}" MATCHES "\\[[#.]+\\]" OR "${piped}${piped_err}" MATCHES "\r")
  message(FATAL_ERROR "piped: a progress bar was drawn:\n${piped}${piped_err}")
endif ()
# The same ordinary lines, but for the times: the terminal's with the bars taken out.
string(ASCII 27 escape)
foreach (output IN ITEMS terminal piped)
  # Brackets out first: CMake's lists do not split inside [ ].
  string(REPLACE "[" "<" text "${${output}}")
  string(REPLACE "]" ">" text "${text}")
  string(REGEX REPLACE "\r?\n" ";" lines "${text}")
  set(kept "")
  foreach (line IN LISTS lines)
    string(REGEX REPLACE ".*\r" "" line "${line}") # what a bar's line ends as
    string(REPLACE "${escape}<K" "" line "${line}")
    string(REGEX REPLACE "[0-9]+[.][0-9]+ ms" "T ms" line "${line}")
    if (NOT line STREQUAL "")
      list(APPEND kept "${line}")
    endif ()
  endforeach ()
  set(${output}_lines "${kept}")
endforeach ()
if (NOT terminal_lines STREQUAL piped_lines)
  message(FATAL_ERROR "the ordinary lines differ:\nterminal: ${terminal_lines}\npiped: ${piped_lines}")
endif ()
list(LENGTH piped_lines count)
message(STATUS "piped: no bar; the same ${count} ordinary lines either way")
