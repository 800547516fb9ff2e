# error: a wheel crosses 2.8 rail elements per step (line 18, column 9)
name: step-too-long
bridge:
  girder: {E_Pa: 2.87e9, density_kg_m3: 2303}
  spans_m: [25.0]
  sections:
    - {x_m: 0, area_m2: 1.0, inertia_m4: 2.9}
  element_length_m: 0.5
  supports:
    - {x_m: 0, fix: [u, v]}
    - {x_m: 25, fix: [v]}
train:
  vehicle_types: [{name: P, kind: moving_force, force_N: 56407.5}]
  consist: [{type: P, count: 1}]
  speed_m_s: 27.78
  start_x_m: 0.0
solver:
  dt_s: 0.05
  t_end_s: 0.9
