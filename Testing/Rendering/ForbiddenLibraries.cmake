# Fails when any of FILES (comma-separated programs and libraries) needs a library whose
# file name matches FORBIDDEN (a regular expression over "libNAME.so..." names), directly or
# through another library: ldd lists the whole closure. WHAT names them in the messages.
#
#   cmake -DFILES=a,b,c -DFORBIDDEN=regex -DWHAT="X libraries" -P ForbiddenLibraries.cmake
#
# SliceCast.Headless.NoXLibraries: no program or library of the OSMesa build needs X.
# SliceCast.ModuleNeedsNoGL: the module's library needs no OpenGL, window system or VTK
# OpenGL module (the program brings the display helper's implementation).
string(REPLACE "," ";" files "${FILES}")
set(bad "")
list(LENGTH files count)
foreach (file IN LISTS files)
  execute_process(COMMAND ldd ${file} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "ldd ${file} failed (${rc}): ${err}")
  endif ()
  string(REGEX MATCHALL "lib(${FORBIDDEN})\\.so[.0-9]*" found "${out}")
  string(REGEX MATCHALL "=> [^ ]+" all "${out}")
  list(LENGTH all needed)
  if (found)
    list(REMOVE_DUPLICATES found)
    string(REPLACE ";" " " found "${found}")
    message(STATUS "${file}: ${needed} libraries, ${WHAT} among them: ${found}")
    list(APPEND bad ${file})
  else ()
    message(STATUS "${file}: ${needed} libraries, no ${WHAT}")
  endif ()
endforeach ()
if (bad)
  message(FATAL_ERROR "these need ${WHAT}: ${bad}")
endif ()
message(STATUS "${count} files checked, none needs ${WHAT}")
