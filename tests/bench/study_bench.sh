#!/bin/sh
# study_bench.sh — the throughput of `ttbi sweep`: the same eight-point study with one
# and with two worker processes (the ratio of wall times, target >= 1.8 on 2 cores), then 100
# seeds of the full Yellow River case with one worker per core (target <= 10 minutes here).
# Usage: sh tests/bench/study_bench.sh REPORT [quick]; appends its section to REPORT.
# Wall times are measured with date(1) around whole commands; nothing asserts on them.
set -u
report=$1
quick=${2:-}
work=$(mktemp -d /tmp/ttbi_study_bench_XXXXXX)
trap 'rm -rf "$work"' EXIT
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }
divide() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }

sweep() { # STUDY DIR JOBS: the wall time of one sweep in seconds
    t0=$(now)
    ./build/ttbi sweep "$1" -o "$2" -j "$3" >"$2.log" 2>&1 || echo "sweep $1 -j $3 failed" >&2
    t1=$(now)
    elapsed "$t0" "$t1"
}

{
    echo
    echo "== Studies (ttbi sweep): throughput"
    echo "machine: $(nproc) cores; load before: $(cut -d' ' -f1-3 /proc/loadavg)"
} | tee -a "$report"

study=tests/bench/studies/throughput.yaml
j1=$(sweep "$study" "$work/j1" 1)
j2=$(sweep "$study" "$work/j2" 2)
ratio=$(divide "$j1" "$j2")
same=$(cmp -s "$work/j1/sweep.csv" "$work/j2/sweep.csv" && echo identical || echo DIFFERENT)
{
    echo "8 points (Yellow River, 8 s of 33 s each): -j 1 ${j1} s, -j 2 ${j2} s: ratio ${ratio} (target >= 1.8); sweep.csv ${same}"
} | tee -a "$report"

if [ "$quick" = quick ]; then
    echo "100 seeds of the full case: not run (quick)" | tee -a "$report"
    exit 0
fi
t=$(sweep tests/bench/studies/hundred-seeds.yaml "$work/hundred" "$(nproc)")
per=$(divide "$t" 100)
{
    echo "100 seeds of the full Yellow River case, -j $(nproc): ${t} s (${per} s per point; target <= 600 s)"
    grep -A3 '^bridge_midspan_disp ' "$work/hundred.log" | head -2
} | tee -a "$report"
