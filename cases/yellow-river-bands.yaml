# The paper's §4.2 study (Fig. 10): the Yellow River case under German low-interference
# irregularity samples of four wavelength bands, 1–10, 1–20, 1–30 and 1–40 m, each over ten
# random samples (seeds 1–10), so that a difference between bands can be told from the scatter
# between samples.  `ttbi sweep cases/yellow-river-bands.yaml -o out/bands` (about 4 minutes on
# 2 cores); `ttbi plot out/bands` for the figures.
name: yellow-river-bands
base: yellow-river.yaml
axes:
  - key: irregularity.lambda_max_m   # the band is [lambda_min_m = 1 m, lambda_max_m]
    name: band_max_m
    values: [10, 20, 30, 40]
seeds: {count: 10, first: 1}
