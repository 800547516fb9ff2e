# Regression baseline of small-system (tests/test_baselines.c compares a fresh run with it;
# `make baseline` rewrites it, and the commit that changes it says why).
# cases/small-system.yaml: the whole case
case: cases/small-system.yaml
overrides: []
exact:  # equal as printed
  complete: "true"
  model.dofs.bridge: "96"
  model.dofs.rail: "370"
  model.dofs.vehicles: "18"
  model.dofs.total: "484"
  model.elements.bridge: "32"
  model.elements.rail: "184"
  model.vehicles: "3"
  model.wheels: "12"
  model.nnz_matrix: "4930"
  solver.steps: "4367"
  solver.analyses: "19"
  solver.factorisations: "19"
  solver.refactorisations: "4349"
  solver.contact_resolves: "0"
  solver.steps_resolved: "0"
  solver.wheel_steps_out_of_contact: "0"
  solver.steps_contact_unsettled: "0"
  dynamic_amplification.static_positions: "196"
  checks.deck_acceleration.pass: "true"
  checks.wheel_unloading.pass: "true"
  checks.contact_loss.value: "0"
  checks.contact_loss.pass: "true"
  checks.car_body_acceleration.pass: "true"
  checks.sperling.pass: "true"
values:  # [stored, atol]: a fresh run passes if |fresh - stored| <= 1e-06 |stored| + atol
  probes.bridge_midspan_disp.max: [3.599375668e-03, 3.600e-09]
  probes.bridge_midspan_disp.min: [-9.659437413e-06, 3.599e-09]
  probes.bridge_midspan_disp.abs_max: [3.599375668e-03, 3.600e-09]
  probes.bridge_midspan_acc.max: [7.511323388e-02, 7.512e-08]
  probes.bridge_midspan_acc.min: [-6.716024935e-02, 7.512e-08]
  probes.bridge_midspan_acc.abs_max: [7.511323388e-02, 7.512e-08]
  probes.rail_transition_disp.max: [3.649775477e-03, 3.651e-09]
  probes.rail_transition_disp.min: [-1.143641625e-04, 3.650e-09]
  probes.rail_transition_disp.abs_max: [3.649775477e-03, 3.651e-09]
  probes.wheel1_force.max: [2.538548924e+05, 2.540e-01]
  probes.wheel1_force.min: [2.363956040e+05, 2.540e-01]
  probes.wheel1_force.abs_max: [2.538548924e+05, 2.540e-01]
  probes.wheel2_force.max: [2.536147375e+05, 2.537e-01]
  probes.wheel2_force.min: [2.371177781e+05, 2.537e-01]
  probes.wheel2_force.abs_max: [2.536147375e+05, 2.537e-01]
  probes.carbody_acc.max: [1.959029785e-01, 2.004e-07]
  probes.carbody_acc.min: [-2.003319626e-01, 2.004e-07]
  probes.carbody_acc.abs_max: [2.003319626e-01, 2.004e-07]
  deck_filter.f1_Hz: [6.46148, 1.646e-05]
  deck_filter.f3_Hz: [58.1536, 1.582e-04]
  deck_filter.cutoff_Hz: [58.1536, 1.582e-04]
  dynamic_amplification.spans.0.dynamic_m: [3.599375668e-03, 3.600e-09]
  dynamic_amplification.spans.0.static_m: [3.568327160e-03, 3.569e-09]
  dynamic_amplification.spans.0.daf: [1.008701, 2.009e-06]
  checks.deck_acceleration.value: [0.0747705862, 3.500e-06]
  checks.wheel_unloading.value: [0.0287388764, 6.001e-07]
  checks.car_body_acceleration.value: [0.22526907, 6.877e-06]
  checks.sperling.value: [2.11115809, 4.260e-06]
