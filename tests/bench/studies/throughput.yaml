# Study throughput (tests/bench/study_bench.sh): eight irregularity samples of the Yellow River
# case, the first 8 s of each (the train's front half on the bridge), so that -j 1 and -j 2 can
# be timed in under a minute.
name: bench-throughput
base: ../../../cases/yellow-river.yaml
set: {solver.t_end_s: 8.0}
axes:
  - {key: solver.dt_s, values: [1.0e-3]}
seeds: {count: 8, first: 1}
