# libFuzzer targets for the readers of our own (.den, .inv3) and the checks in front of VTK's
# readers. Built with Clang (SLICECAST_BUILD_FUZZERS, in a build folder of its own:
# scripts/fuzz.sh), the readers' code instrumented with -fsanitize=fuzzer-no-link and
# ASan + UBSan (the parent's CMAKE_CXX_FLAGS), each target linked with -fsanitize=fuzzer.
# SliceCast.Fuzz.<target>.Corpus runs each target over its corpus once: the seeds of
# make_corpus.py and every input that once failed.
foreach (target IN ITEMS Den InVesalius HeaderChecks)
  if (target STREQUAL "HeaderChecks")
    add_executable(FuzzHeaderChecks FuzzHeaderChecks.cxx)
    set(corpus headers)
  else ()
    add_executable(Fuzz${target} FuzzReader.cxx)
    if (target STREQUAL "Den")
      target_compile_definitions(FuzzDen PRIVATE FUZZ_EXTENSION=".den")
      set(corpus den)
    else ()
      target_compile_definitions(FuzzInVesalius PRIVATE FUZZ_EXTENSION=".inv3")
      set(corpus inv3)
    endif ()
  endif ()
  target_link_libraries(Fuzz${target} PRIVATE SliceCastIO VTK::CommonCore VTK::CommonDataModel)
  target_link_options(Fuzz${target} PRIVATE -fsanitize=fuzzer)
  add_test(NAME SliceCast.Fuzz.${target}.Corpus
    COMMAND Fuzz${target} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus})
  set_tests_properties(SliceCast.Fuzz.${target}.Corpus PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endforeach ()
