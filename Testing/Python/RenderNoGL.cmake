# Examples/Python/render_head.py with --no-gl and DISPLAY unset (no window, no OpenGL), then
# in a window, and the two PNGs compared (the --no-gl one resampled as VTK's display helper
# resamples the window's), as SliceCast.Tool.NoGLMatchesWindow does for the tool.
#
#   cmake -DPYTHON=python3 -DSCRIPT=render_head.py -DDATA=volume -DCOMPARE=TestSliceCastComparePNG
#         -DOUT=dir -P RenderNoGL.cmake      (PYTHONPATH set by the test)
file(MAKE_DIRECTORY "${OUT}")
foreach (step IN ITEMS nogl window)
  set(command ${PYTHON} ${SCRIPT} ${DATA} --size 241 -o ${OUT}/python_${step}.png)
  if (step STREQUAL "nogl")
    set(command ${CMAKE_COMMAND} -E env --unset=DISPLAY ${command} --no-gl)
  endif ()
  execute_process(COMMAND ${command} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${step}: ${out}${err}")
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "render_head.py (${step}) failed: ${rc}")
  endif ()
endforeach ()
execute_process(COMMAND ${COMPARE} ${OUT}/python_nogl.png ${OUT}/python_window.png 50 --as-displayed
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "the --no-gl and window images differ")
endif ()
