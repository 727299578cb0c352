#!/usr/bin/env bash
# The coupled step and the banded floor in one run, pinned to one core (docs/benchmark.md,
# "The linear solver and the banded floor"). Usage: bench/run_solver_bench.sh [BUILD_DIR] [SIZES]
set -euo pipefail
build=${1:-build}
sizes=${2:-10,100,1000,10000,100000}
taskset -c 0 "$build/bench/vmbeam_banded_floor" --sizes "$sizes"
taskset -c 0 "$build/bench/vmbeam_bench" --sizes "$sizes"
taskset -c 0 "$build/bench/vmbeam_bench" --sizes "$sizes" --backend cholmod
