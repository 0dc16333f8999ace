# VTK image tests. They open VTK windows: run ctest under Xvfb (scripts/test.sh does).
set(SLICECAST_COLIN27 "/usr/share/mricron/templates/ch2.nii.gz" CACHE FILEPATH
  "Colin27 T1 MRI head (Debian mricron-data)")
set(SLICECAST_CRANIUM "/usr/share/doc/invesalius-examples/examples/Cranium.inv3" CACHE FILEPATH
  "InVesalius CT head (Debian invesalius-examples)")

add_library(SliceCastImageComparison STATIC ImageComparison.cxx MapperComparison.cxx)
target_include_directories(SliceCastImageComparison PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(SliceCastImageComparison PUBLIC VTK::CommonDataModel PRIVATE SliceCastImage SliceCastScene SliceCastIO)

function(slicecast_image_test name)
  add_executable(${name} ${name}.cxx)
  set_property(GLOBAL APPEND PROPERTY slicecast_image_tests ${name})
  target_link_libraries(${name} PRIVATE SliceCastScene SliceCastIO SliceCastImageComparison
    VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingSliceCastOpenGL2 VTK::TestingRendering VTK::IOImage)
  vtk_module_autoinit(TARGETS ${name} MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingSliceCastOpenGL2)
endfunction()

slicecast_image_test(TestSliceCastMatchesFixedPoint)
slicecast_image_test(TestSliceCastBadInput)
slicecast_image_test(TestSliceCastOutOfMemory)
slicecast_image_test(TestSliceCastSoak)
slicecast_image_test(TestSliceCastBaseline)
slicecast_image_test(TestSliceCastNoGLMatchesWindow)
slicecast_image_test(TestSliceCastGeometry)
slicecast_image_test(TestSliceCastClipping)
slicecast_image_test(TestSliceCastCropping)
slicecast_image_test(TestSliceCastIntermix)
slicecast_image_test(TestSliceCastSettings)
slicecast_image_test(TestSliceCastLevelOfDetail)
slicecast_image_test(TestSliceCastInteractiveSampleDistance)
slicecast_image_test(TestSliceCastFinalColorWindowLevel)
slicecast_image_test(TestSliceCastRenderEvents)
slicecast_image_test(TestSliceCastDirection)
slicecast_image_test(TestSliceCastCellScalars)
slicecast_image_test(TestSliceCastShading)
slicecast_image_test(TestSliceCastComponents)
slicecast_image_test(TestSliceCastBlendModes)
slicecast_image_test(TestSliceCastGradientOpacity)
target_link_libraries(TestSliceCastIntermix PRIVATE VTK::FiltersSources)
slicecast_image_test(TestSliceCastScalarTypes)
target_link_libraries(TestSliceCastScalarTypes PRIVATE VTK::ImagingCore)
slicecast_image_test(TestSliceCastCaching)
slicecast_image_test(TestSliceCastThreads)
slicecast_image_test(TestSliceCastNewWindow)
slicecast_image_test(TestFixedPointRayImage)
target_link_libraries(TestFixedPointRayImage PRIVATE SliceCastImage)
target_link_libraries(TestSliceCastNoGLMatchesWindow PRIVATE VTK::RenderingSliceCast)
if (VTK_OPENGL_HAS_OSMESA)
  slicecast_image_test(TestSliceCastHeadless)
endif ()

# Views: azimuth,elevation,p|o. 44/46 degrees of azimuth straddle the change of principal
# axis between x and y, 44/46 of elevation the change between y and z; both projections.
set(views 0,0,p 30,15,o 44,0,p 46,0,p 44,0,o 46,0,o 0,44,p 0,46,o 120,-30,p 200,60,o)
set(cases
  "Colin27.Linear.512|${SLICECAST_COLIN27}|mri-skin|512|512|linear|35"
  "Colin27.Linear.301x300|${SLICECAST_COLIN27}|mri-skin|301|300|linear|35"
  "Colin27.Nearest.512|${SLICECAST_COLIN27}|mri-skin|512|512|nearest|30"
  "Colin27.Nearest.301x300|${SLICECAST_COLIN27}|mri-skin|301|300|nearest|30"
  "CTSkin.Linear.512|${SLICECAST_CRANIUM}|ct-skin|512|512|linear|35"
  "CTSkin.Linear.301x300|${SLICECAST_CRANIUM}|ct-skin|301|300|linear|35"
  "CTBone.Linear.512|${SLICECAST_CRANIUM}|ct-bone|512|512|linear|35"
  "CTBone.Nearest.301x300|${SLICECAST_CRANIUM}|ct-bone|301|300|nearest|30"
  "Colin27.Linear.MidSlices.512|${SLICECAST_COLIN27}|mri-skin|512|512|linear|35|--mid-slices"
  "CTSkin.Linear.MidSlices.301x300|${SLICECAST_CRANIUM}|ct-skin|301|300|linear|35|--mid-slices")
foreach (case IN LISTS cases)
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 label)
  list(GET fields 1 data)
  list(GET fields 2 preset)
  list(GET fields 3 width)
  list(GET fields 4 height)
  list(GET fields 5 interpolation)
  list(GET fields 6 floor)
  set(options "")
  list(LENGTH fields count)
  if (count GREATER 7)
    list(SUBLIST fields 7 -1 options)
  endif ()
  add_test(NAME SliceCast.MatchesFixedPoint.${label}
    COMMAND TestSliceCastMatchesFixedPoint ${data} ${preset} ${width} ${height} ${interpolation}
      ${floor} ${views} ${options})
endforeach ()

add_test(NAME SliceCast.BadInput COMMAND TestSliceCastBadInput ${SLICECAST_COLIN27})
add_test(NAME SliceCast.OutOfMemory COMMAND TestSliceCastOutOfMemory)
# 600 frames with edits; the issue's 2000 with TestSliceCastSoak 2000 by hand.
add_test(NAME SliceCast.Soak COMMAND TestSliceCastSoak 600)
add_test(NAME SliceCast.Geometry COMMAND TestSliceCastGeometry ${SLICECAST_COLIN27})
add_test(NAME SliceCast.Clipping COMMAND TestSliceCastClipping ${SLICECAST_COLIN27})
add_test(NAME SliceCast.Cropping COMMAND TestSliceCastCropping ${SLICECAST_COLIN27})
add_test(NAME SliceCast.Intermix COMMAND TestSliceCastIntermix ${SLICECAST_COLIN27})
add_test(NAME SliceCast.Settings COMMAND TestSliceCastSettings)
add_test(NAME SliceCast.LevelOfDetail COMMAND TestSliceCastLevelOfDetail ${SLICECAST_COLIN27})
add_test(NAME SliceCast.InteractiveSampleDistance COMMAND TestSliceCastInteractiveSampleDistance ${SLICECAST_COLIN27})
add_test(NAME SliceCast.FinalColorWindowLevel COMMAND TestSliceCastFinalColorWindowLevel ${SLICECAST_COLIN27})
add_test(NAME SliceCast.RenderEvents COMMAND TestSliceCastRenderEvents ${SLICECAST_COLIN27})
add_test(NAME SliceCast.Direction COMMAND TestSliceCastDirection ${SLICECAST_COLIN27})
add_test(NAME SliceCast.CellScalars COMMAND TestSliceCastCellScalars ${SLICECAST_COLIN27})
add_test(NAME SliceCast.Shading COMMAND TestSliceCastShading ${SLICECAST_COLIN27})
add_test(NAME SliceCast.Components COMMAND TestSliceCastComponents ${SLICECAST_COLIN27})
add_test(NAME SliceCast.BlendModes COMMAND TestSliceCastBlendModes ${SLICECAST_COLIN27})
add_test(NAME SliceCast.GradientOpacity COMMAND TestSliceCastGradientOpacity ${SLICECAST_COLIN27})
add_test(NAME SliceCast.ScalarTypes COMMAND TestSliceCastScalarTypes ${SLICECAST_COLIN27})
add_test(NAME SliceCast.Caching COMMAND TestSliceCastCaching ${SLICECAST_COLIN27})
add_test(NAME SliceCast.Threads COMMAND TestSliceCastThreads ${SLICECAST_COLIN27})
add_test(NAME SliceCast.NewWindow COMMAND TestSliceCastNewWindow ${SLICECAST_COLIN27})
add_test(NAME SliceCast.FixedPointRayImage COMMAND TestFixedPointRayImage ${SLICECAST_COLIN27})

set(baselines "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
foreach (view IN ITEMS colin27-front colin27-oblique-parallel cranium-bone-side)
  add_test(NAME SliceCast.Baseline.${view}
    COMMAND TestSliceCastBaseline ${view} ${SLICECAST_COLIN27} ${SLICECAST_CRANIUM}
      -V "${baselines}/TestSliceCastBaseline_${view}.png" -T "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
endforeach ()

add_test(NAME SliceCast.NoGLMatchesWindow COMMAND TestSliceCastNoGLMatchesWindow ${SLICECAST_COLIN27})
# The module's library loads no graphics (vtk.module: OpenGL in TEST_DEPENDS only).
add_test(NAME SliceCast.ModuleNeedsNoGL
  COMMAND ${CMAKE_COMMAND} -DFILES=$<TARGET_FILE:VTK::RenderingSliceCast>
    "-DFORBIDDEN=GL[A-Za-z_]*|EGL|OSMesa|X11|xcb|vtk[A-Za-z]*OpenGL2[-0-9.]*"
    "-DWHAT=OpenGL, window system or VTK OpenGL module"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/ForbiddenLibraries.cmake)

# Against a VTK for OSMesa: rendering with no display and no X library loaded, and no
# program or library of ours that needs one (the tool's too, with SLICECAST_BUILD_EXAMPLES).
if (VTK_OPENGL_HAS_OSMESA)
  add_test(NAME SliceCast.Headless.Render COMMAND TestSliceCastHeadless ${SLICECAST_COLIN27})
  get_property(image_tests GLOBAL PROPERTY slicecast_image_tests)
  set(checked "$<TARGET_FILE:VTK::RenderingSliceCast>")
  foreach (target IN LISTS image_tests ITEMS slicecast slicecast-view)
    if (TARGET ${target})
      string(APPEND checked ",$<TARGET_FILE:${target}>")
    endif ()
  endforeach ()
  add_test(NAME SliceCast.Headless.NoXLibraries
    COMMAND ${CMAKE_COMMAND} "-DFILES=${checked}"
      "-DFORBIDDEN=X[A-Za-z0-9]*|xcb[A-Za-z0-9-]*|GLX[A-Za-z_]*|X11-xcb" "-DWHAT=X library"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/ForbiddenLibraries.cmake)
endif ()

# The interactive example's smoke mode: interactive frames at an update rate no frame can
# meet lower the resolution smoothly; the still frame is back at full quality.
if (TARGET slicecast-view)
  add_test(NAME SliceCast.View.Smoke
    COMMAND slicecast-view ${SLICECAST_COLIN27} --frames 8 --rate 10000 --size 301x300)
  set_tests_properties(SliceCast.View.Smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "interactive frames from 1[.]00 to 4[.]00, smoothly; still frame at full quality: yes")
  # Its window driven through the interactor: a drag and the keys, each checked.
  add_test(NAME SliceCast.View.Script
    COMMAND slicecast-view ${SLICECAST_COLIN27} --script --size 301x300)
  set_tests_properties(SliceCast.View.Script PROPERTIES
    PASS_REGULAR_EXPRESSION "scripted interaction: [0-9]+ frames rendered, all checks passed"
    FAIL_REGULAR_EXPRESSION "FAIL")
endif ()

# The command-line tool (built with SLICECAST_BUILD_EXAMPLES).
if (TARGET slicecast)
  # The command-line tool: --no-gl with no display at all, the window path, the same image.
  add_executable(TestSliceCastComparePNG TestSliceCastComparePNG.cxx)
  target_link_libraries(TestSliceCastComparePNG PRIVATE SliceCastImageComparison)
  add_test(NAME SliceCast.Tool.NoGLMatchesWindow
    COMMAND ${CMAKE_COMMAND}
      "-DRENDER=$<TARGET_FILE:slicecast>,render,${SLICECAST_CRANIUM},--preset,ct-skin,--size,241x199,--azimuth,40,--elevation,15"
      -DCOMPARE=$<TARGET_FILE:TestSliceCastComparePNG> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/Temporary/tool
      -P ${CMAKE_CURRENT_SOURCE_DIR}/NoGLMatchesWindow.cmake)
  # Bad command lines: the exit code and the message, not a crash.
  foreach (case IN ITEMS
      "Usage|2|no input given|render"
      "BadSize|2|bad size|render;x.nii;--size;0x5"
      "NoGLFixedPoint|2|slicecast mapper only|render;x.nii;--no-gl;--mapper;fixedpoint"
      "MidSlicesFixedPoint|2|slicecast mapper only|render;x.nii;--mid-slices;--mapper;fixedpoint"
      "PreIntegrateFixedPoint|2|slicecast mapper only|render;x.nii;--pre-integrate;--mapper;fixedpoint"
      "SampleDistance0FixedPoint|2|slicecast mapper only|render;x.nii;--sample-distance;0;--mapper;fixedpoint"
      "MissingInput|1|cannot read|render;/nonexistent/volume.nii;-o;x.png"
      "UnknownImageFormat|2|cannot write x.nosuchformat|render;/nonexistent/volume.nii;-o;x.nosuchformat"
      "ConvertNotVti|2|the output must end in .vti|convert;x.nii;x.png"
      "ConvertMissingInput|1|cannot read|convert;/nonexistent/volume.nii;x.vti"
      "ConvertBadDimensions|2|bad dimensions '0x5x5'|convert;x.nii;x.vti;--dimensions;0x5x5"
      "ConvertDimensionsNotThree|2|bad dimensions '5x5'|convert;x.nii;x.vti;--dimensions;5x5"
      "ConvertTooLarge|1|more than half of the memory|convert;${SLICECAST_COLIN27};x.vti;--dimensions;4096x4096x4096"
      "TablesFromMissing|2|File does not exist|bench;--tables-from;/nonexistent/bench.jsonl"
      "TablesFromNotARun|1|line 1: |bench;--tables-from;${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt")
    string(REPLACE "|" ";" fields "${case}")
    list(GET fields 0 label)
    list(GET fields 1 rc)
    list(GET fields 2 text)
    list(SUBLIST fields 3 -1 arguments)
    string(REPLACE ";" "," arguments "${arguments}")
    add_test(NAME SliceCast.Tool.${label}
      COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:slicecast> "-DARGS=${arguments}" -DRC=${rc}
        "-DTEXT=${text}" -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectToolFailure.cmake)
  endforeach ()
  # convert --dimensions: the volume resampled to them, as the tool says.
  add_test(NAME SliceCast.Tool.ConvertDimensions
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:slicecast>
      "-DARGS=convert,${SLICECAST_COLIN27},${CMAKE_CURRENT_BINARY_DIR}/Temporary/resized.vti,--dimensions,20x24x16"
      -DRC=0 "-DTEXT=20x24x16 " -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectToolFailure.cmake)
  add_test(NAME SliceCast.Tool.Failures
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:slicecast> -DDATA=${SLICECAST_COLIN27}
      -DOUT=${CMAKE_CURRENT_BINARY_DIR}/Temporary/tool-failures
      -P ${CMAKE_CURRENT_SOURCE_DIR}/ToolFailures.cmake)
  # The scenes that Debian's VTK and the OSMesa VTK must render alike (BuildScenes.cmake).
  # Each build renders them; with SLICECAST_PEER_SCENES, the folder where the other build's
  # SliceCast.Tool.BuildScenes wrote its images (scripts/test.sh passes it to the OSMesa
  # build), this build's images are compared with those: 45 dB or more.
  set(SLICECAST_PEER_SCENES "" CACHE PATH
    "Folder of the other build's BuildScenes images, to compare this build's with")
  set(scene_arguments -DTOOL=$<TARGET_FILE:slicecast> -DCOLIN27=${SLICECAST_COLIN27}
    -DCRANIUM=${SLICECAST_CRANIUM} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/BuildScenes)
  if (SLICECAST_PEER_SCENES)
    list(APPEND scene_arguments -DREFERENCE=${SLICECAST_PEER_SCENES}
      -DCOMPARE=$<TARGET_FILE:TestSliceCastComparePNG> -DFLOOR=45)
  endif ()
  add_test(NAME SliceCast.Tool.BuildScenes
    COMMAND ${CMAKE_COMMAND} ${scene_arguments} -P ${CMAKE_CURRENT_SOURCE_DIR}/BuildScenes.cmake)
  # The progress bar: on a terminal only.
  find_program(SLICECAST_SCRIPT_COMMAND script)
  if (SLICECAST_SCRIPT_COMMAND)
    add_test(NAME SliceCast.Tool.Progress
      COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:slicecast> -DDATA=${SLICECAST_CRANIUM}
        -DOUT=${CMAKE_CURRENT_BINARY_DIR}/Temporary -P ${CMAKE_CURRENT_SOURCE_DIR}/ToolProgress.cmake)
  endif ()
  add_test(NAME SliceCast.Tool.BenchSmoke
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:slicecast> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/Temporary/bench
      -P ${CMAKE_CURRENT_SOURCE_DIR}/BenchSmoke.cmake)
endif ()
