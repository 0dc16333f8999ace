#!/usr/bin/env bash
# Fuzzes the readers of our own (.den, .inv3) and the checks in front of VTK's readers with
# libFuzzer (Testing/Fuzz): builds the targets with Clang in build-fuzz (ASan + UBSan), runs
# each over its committed corpus (seeds and every input that once failed), then fuzzes each
# for SECONDS (default 60; the first argument or SLICECAST_FUZZ_SECONDS), new inputs in a
# scratch corpus. A crash, a hang (10 s) or a leak-free out-of-memory (2 GB) leaves its input
# in build-fuzz/artifacts and fails the run: add the input to Testing/Fuzz/corpus/<kind>/
# once fixed, so that the corpus test keeps it fixed.
#
#   scripts/fuzz.sh [SECONDS]     e.g. scripts/fuzz.sh 1800 for the half hour of a release
set -euo pipefail
# shellcheck source=scripts/setup.sh
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cd "$(slicecast_root)"
install_packages_if_needed

build="${SLICECAST_FUZZ_BUILD_DIR:-build-fuzz}"
seconds="${1:-${SLICECAST_FUZZ_SECONDS:-60}}"
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  echo "== Configuring $build (clang-14, libFuzzer, ASan + UBSan)"
  cmake -G Ninja -S . -B "$build" -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DSLICECAST_BUILD_FUZZERS=ON -DSLICECAST_BUILD_TESTING=OFF -DSLICECAST_BUILD_EXAMPLES=OFF \
    -DSLICECAST_USE_OPENIMAGEIO=OFF -DSLICECAST_WRAP_PYTHON=OFF > /dev/null
fi
targets=(FuzzDen FuzzInVesalius FuzzHeaderChecks)
corpora=(den inv3 headers)
echo "== Building the fuzz targets"
ninja -C "$build" "${targets[@]}"

export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
echo "== The committed corpus, once"
ctest --test-dir "$build" --output-on-failure

if [[ "$seconds" -eq 0 ]]; then
  exit 0
fi
artifacts="$build/artifacts"
mkdir -p "$artifacts"
status=0
for i in "${!targets[@]}"; do
  target="${targets[$i]}"
  scratch="$build/corpus/${corpora[$i]}"
  mkdir -p "$scratch"
  echo "== $target for $seconds s"
  if ! "$build/Testing/Fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -detect_leaks=0 -print_final_stats=1 -artifact_prefix="$artifacts/$target-" \
    "$scratch" "Testing/Fuzz/corpus/${corpora[$i]}" 2>&1 | tail -n 25; then
    status=1
  fi
done
if [[ "$status" -ne 0 ]]; then
  echo "fuzz: FAILED; the inputs are in $artifacts"
  ls -l "$artifacts"
else
  echo "fuzz: passed, no crash"
fi
exit "$status"
