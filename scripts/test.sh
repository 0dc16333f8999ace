#!/usr/bin/env bash
# Runs SliceCast's whole test suite twice, once against each VTK it supports:
#   1. Debian's libvtk9-dev (X): engine unit tests, reader tests, VTK image tests and the
#      downstream find_package(SliceCast) test, under one Xvfb (the image tests open VTK
#      windows); then all of them again under ASan + UBSan (build-asan);
#   2. the VTK for OSMesa of scripts/build-osmesa-vtk.sh (built once, then cached): the same
#      tests with no DISPLAY and no X server, plus the headless checks (no X library in any
#      program or in a rendering process) and the comparison of the two builds' images;
#      then SliceCast built as a remote module inside that VTK (scripts/check-remote-module.sh);
#   3. the ParaView plugin (Plugins/ParaView), built against Debian's ParaView 5.11 by
#      scripts/paraview.sh, which installs ParaView beside Debian's VTK: pvbatch under mpiexec
#      with 1 to 3 ranks and pvserver with a Python client, under one Xvfb;
#   4. the readers' libFuzzer targets, built with Clang: their corpus, then a minute of
#      fuzzing each (scripts/fuzz.sh; SLICECAST_FUZZ_SECONDS sets the minute).
#
#   scripts/test.sh [ctest options...]     e.g. scripts/test.sh -R Downstream
#
# First does what scripts/setup.sh does, but only what is needed: the Debian packages are
# installed only when one is missing, cmake configures only a build folder that has none,
# and ninja rebuilds only what changed. Exits non-zero when any step or test fails, or no
# test ran. The ctest options apply to every run.
# SLICECAST_BUILD_DIR overrides the first build folder (default: build),
# SLICECAST_ASAN_BUILD_DIR the sanitizer one (default: build-asan),
# SLICECAST_OSMESA_BUILD_DIR the OSMesa one (default: build-osmesa). SLICECAST_HEADLESS=0 skips
# the OSMesa run and the remote module (for a quick local run; a cold cache adds the VTK build,
# 20 to 40 minutes). SLICECAST_PARAVIEW=0 skips the ParaView plugin; SLICECAST_PARAVIEW_BUILD_DIR
# names its folder (default: build-paraview).
# Where SLICECAST_TIMINGS names a file, the seconds of each step are appended to it as
# "step seconds" lines.
set -euo pipefail
# shellcheck source=scripts/setup.sh
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$(slicecast_root)"

# Runs a step and records its wall-clock seconds, also when it fails (the EXIT trap).
step_name=""
step_start=0
record_step() {
  if [[ -n "$step_name" ]]; then
    local seconds=$((SECONDS - step_start))
    echo "== $step_name: ${seconds} s"
    if [[ -n "${SLICECAST_TIMINGS:-}" ]]; then
      echo "$step_name $seconds" >> "$SLICECAST_TIMINGS"
    fi
    step_name=""
  fi
}
trap record_step EXIT
timed() {
  step_name="$1"
  step_start=$SECONDS
  shift
  "$@"
  record_step
}

# ctest in build folder $1, labelled $2 in the log; the rest are ctest's options. Under
# Xvfb for the X build ($3 = xvfb), with no DISPLAY at all for the OSMesa and sanitizer
# builds ($3 = none). $4 is what no test at all is: "error", or "ignore" for a selection of
# the user's (-R ...) that only another build has. Adds the build's passed and failed counts
# to tests_passed / tests_failed, and sets tests_status to 1 when ctest failed; returns 0
# either way, so that every build's tests run.
tests_passed=0
tests_failed=0
tests_status=0
run_ctest() {
  local build="$1" label="$2" display="$3" no_tests="$4" log rc=0
  shift 4
  log="$build/Testing/ctest-output.log"
  mkdir -p "$build/Testing"
  local launcher=(xvfb-run -a -s "$XVFB_SERVER_ARGS")
  if [[ "$display" == none ]]; then
    launcher=(env -u DISPLAY -u XAUTHORITY -u WAYLAND_DISPLAY)
  fi
  echo "== Testing $label"
  "${launcher[@]}" ctest --test-dir "$build" --output-on-failure --no-tests="$no_tests" -j2 "$@" 2>&1 |
    tee "$log" || rc=$?
  local summary total=0 failed=0
  summary="$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" |
    tail -n 1 || true)"
  if [[ "$summary" =~ ([0-9]+)\ tests?\ failed\ out\ of\ ([0-9]+) ]]; then
    failed="${BASH_REMATCH[1]}"
    total="${BASH_REMATCH[2]}"
  fi
  # A test's window that cannot connect to Xvfb at all says "bad X server connection". That
  # was Xvfb resetting when its last client left (see XVFB_SERVER_ARGS), and -noreset ends
  # it; should it still happen, then only while every failure is that one, the failed tests
  # run again, one at a time, up to three times; any other failure stands as it is.
  local attempt rerun="$build/Testing/ctest-rerun.log" checked="$log"
  for attempt in 1 2 3; do
    if [[ "$display" != xvfb || "$rc" -eq 0 || "$failed" -eq 0 ]] ||
      [[ "$(grep -c "bad X server connection" "$checked")" -lt "$failed" ]]; then
      break
    fi
    echo "== $failed test(s) could not connect to the X server; running them again ($attempt of 3)"
    sleep 2
    rc=0
    "${launcher[@]}" ctest --test-dir "$build" --output-on-failure --rerun-failed 2>&1 |
      tee "$rerun" || rc=$?
    cat "$rerun" >> "$log"
    checked="$rerun"
    summary="$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$rerun" |
      tail -n 1 || true)"
    if [[ "$summary" =~ ([0-9]+)\ tests?\ failed\ out\ of ]]; then
      failed="${BASH_REMATCH[1]}"
    fi
  done
  if [[ "$total" -gt 0 ]]; then
    echo "ctest ($label): $((total - failed)) passed, $failed failed"
  fi
  tests_passed=$((tests_passed + total - failed))
  tests_failed=$((tests_failed + failed))
  if [[ "$rc" -ne 0 ]]; then
    tests_status=1
  fi
}

# Every test once more, built with AddressSanitizer and UndefinedBehaviorSanitizer, with
# float-cast-overflow too (a NaN or an out-of-range float converted to an integer)
# (CMakePresets.json's asan: unoptimised, which compiles the engine's many template instances
# in a minute where -O2 takes ten; the Python tests preload the sanitizer's runtime, which
# Debian's Python is not built with). The engine and reader tests (ctest label "sanitized")
# with leaks checked, but for VTK's own (Testing/lsan.supp); the rest, which open windows or
# run Python (the bad-input matrix among them), under Xvfb with leak checking off (the GL
# driver keeps allocations until exit, Python its objects). Any report fails its test.
asan_build_dir() {
  echo "${SLICECAST_ASAN_BUILD_DIR:-build-asan}"
}

build_asan() {
  local build
  build="$(asan_build_dir)"
  if [[ ! -f "$build/build.ninja" ]]; then
    echo "== Configuring $build (ASan + UBSan)"
    cmake --preset asan -B "$build" > /dev/null
  fi
  echo "== Building $build"
  ninja -C "$build"
}

test_asan() {
  local root options="abort_on_error=1:strict_string_checks=1"
  root="$(slicecast_root)"
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  ASAN_OPTIONS="detect_leaks=1:$options" \
    LSAN_OPTIONS="suppressions=$root/Testing/lsan.supp:print_suppressions=0" \
    run_ctest "$(asan_build_dir)" "ASan + UBSan: engine and readers, leaks checked" none "$1" \
    -L sanitized "${@:2}"
  ASAN_OPTIONS="detect_leaks=0:$options" \
    run_ctest "$(asan_build_dir)" "ASan + UBSan: the rest, Xvfb" xvfb "$1" -LE sanitized "${@:2}"
  unset UBSAN_OPTIONS
}

osmesa_build_dir() {
  echo "${SLICECAST_OSMESA_BUILD_DIR:-build-osmesa}"
}

# The OSMesa VTK's prefix, built on the first run (its output in the log) and cached.
osmesa_prefix=""
osmesa_vtk() {
  local log
  log="$(mktemp)"
  bash scripts/build-osmesa-vtk.sh | tee "$log"
  osmesa_prefix="$(tail -n 1 "$log")"
  rm -f "$log"
  [[ -f "$osmesa_prefix/lib/cmake/vtk-9.1/vtk-config.cmake" ]]
}

# The second build: the same sources against the OSMesa VTK, configured on each run (cmake
# in place is quick). Its BuildScenes test compares its images with the first build's.
configure_osmesa() {
  local build peer
  build="$(osmesa_build_dir)"
  peer="$(cd "$(slicecast_build_dir)" && pwd)/Testing/Rendering/BuildScenes"
  echo "== Configuring in $build against $osmesa_prefix"
  cmake -G Ninja -S . -B "$build" -DCMAKE_BUILD_TYPE=Release \
    -DVTK_DIR="$osmesa_prefix/lib/cmake/vtk-9.1" -DSLICECAST_PEER_SCENES="$peer" > /dev/null
}

build_osmesa() {
  echo "== Building $(osmesa_build_dir)"
  ninja -C "$(osmesa_build_dir)"
}

# SliceCast as a remote module of that same VTK (scripts/check-remote-module.sh); a failure
# fails the run, as a failed test does, and the other steps go on.
check_remote_module() {
  echo "== Building SliceCast as a remote module of the OSMesa VTK"
  if bash scripts/check-remote-module.sh; then
    echo "remote module: passed"
  else
    echo "remote module: FAILED"
    tests_status=1
  fi
}

# The readers' fuzz targets (scripts/fuzz.sh): their corpus, then SLICECAST_FUZZ_SECONDS (60)
# of fuzzing each; a crash fails the run, as a failed test does. SLICECAST_FUZZ_SECONDS=0
# runs the corpus only.
paraview_build_dir() {
  echo "${SLICECAST_PARAVIEW_BUILD_DIR:-build-paraview}"
}

# ParaView's packages, its Python unpacked beside Debian's VTK, the plugin (scripts/paraview.sh).
build_paraview() {
  if bash scripts/paraview.sh --no-test; then
    return 0
  fi
  echo "paraview plugin: FAILED to set up or build"
  tests_status=1
  return 1
}

run_fuzz() {
  if bash scripts/fuzz.sh "${SLICECAST_FUZZ_SECONDS:-60}"; then
    echo "fuzz: passed"
  else
    echo "fuzz: FAILED"
    tests_status=1
  fi
}

timed install install_packages_if_needed
timed configure configure_if_needed
timed build build
# A selection of the user's (-R ...) may match no test of the later builds.
selection=error
if [[ $# -gt 0 ]]; then
  selection=ignore
fi
timed test run_ctest "$(slicecast_build_dir)" "Debian VTK, Xvfb" xvfb error "$@"
timed build-asan build_asan
timed test-asan test_asan "$selection" "$@"
if [[ "${SLICECAST_HEADLESS:-1}" != 0 ]]; then
  timed osmesa-vtk osmesa_vtk
  timed configure-osmesa configure_osmesa
  timed build-osmesa build_osmesa
  timed test-osmesa run_ctest "$(osmesa_build_dir)" "OSMesa VTK, no display" none "$selection" "$@"
  timed remote-module check_remote_module
else
  echo "== SLICECAST_HEADLESS=0: the OSMesa build and its tests are skipped"
fi
if [[ "${SLICECAST_PARAVIEW:-1}" != 0 ]]; then
  # The plugin's tests set their own PYTHONPATH (ParaView's Python), under one Xvfb.
  if timed build-paraview build_paraview; then
    timed test-paraview run_ctest "$(paraview_build_dir)" "ParaView plugin, mpiexec, Xvfb" xvfb \
      "$selection" "$@"
  fi
else
  echo "== SLICECAST_PARAVIEW=0: the ParaView plugin and its tests are skipped"
fi
timed fuzz run_fuzz
# A closing line that any reader of the log understands, beside ctest's own summaries.
echo "ctest: $tests_passed passed, $tests_failed failed"
if [[ "$tests_passed" -eq 0 ]]; then
  tests_status=1
fi
exit "$tests_status"
