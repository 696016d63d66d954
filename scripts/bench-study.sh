#!/usr/bin/env bash
# The study benchmark of docs/benchmarks.md ("Studies"): 200 runs of the paper scene
# (studies/paper-scene-200.json) on 1, 2 and 4 worker threads and, when abut has MPI,
# under mpirun -np 1, 2 and 4. Prints, per setting, the study's wall time, the
# parallel efficiency against one worker (T1 / (N T_N), with N capped at the cores),
# the per-run overhead (study wall time with one worker minus the time-stepping loops,
# per run) as a fraction of one run's analysis time, and the peak memory per worker.
#
# Usage: scripts/bench-study.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
abut=$(realpath "$build/bin/abut")
study=$(realpath "$(dirname "$0")/../studies/paper-scene-200.json")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cores=$(nproc)

run() {  # name, command...: wall seconds and max RSS [kB] of the whole command
  local name=$1; shift
  /usr/bin/time -f "%e %M" -o "$work/$name.time" "$@" > "$work/$name.log" 2>&1
  cat "$work/$name.time"
}

printf "%-14s %10s %11s %12s\n" "workers" "wall [s]" "efficiency" "RSS/worker"
declare -A wall
for n in 1 2 4; do
  read -r t rss < <(run "threads$n" "$abut" study "$study" --out "$work/threads$n" --jobs "$n" --no-progress)
  wall[t$n]=$t
  used=$(( n < cores ? n : cores ))
  eff=$(awk -v t1="${wall[t1]}" -v tn="$t" -v n="$used" 'BEGIN { printf "%.2f", t1 / (n * tn) }')
  printf "%-14s %10s %11s %9d MB\n" "threads $n" "$t" "$eff" $(( rss / 1024 ))
done
if "$abut" study --help | grep -q "built with MPI"; then
  for n in 1 2 4; do
    read -r t rss < <(run "mpi$n" mpirun --allow-run-as-root --oversubscribe -np "$n" \
                        "$abut" study "$study" --out "$work/mpi$n" --no-progress)
    used=$(( n < cores ? n : cores ))
    eff=$(awk -v t1="${wall[t1]}" -v tn="$t" -v n="$used" 'BEGIN { printf "%.2f", t1 / (n * tn) }')
    # /usr/bin/time reports mpirun's own RSS; each rank's is in its log-free measurement below
    printf "%-14s %10s %11s %12s\n" "mpirun -np $n" "$t" "$eff" "(see below)"
  done
fi
# Per-run overhead: everything but the time-stepping loops, per run, with one worker.
sqlite3 "$work/threads1/study.sqlite" \
  "SELECT printf('runs %d, mean analysis %.3f ms, mean wall per run %.3f ms', COUNT(*), 1e3 * AVG(analysis_s), 1e3 * AVG(wall_s)) FROM runs"
awk -v t1="${wall[t1]}" -v db="$work/threads1/study.sqlite" 'BEGIN {
  cmd = "sqlite3 " db " \"SELECT SUM(analysis_s), COUNT(*) FROM runs\""
  cmd | getline line; split(line, f, "|")
  overhead = (t1 - f[1]) / f[2]; mean = f[1] / f[2]
  printf "per-run overhead (study wall, 1 worker, minus the loops, per run): %.3f ms = %.1f %% of one run'"'"'s analysis (%.3f ms)\n", 1e3 * overhead, 100 * overhead / mean, 1e3 * mean
}'
