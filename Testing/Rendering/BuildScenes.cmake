# The scenes that Debian's VTK (X, under Xvfb) and the OSMesa VTK (no X) must render alike.
# Renders each with the slicecast tool into OUT/NAME.png; where REFERENCE names the folder
# of the other build's images, compares each with its namesake there: PSNR >= FLOOR dB.
#
#   cmake -DTOOL=slicecast -DCOLIN27=... -DCRANIUM=... -DOUT=dir
#         [-DREFERENCE=dir -DCOMPARE=TestSliceCastComparePNG -DFLOOR=45] -P BuildScenes.cmake
#
# Scenes: each mapper, composite, shaded and maximum intensity, both projections, and the
# GL-free path. Options are comma-separated.
set(scenes
  "colin27-window|${COLIN27}|--preset,mri-skin"
  "colin27-parallel|${COLIN27}|--preset,mri-skin,--parallel,--azimuth,30,--elevation,15"
  "cranium-shaded|${CRANIUM}|--preset,ct-skin,--shade,--azimuth,40"
  "cranium-maximum|${CRANIUM}|--preset,ct-bone,--blend,maximum,--azimuth,-60"
  "cranium-fixedpoint|${CRANIUM}|--preset,ct-bone,--mapper,fixedpoint,--azimuth,120"
  "colin27-nogl|${COLIN27}|--preset,mri-skin,--no-gl,--azimuth,200,--elevation,60")
file(MAKE_DIRECTORY "${OUT}")
set(failed "")
foreach (scene IN LISTS scenes)
  string(REPLACE "|" ";" fields "${scene}")
  list(GET fields 0 name)
  list(GET fields 1 data)
  list(SUBLIST fields 2 -1 options)
  string(REPLACE "," ";" options "${options}")
  execute_process(COMMAND ${TOOL} render ${data} ${options} --size 256x240 -o ${OUT}/${name}.png
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: slicecast render failed (${rc}):\n${out}${err}")
  endif ()
  if (DEFINED REFERENCE)
    if (NOT EXISTS "${REFERENCE}/${name}.png")
      message(FATAL_ERROR "${REFERENCE}/${name}.png is missing: run the other build's "
        "SliceCast.Tool.BuildScenes test first (scripts/test.sh does)")
    endif ()
    execute_process(COMMAND ${COMPARE} ${OUT}/${name}.png ${REFERENCE}/${name}.png ${FLOOR}
      RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    message(STATUS "${name}: ${out}${err}")
    if (NOT rc EQUAL 0)
      list(APPEND failed ${name})
    endif ()
  else ()
    message(STATUS "${name}: ${OUT}/${name}.png")
  endif ()
endforeach ()
if (failed)
  message(FATAL_ERROR "the two builds' images differ: ${failed}")
endif ()
