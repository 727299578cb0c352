#!/usr/bin/env bash
# The sanitizer stage: builds build-asan/ (scripts/asan_build.sh: ASan + UBSan, Debug at -O1)
# and runs the whole CTest suite under it. Any sanitizer report fails its test (UBSan is built
# fatal, ASan aborts on its first error, LeakSanitizer fails a test at exit). The stage has a
# time budget, VMBEAM_SANITIZE_BUDGET seconds for build plus tests (default 3000); past it
# the stage fails, naming the budget. The allocation-counting tests skip here
# (tests/support/counting_malloc.h).
set -euo pipefail
cd "$(dirname "$0")/.."
budget=${VMBEAM_SANITIZE_BUDGET:-3000}
start=$(date +%s)
remaining() { echo $((budget - ($(date +%s) - start))); }
over_budget() {
  echo "sanitize.sh: $1 did not finish within the stage's budget of ${budget} s" >&2
  exit 1
}

timeout "$(remaining)" bash scripts/asan_build.sh || {
  status=$?
  [ "$status" -eq 124 ] && over_budget "the build"
  exit "$status"
}
echo "sanitize.sh: build done after $(( $(date +%s) - start )) s"

export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
symbolizer=$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)
[ -n "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH="$symbolizer"
left=$(remaining)
[ "$left" -gt 0 ] || over_budget "the build"
timeout "$left" ctest --test-dir build-asan --output-on-failure -j2 --timeout 900 || {
  status=$?
  [ "$status" -eq 124 ] && over_budget "the tests"
  exit "$status"
}
echo "sanitize.sh: build and tests passed in $(( $(date +%s) - start )) s (budget ${budget} s)"
