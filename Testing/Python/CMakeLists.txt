# Python tests of the wrapped module, run with the Python that VTK is wrapped for and the
# build tree's package on PYTHONPATH. They open offscreen VTK windows: under Xvfb with
# Debian's VTK (scripts/test.sh), like the image tests.
# The package, and the examples, whose scene the tests share.
set(python_path "${CMAKE_BINARY_DIR}/${SLICECAST_PYTHON_DESTINATION}:${PROJECT_SOURCE_DIR}/Examples/Python")
set(python_environment "PYTHONPATH=${python_path}" "PYTHONDONTWRITEBYTECODE=1")
if (SLICECAST_PYTHON_PRELOAD)
  list(APPEND python_environment "LD_PRELOAD=${SLICECAST_PYTHON_PRELOAD}")
endif ()
function(slicecast_python_test name script)
  add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} ${script} ${ARGN})
  # No __pycache__ written into the source tree (the examples are on the path).
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${python_environment}" TIMEOUT 600)
endfunction()

slicecast_python_test(SliceCast.Python.Mapper ${CMAKE_CURRENT_SOURCE_DIR}/test_mapper.py
  ${SLICECAST_COLIN27})
slicecast_python_test(SliceCast.Python.SwapMapper ${CMAKE_CURRENT_SOURCE_DIR}/test_swap_mapper.py
  ${PROJECT_SOURCE_DIR}/Examples/Python/render_head.py ${CMAKE_CURRENT_BINARY_DIR}/Temporary)
# VTK's fixed-point grid, in its spirit: the same script with either mapper class.
slicecast_python_test(SliceCast.Python.FixedPointGrid ${CMAKE_CURRENT_SOURCE_DIR}/test_fixed_point_grid.py)
# The fixed-point mapper's public methods: each on SliceCast, or a documented internal.
slicecast_python_test(SliceCast.Python.FixedPointApi ${CMAKE_CURRENT_SOURCE_DIR}/test_fixed_point_api.py)
# The pixels drawn: those whose centre's ray meets the volume (VTK's minimum-intensity slab).
slicecast_python_test(SliceCast.Python.Footprint ${CMAKE_CURRENT_SOURCE_DIR}/test_footprint.py
  ${SLICECAST_COLIN27})
# The bad-input matrix: a row per bad or extreme input, each a VTK error or a correct image.
slicecast_python_test(SliceCast.Python.BadInputMatrix ${CMAKE_CURRENT_SOURCE_DIR}/test_bad_input_matrix.py)
# The interactive example in its smoke mode: a window, a drag sent through the interactor.
slicecast_python_test(SliceCast.Python.View ${PROJECT_SOURCE_DIR}/Examples/Python/view_head.py
  ${SLICECAST_COLIN27} --smoke --size 301)
set_tests_properties(SliceCast.Python.View PROPERTIES
  PASS_REGULAR_EXPRESSION "coarser while dragging, full resolution when still: yes")
# The offscreen example with no display at all (RenderImage), against its window image.
if (TARGET TestSliceCastComparePNG)
  add_test(NAME SliceCast.Python.RenderNoGL
    COMMAND ${CMAKE_COMMAND}
      "-DRENDER=${Python3_EXECUTABLE},${PROJECT_SOURCE_DIR}/Examples/Python/render_head.py,${SLICECAST_COLIN27},--size,241"
      -DCOMPARE=$<TARGET_FILE:TestSliceCastComparePNG> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/Temporary/python
      -P ${PROJECT_SOURCE_DIR}/Testing/Rendering/NoGLMatchesWindow.cmake)
  set_tests_properties(SliceCast.Python.RenderNoGL PROPERTIES ENVIRONMENT "${python_environment}")
endif ()
