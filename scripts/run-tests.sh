#!/usr/bin/env bash
# Configures, builds and runs the whole test suite for one CMake preset (default: release).
#   scripts/run-tests.sh [release|debug|asan] [extra ctest arguments...]
# Fails if the build fails, if any test fails, or if no test ran.
set -euo pipefail
cd "$(dirname "$0")/.."

preset="${1:-release}"
shift || true
case "$preset" in
  release|debug|asan) ;;
  *) echo "run-tests.sh: unknown preset '$preset' (expected release, debug or asan)" >&2; exit 2 ;;
esac

if [ "$preset" = asan ]; then
  # libtorch and other system libraries are not instrumented; their one-time allocations at
  # static initialisation are not ours to fix, so leaks are checked with a suppression list
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
  export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
fi

cmake --preset "$preset"
cmake --build --preset "$preset"
ctest --preset "$preset" "$@"
