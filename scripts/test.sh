#!/usr/bin/env bash
# Runs the whole test suite: installs the dependencies, builds in Release with warnings as
# errors and runs every test, then builds again with AddressSanitizer + UBSan and runs the tests
# again, then fuzzes every reader for a few seconds on its seed corpus. The sanitized build has
# warnings not as errors (GCC 12 sees a false maybe-uninitialized in CGAL's headers) and runs
# neither the end-to-end models (but those labelled sanitized), nor the Python module (label
# python: an interpreter that is not sanitized cannot load a sanitized module), nor the install
# test (label install), which the Release pass runs.
# With the environment variable CI set, a missing checker, Python module or data folder fails
# the tests that need it instead of skipping them.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
jobs=$(nproc)

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSKELHEX_WERROR=ON
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"

cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKELHEX_SANITIZE=ON
cmake --build build-asan -j "$jobs"
(
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -LE 'models|python|install'
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -L sanitized
)

./scripts/fuzz.sh 3
