# Fails when the module's library (LIBRARY) needs OpenGL, a window system or VTK's OpenGL
# modules, directly or through another library (ldd lists the whole closure). The display
# helper's OpenGL implementation is the program's to bring (VTK::RenderingVolumeOpenGL2, as
# for vtkFixedPointVolumeRayCastMapper), so that RenderImage on a server loads no graphics.
#
#   cmake -DLIBRARY=path -P ModuleNeedsNoGL.cmake
execute_process(COMMAND ldd ${LIBRARY} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "ldd ${LIBRARY} failed (${rc}): ${err}")
endif ()
string(REGEX MATCHALL "lib(GL[A-Za-z_]*|EGL|OSMesa|X11|xcb|vtk[A-Za-z]*OpenGL2[-0-9.]*)\\.so[.0-9]*" graphics "${out}")
string(REGEX MATCHALL "=> [^ ]+" all "${out}")
list(LENGTH all needed)
if (graphics)
  list(REMOVE_DUPLICATES graphics)
  string(REPLACE ";" " " graphics "${graphics}")
  message(FATAL_ERROR "${LIBRARY} needs graphics libraries: ${graphics}")
endif ()
message(STATUS "${LIBRARY}: ${needed} libraries, no OpenGL, window system or VTK OpenGL module among them")
