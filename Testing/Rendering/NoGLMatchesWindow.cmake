# A render command run twice: with --no-gl and DISPLAY unset (no window, no OpenGL), then
# through a VTK window; the two PNGs must agree to 60 dB (the mapper draws the image texel on
# pixel in the window).
# For the slicecast tool (SliceCast.Tool.NoGLMatchesWindow) and the Python example
# (SliceCast.Python.RenderNoGL).
#
#   cmake "-DRENDER=program,arg,..." -DOUT=dir/prefix -DCOMPARE=TestSliceCastComparePNG
#         -P NoGLMatchesWindow.cmake
# RENDER is the command, comma-separated, without -o and --no-gl.
string(REPLACE "," ";" render "${RENDER}")
get_filename_component(folder "${OUT}" DIRECTORY)
file(MAKE_DIRECTORY "${folder}")
foreach (step IN ITEMS nogl window)
  set(command ${render} -o ${OUT}_${step}.png)
  if (step STREQUAL "nogl")
    set(command ${CMAKE_COMMAND} -E env --unset=DISPLAY ${command} --no-gl)
  endif ()
  execute_process(COMMAND ${command} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${step}: ${out}${err}")
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "the ${step} render failed: ${rc}")
  endif ()
endforeach ()
execute_process(COMMAND ${COMPARE} ${OUT}_nogl.png ${OUT}_window.png 60
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "the --no-gl and window images differ")
endif ()
