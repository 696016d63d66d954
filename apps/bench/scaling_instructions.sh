#!/bin/bash
# Instructions per step of city blocks (docs/benchmarks.md, scaling): callgrind
# counts the instructions of TransientAnalysis::Run, a deterministic measure of
# the per-step work (the shared machine's timings scatter by +-30 %). The
# factorizations inside the loop (EffectiveStiffness::Build, at the start) are
# reported apart. Needs valgrind; about 6 minutes.
#   apps/bench/scaling_instructions.sh [build-dir]
set -euo pipefail
bench="${1:-build}/bin/abut_bench"
[ -x "$bench" ] || { echo "no $bench (build the abut_bench target first)" >&2; exit 2; }
command -v valgrind > /dev/null || { echo "valgrind is needed (apt-get install valgrind)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf "%5s %4s %5s %6s %14s %14s %12s\n" N S rows steps "Ir loop" "Ir factors" "Ir/step"
while read -r N S R; do
  f="$out/cg.$N.$S.$R"
  line=$(valgrind --tool=callgrind --callgrind-out-file="$f" --toggle-collect='abut::TransientAnalysis::Run*' \
           "$bench" --city="$N,$S,$R" 2> /dev/null)
  steps=$(sed -n 's/.*steps=\([0-9]*\).*/\1/p' <<< "$line")
  total=$(callgrind_annotate --inclusive=yes "$f" 2> /dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
  factors=$(callgrind_annotate --inclusive=yes "$f" 2> /dev/null |
              awk '/EffectiveStiffness::Build/ {gsub(",", "", $1); print $1; exit}')
  printf "%5s %4s %5s %6s %14s %14s %12.0f\n" "$N" "$S" "$R" "$steps" "$total" "${factors:-0}" \
         "$(echo "($total - ${factors:-0}) / $steps" | bc -l)"
done << 'SIZES'
10 10 10
20 10 10
50 10 10
100 10 10
10 10 0
20 10 0
50 10 0
100 10 0
10 2 0
10 5 0
10 20 0
SIZES
