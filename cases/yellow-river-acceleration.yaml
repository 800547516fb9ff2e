# What would it take to reach the paper's mid-span acceleration (1.56 m/s² simulated, 1.95 m/s²
# measured; the base case gives 0.18 m/s² with the displacement within 8 % of the measurement)?
# Each variant changes one assumption of the base case; three irregularity samples each.
#  - damping: Rayleigh at the first two modes (2.23 and 2.42 Hz, the default) damps 10–30 Hz by
#    4.5–13 % of critical; fitted at f1 = 2.23 Hz and 30 Hz instead it stays between 1 % (at
#    8.2 Hz) and 2 % over 2.23–30 Hz;
#  - shortest wavelength 0.5 m instead of 1 m (with 0.125 m rail elements: 4 per wavelength);
#  - German high-interference and US FRA class 1 to 6 spectra over the same 1–10 m band (class 1
#    the roughest track, 6 the smoothest);
#  - the irregularity amplitude scaled by 2, 5 and 10 (irregularity.scale).
name: yellow-river-acceleration
base: yellow-river.yaml
axes:
  - name: variant
    variants:
      - {name: baseline,       set: {}}
      - {name: rayleigh-f1-30Hz, set: {bridge.damping.f1_Hz: 2.233557, bridge.damping.f2_Hz: 30}}
      - {name: lambda-min-0.5m, set: {irregularity.lambda_min_m: 0.5, track.element_length_m: 0.125}}
      - {name: german-high,    set: {irregularity.spectrum: german_high}}
      - {name: fra-class-1,    set: {irregularity.spectrum: fra1}}
      - {name: fra-class-2,    set: {irregularity.spectrum: fra2}}
      - {name: fra-class-3,    set: {irregularity.spectrum: fra3}}
      - {name: fra-class-4,    set: {irregularity.spectrum: fra4}}
      - {name: fra-class-5,    set: {irregularity.spectrum: fra5}}
      - {name: fra-class-6,    set: {irregularity.spectrum: fra6}}
      - {name: scale-2,        set: {irregularity.scale: 2}}
      - {name: scale-5,        set: {irregularity.scale: 5}}
      - {name: scale-10,       set: {irregularity.scale: 10}}
seeds: {count: 3, first: 1}
