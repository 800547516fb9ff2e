# The speed sweep of the Yellow River case: cases/yellow-river.yaml at 40, 50, ..., 120 km/h
# (9 points, one run each; the case's own irregularity).  `ttbi sweep
# cases/yellow-river-speeds.yaml -o out/speeds`; `ttbi plot out/speeds` for the figures.
name: yellow-river-speeds
base: yellow-river.yaml
axes:
  - key: train.speed_km_h
    name: speed_km_h
    values: {from: 40, to: 120, step: 10}
