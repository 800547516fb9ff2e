# A beam on one vertical support only: it can rotate about it as a rigid body, so the static
# stiffness is singular or nearly so.  The run must stop at t = 0 with one message, exit 1.
name: unsupported-beam
bridge:
  girder: {E_Pa: 2.87e9, density_kg_m3: 2303}
  spans_m: [25.0]
  sections:
    - {x_m: 0, area_m2: 1.0, inertia_m4: 2.9}
  element_length_m: 0.5
  supports:
    - {x_m: 0, fix: [v]}
train:
  vehicle_types:
    - {name: P, kind: moving_force, force_N: 56407.5}
  consist: [{type: P, count: 1}]
  speed_m_s: 27.78
  start_x_m: 5.0
solver:
  dt_s: 1.0e-3
  t_end_s: 0.5
outputs:
  probes:
    - {name: bridge_midspan_disp, kind: bridge, x_m: 12.5, quantity: displacement}
