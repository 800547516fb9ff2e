# 100 irregularity samples of the full Yellow River case (tests/bench/study_bench.sh; the
# studies' target: 10 minutes on this 2-core machine).
name: bench-hundred-seeds
base: ../../../cases/yellow-river.yaml
axes:
  - {key: solver.dt_s, values: [1.0e-3]}
seeds: {count: 100, first: 1}
