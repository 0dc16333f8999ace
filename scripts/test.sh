#!/usr/bin/env bash
# Runs SliceCast's whole test suite: engine unit tests, reader tests, VTK image tests and
# the downstream find_package(SliceCast) test.
#
#   scripts/test.sh [ctest options...]     e.g. scripts/test.sh -R Downstream
#
# First does what scripts/setup.sh does, but only what is needed: the Debian packages are
# installed only when one is missing, cmake configures only a build folder that has none,
# and ninja rebuilds only what changed. Then ctest runs every test under one Xvfb (the image
# tests open VTK windows). Exits non-zero when any step or test fails, or no test ran.
# SLICECAST_BUILD_DIR overrides the build folder (default: build). Where SLICECAST_TIMINGS
# names a file, the seconds of each step are appended to it as "step seconds" lines.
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

run_tests() {
  local build log rc=0
  build="$(slicecast_build_dir)"
  log="$build/Testing/ctest-output.log"
  mkdir -p "$build/Testing"
  echo "== Testing (ctest under Xvfb)"
  xvfb-run -a -s "-screen 0 1280x1024x24" \
    ctest --test-dir "$build" --output-on-failure --no-tests=error -j2 "$@" 2>&1 |
    tee "$log" || rc=$?
  local summary total=0 failed=0
  summary="$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" |
    tail -n 1 || true)"
  if [[ "$summary" =~ ([0-9]+)\ tests?\ failed\ out\ of\ ([0-9]+) ]]; then
    failed="${BASH_REMATCH[1]}"
    total="${BASH_REMATCH[2]}"
  fi
  # Now and then a test's window cannot connect to Xvfb at all ("bad X server connection",
  # seen about once in ten full runs, never reproduced in isolation). Only when every
  # failure is that one, the failed tests run once more, one at a time; any other failure
  # stands as it is.
  if [[ "$rc" -ne 0 && "$failed" -gt 0 ]] &&
    [[ "$(grep -c "bad X server connection" "$log")" -ge "$failed" ]]; then
    echo "== $failed test(s) could not connect to the X server; running them again"
    local rerun="$build/Testing/ctest-rerun.log"
    rc=0
    xvfb-run -a -s "-screen 0 1280x1024x24" \
      ctest --test-dir "$build" --output-on-failure --rerun-failed 2>&1 | tee "$rerun" || rc=$?
    cat "$rerun" >> "$log"
    summary="$(grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$rerun" |
      tail -n 1 || true)"
    if [[ "$summary" =~ ([0-9]+)\ tests?\ failed\ out\ of ]]; then
      failed="${BASH_REMATCH[1]}"
    fi
  fi
  # A closing line that any reader of the log understands, beside ctest's own summary.
  if [[ "$total" -gt 0 ]]; then
    echo "ctest: $((total - failed)) passed, $failed failed"
  fi
  return "$rc"
}

timed install install_packages_if_needed
timed configure configure_if_needed
timed build build
timed test run_tests "$@"
