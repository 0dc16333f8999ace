# `slicecast render --no-gl` with DISPLAY unset, then the window path, then the two PNGs
# compared (the --no-gl one resampled as VTK's display helper resamples the window's).
foreach (step IN ITEMS nogl window)
  if (step STREQUAL "nogl")
    set(command ${CMAKE_COMMAND} -E env --unset=DISPLAY ${TOOL} render ${DATA} --no-gl)
  else ()
    set(command ${TOOL} render ${DATA})
  endif ()
  execute_process(COMMAND ${command} --preset ct-skin --size 241x199 --azimuth 40 --elevation 15
      -o ${OUT}/tool_${step}.png
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${step}: ${out}${err}")
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "slicecast render (${step}) failed: ${rc}")
  endif ()
endforeach ()
execute_process(COMMAND ${COMPARE} ${OUT}/tool_nogl.png ${OUT}/tool_window.png 50 --as-displayed
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "the --no-gl and window images differ")
endif ()
