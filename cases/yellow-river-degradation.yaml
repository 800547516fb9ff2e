# The paper's §4.4 study (Figs. 13–14): the bridge's stiffness and damping degraded by 10 % and
# 20 % beside the baseline, ten irregularity samples each.  Stiffness: bridge.stiffness_factor
# multiplies E of the girder (and of piers, if any); the Rayleigh damping is refitted to the
# degraded bridge's own first two modes.  Damping: the Rayleigh ratio, 2 % in the base case.
name: yellow-river-degradation
base: yellow-river.yaml
axes:
  - name: bridge
    variants:
      - {name: baseline,      set: {bridge.stiffness_factor: 1.0, bridge.damping.ratio: 0.02}}
      - {name: stiffness-10%, set: {bridge.stiffness_factor: 0.9}}
      - {name: stiffness-20%, set: {bridge.stiffness_factor: 0.8}}
      - {name: damping-10%,   set: {bridge.damping.ratio: 0.018}}
      - {name: damping-20%,   set: {bridge.damping.ratio: 0.016}}
seeds: {count: 10, first: 1}
