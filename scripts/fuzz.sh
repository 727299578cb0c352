#!/usr/bin/env bash
# Runs the deck fuzzer (tests/fuzz/fuzz_deck.cpp: libFuzzer with ASan + UBSan, built into
# build-asan/ by scripts/asan_build.sh) for a fixed budget:
#   bash scripts/fuzz.sh [SECONDS]          fuzz for SECONDS (default 60), as CI does
#   FUZZ_RUNS=1000000 bash scripts/fuzz.sh  fuzz that many inputs instead
# Seeds: every meshes/*.toml, alone and with `--set` overrides appended (NUL-separated, the
# target's input format); the dictionary tests/fuzz/deck.dict holds the deck's keys. A finding
# (a crash, an exception other than InputError, an input running over 10 s, a sanitizer
# report) fails the script; the input is kept in build-asan/fuzz/artifacts/. Turn it into a
# test in tests/fuzz/test_deck_findings.cpp.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}

bash scripts/asan_build.sh --target fuzz_deck

work=build-asan/fuzz
rm -rf "$work/seeds"
mkdir -p "$work/corpus" "$work/seeds" "$work/artifacts"
for deck in meshes/*.toml; do
  name=$(basename "$deck" .toml)
  cp "$deck" "$work/seeds/$name"
  { cat "$deck"; printf '\0solver.method=hht\0body.I=10.48'; } > "$work/seeds/$name.set"
  { cat "$deck"; printf '\0segment.1.E=2.9e7\0flow.gimbal_angle=0.01'; } > "$work/seeds/$name.segment"
  { cat "$deck"; printf "\0output.shape_times=[0.0, 0.0007]\0flow.nozzle_coefficient=sonic"; } > "$work/seeds/$name.array"
done

export ASAN_OPTIONS="detect_leaks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
symbolizer=$(command -v llvm-symbolizer-14 || command -v llvm-symbolizer || true)
[ -n "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH="$symbolizer"

if [ -n "${FUZZ_RUNS:-}" ]; then
  budget=(-runs="$FUZZ_RUNS")
else
  budget=(-max_total_time="$seconds")
fi
start=$(date +%s)
build-asan/tests/fuzz/fuzz_deck "${budget[@]}" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
  -dict=tests/fuzz/deck.dict -artifact_prefix="$work/artifacts/" -print_final_stats=1 \
  "$work/corpus" "$work/seeds"
echo "fuzz.sh: no finding in $(( $(date +%s) - start )) s"
