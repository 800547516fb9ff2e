# The paper's §4.3 study (Figs. 11–12): axle loads of 25, 27.5 and 30 t, ten irregularity
# samples each.  A wagon weighs m_c + 2 m_t + 4 m_w = 4 × axle load: the payload is carried by
# the car body, so only the car-body mass m_c changes (90, 100, 110 t, with the bogies at 460 kg
# and the wheelsets at 2270 kg each as in the base case), and its pitch inertia I_c in
# proportion to m_c (the same load distribution along a longer-loaded body would change it
# differently; the paper gives no I_c for the heavier loads).
name: yellow-river-axle-loads
base: yellow-river.yaml
axes:
  - name: axle_load
    variants:
      - {name: 25t,   set: {train.vehicle_types.0.m_c_kg: 9.0e4, train.vehicle_types.0.I_c_kg_m2: 1.4075e6}}
      - {name: 27.5t, set: {train.vehicle_types.0.m_c_kg: 1.0e5, train.vehicle_types.0.I_c_kg_m2: 1.563889e6}}
      - {name: 30t,   set: {train.vehicle_types.0.m_c_kg: 1.1e5, train.vehicle_types.0.I_c_kg_m2: 1.720278e6}}
seeds: {count: 10, first: 1}
