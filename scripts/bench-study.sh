#!/usr/bin/env bash
# The study benchmark of docs/benchmarks.md ("Studies"): 200 runs of the paper scene
# (studies/paper-scene-200.json) on 1, 2 and 4 worker threads and, when abut has MPI,
# under mpirun -np 1, 2 and 4. Prints, per setting, the study's wall time, the
# parallel efficiency against one worker (T1 / (N T_N), with N capped at the cores),
# the per-run overhead (study wall time with one worker minus the time-stepping loops,
# per run) as a fraction of one run's analysis time, and the peak memory per worker.
# "loop share" is the fraction of the workers' time (min(N, cores) x the study's time)
# spent in the runs' time-stepping loops (their analysis_s, summed from the database):
# measured within one study, it does not depend on how fast the machine happened to
# be during another (on a shared VM the same single-worker study takes 1.0 to 1.7 s).
#
# Usage: scripts/bench-study.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
abut=$(realpath "$build/bin/abut")
study=$(realpath "$(dirname "$0")/../studies/paper-scene-200.json")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cores=$(nproc)

# name, command...: "<process wall s> <max RSS kB> <study wall s>", the last as the study
# reports it (from reading the study to the last row, without process or mpirun start-up).
run() {
  local name=$1; shift
  /usr/bin/time -f "%e %M" -o "$work/$name.time" "$@" > "$work/$name.log" 2>&1
  echo "$(cat "$work/$name.time") $(grep -o 'in [0-9.]* s on' "$work/$name.log" | awk '{print $2}')"
}
# T1 / (min(N, cores) T_N): the efficiency of N workers on this machine's cores.
efficiency() { awk -v t1="$1" -v tn="$2" -v n="$3" -v c="$cores" 'BEGIN { if (n > c) n = c; printf "%.2f", t1 / (n * tn) }'; }
# sum(analysis_s) / (min(N, cores) T_N) of the study in folder $1.
loop_share() {
  local loops; loops=$(sqlite3 "$1/study.sqlite" "SELECT SUM(analysis_s) FROM runs")
  awk -v l="$loops" -v tn="$2" -v n="$3" -v c="$cores" 'BEGIN { if (n > c) n = c; printf "%.2f", l / (n * tn) }'
}

printf "%-14s %12s %11s %13s %11s %11s %10s\n" "workers" "process [s]" "efficiency" "in study [s]" "efficiency" "loop share" "peak RSS"
for n in 1 2 4; do
  read -r t rss ts < <(run "threads$n" "$abut" study "$study" --out "$work/threads$n" --jobs "$n" --no-progress)
  [ "$n" = 1 ] && { t1=$t; ts1=$ts; }
  printf "%-14s %12s %11s %13s %11s %11s %7d MB\n" "threads $n" "$t" "$(efficiency "$t1" "$t" "$n")" "$ts" \
    "$(efficiency "$ts1" "$ts" "$n")" "$(loop_share "$work/threads$n" "$ts" "$n")" $(( rss / 1024 ))
done
if "$abut" study --help | grep -q "built with MPI"; then
  # -np 1 is a single process: abut then runs as without mpirun (threads); -np N > 1: N ranks,
  # each one worker (rank 0 dispatches on a second, mostly sleeping, thread).
  for n in 2 3 4; do
    read -r t rss ts < <(run "mpi$n" mpirun --allow-run-as-root --oversubscribe -np "$n" \
                           "$abut" study "$study" --out "$work/mpi$n" --no-progress)
    printf "%-14s %12s %11s %13s %11s %11s %10s\n" "mpirun -np $n" "$t" "$(efficiency "$t1" "$t" "$n")" "$ts" \
      "$(efficiency "$ts1" "$ts" "$n")" "$(loop_share "$work/mpi$n" "$ts" "$n")" "-"
  done
fi
# Per-run overhead: everything but the time-stepping loops, per run, with one worker.
sqlite3 "$work/threads1/study.sqlite" \
  "SELECT printf('runs %d, mean analysis %.3f ms, mean wall per run %.3f ms', COUNT(*), 1e3 * AVG(analysis_s), 1e3 * AVG(wall_s)) FROM runs"
awk -v t1="$ts1" -v db="$work/threads1/study.sqlite" 'BEGIN {
  cmd = "sqlite3 " db " \"SELECT SUM(analysis_s), COUNT(*) FROM runs\""
  cmd | getline line; split(line, f, "|")
  overhead = (t1 - f[1]) / f[2]; mean = f[1] / f[2]
  printf "per-run overhead (study time, 1 worker, minus the loops, per run): %.3f ms = %.1f %% of one run'"'"'s analysis (%.3f ms)\n", 1e3 * overhead, 100 * overhead / mean, 1e3 * mean
}'
