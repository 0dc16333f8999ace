# The plugin's tests: render.py under pvbatch (mpiexec, 1 to 3 ranks) and as a pvserver's
# client, checked by check.py. They need a display (Debian's ParaView is built for X: ctest
# under xvfb-run, as scripts/test.sh runs it), mpiexec, ParaView's Python (the PYTHONPATH that
# scripts/paraview.sh prepares) and the slicecast tool of the main build, which converts the
# real heads to .vti for ParaView's reader.
find_program(SLICECAST_MPIEXEC mpiexec REQUIRED)
find_program(SLICECAST_PVBATCH pvbatch REQUIRED)
find_program(SLICECAST_PVSERVER pvserver REQUIRED)
set(SLICECAST_TOOL "" CACHE FILEPATH "The slicecast tool of the main build (converts the data)")
set(SLICECAST_PARAVIEW_PYTHONPATH "" CACHE PATH "Where ParaView's Python package lies")
set(SLICECAST_COLIN27 /usr/share/mricron/templates/ch2.nii.gz CACHE FILEPATH "Colin27 (mricron-data)")
set(SLICECAST_CRANIUM /usr/share/doc/invesalius-examples/examples/Cranium.inv3 CACHE FILEPATH
  "The InVesalius CT head (invesalius-examples)")
if (NOT EXISTS "${SLICECAST_TOOL}")
  message(FATAL_ERROR "SLICECAST_TOOL (${SLICECAST_TOOL}) is not the slicecast tool: build the main project first")
endif ()

set(work "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
set(plugin "$<TARGET_FILE:SliceCast>")
set(environment "PYTHONPATH=${SLICECAST_PARAVIEW_PYTHONPATH}" "OMPI_MCA_rmaps_base_oversubscribe=1")

# The heads as .vti, once, for the tests that read them.
add_test(NAME SliceCast.ParaView.Data
  COMMAND ${CMAKE_COMMAND} -E make_directory ${work})
add_test(NAME SliceCast.ParaView.Data.Colin27
  COMMAND ${SLICECAST_TOOL} convert ${SLICECAST_COLIN27} ${work}/colin27.vti)
add_test(NAME SliceCast.ParaView.Data.CTHead
  COMMAND ${SLICECAST_TOOL} convert ${SLICECAST_CRANIUM} ${work}/ct.vti)
set_tests_properties(SliceCast.ParaView.Data PROPERTIES FIXTURES_SETUP work)
set_tests_properties(SliceCast.ParaView.Data.Colin27 SliceCast.ParaView.Data.CTHead
  PROPERTIES FIXTURES_SETUP data FIXTURES_REQUIRED work)

function(paraview_test name)
  add_test(NAME SliceCast.ParaView.${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check.py ${ARGN}
      --plugin ${plugin} --work ${work}/${name})
  set_tests_properties(SliceCast.ParaView.${name} PROPERTIES
    ENVIRONMENT "${environment}"
    FIXTURES_REQUIRED "work;data"
    # pvbatch under mpiexec: one test at a time on a small machine.
    RUN_SERIAL ON
    TIMEOUT 900)
endfunction()

# 1, 2 and 3 ranks agree to 50 dB, each rank drawing only its piece.
paraview_test(Colin27 agree --data ${work}/colin27.vti --scene mri)
paraview_test(CTHead agree --data ${work}/ct.vti --scene ct)
paraview_test(Colin27Shaded agree --data ${work}/colin27.vti --scene mri --shade)
paraview_test(CTHeadCropped agree --data ${work}/ct.vti --scene ct --crop)
# The pieces composited in visibility order, from both sides.
paraview_test(VisibilityOrder order)
# pvserver -n 2 with a Python client, against pvbatch -n 2.
paraview_test(Server server --data ${work}/colin27.vti --scene mri)
# The paraview application loads the plugin.
paraview_test(Application gui)
