#!/usr/bin/env bash
# Configures and builds build-asan/: every target with ASan + UBSan (Clang 14, Debug at -O1,
# so assertions and Eigen's index checks are on) and the libFuzzer deck target. Used by
# scripts/sanitize.sh and scripts/fuzz.sh; extra arguments are passed to the build
# (e.g. --target fuzz_deck). Needs clang-14 and libclang-rt-14-dev.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build-asan -G Ninja \
  -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_COMPILER="$(command -v clang++-14 || command -v clang++)" \
  -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" \
  -DVMBEAM_SANITIZE=address,undefined \
  -DVMBEAM_FUZZ=ON \
  -DVMBEAM_BUILD_BENCH=OFF
cmake --build build-asan -j "$(nproc)" "$@"
