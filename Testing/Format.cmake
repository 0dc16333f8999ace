# SliceCast.Format: every C++ file of the repository is as clang-format 14 (Debian 12's)
# formats it with the repository's .clang-format (VTK's style, 100 columns). A failure names
# the files; `clang-format-14 -i FILE...` formats them.
#
#   cmake -DSOURCE_DIR=repo -DCLANG_FORMAT=clang-format-14 -P Format.cmake
if (NOT CLANG_FORMAT)
  message(FATAL_ERROR "clang-format-14 not found (scripts/setup.sh installs Debian's clang-format-14)")
endif ()
# The tracked files where this is a git checkout; else every source under the tree's folders.
execute_process(COMMAND git ls-files -- "*.h" "*.cpp" "*.cxx" WORKING_DIRECTORY "${SOURCE_DIR}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE listed ERROR_QUIET)
if (rc EQUAL 0 AND listed)
  string(REGEX REPLACE "\n$" "" listed "${listed}")
  string(REPLACE "\n" ";" files "${listed}")
else ()
  file(GLOB_RECURSE files RELATIVE "${SOURCE_DIR}"
    "${SOURCE_DIR}/Module/*" "${SOURCE_DIR}/Rendering/*" "${SOURCE_DIR}/Examples/*" "${SOURCE_DIR}/Testing/*"
    "${SOURCE_DIR}/Plugins/*")
  list(FILTER files INCLUDE REGEX "\\.(h|cpp|cxx)$")
endif ()
set(unformatted "")
foreach (file IN LISTS files)
  execute_process(COMMAND "${CLANG_FORMAT}" --dry-run --Werror "${file}" WORKING_DIRECTORY "${SOURCE_DIR}"
    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if (NOT rc EQUAL 0)
    list(APPEND unformatted "${file}")
  endif ()
endforeach ()
list(LENGTH files count)
if (unformatted)
  list(LENGTH unformatted bad)
  string(REPLACE ";" " " unformatted "${unformatted}")
  message(FATAL_ERROR "${bad} of ${count} files are not formatted: ${unformatted}")
endif ()
message(STATUS "${count} files, all formatted")
