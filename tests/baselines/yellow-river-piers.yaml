# Regression baseline of yellow-river-piers (tests/test_baselines.c compares a fresh run with it;
# `make baseline` rewrites it, and the commit that changes it says why).
# cases/yellow-river-piers.yaml: the first 7 s (the train on spans 1 and 2)
case: cases/yellow-river-piers.yaml
overrides: ["solver.t_end_s=7"]
exact:  # equal as printed
  complete: "true"
  model.dofs.bridge: "598"
  model.dofs.rail: "1810"
  model.dofs.vehicles: "180"
  model.dofs.total: "2588"
  model.elements.bridge: "201"
  model.elements.rail: "904"
  model.vehicles: "30"
  model.wheels: "120"
  model.nnz_matrix: "34372"
  solver.steps: "7000"
  solver.analyses: "31"
  solver.factorisations: "31"
  solver.refactorisations: "6970"
  solver.contact_resolves: "0"
  solver.steps_resolved: "0"
  solver.wheel_steps_out_of_contact: "0"
  solver.steps_contact_unsettled: "0"
  dynamic_amplification.static_positions: "183"
  checks.deck_acceleration.pass: "true"
  checks.wheel_unloading.pass: "true"
  checks.contact_loss.value: "0"
  checks.contact_loss.pass: "true"
  checks.car_body_acceleration.pass: "true"
  checks.sperling.pass: "true"
values:  # [stored, atol]: a fresh run passes if |fresh - stored| <= 1e-06 |stored| + atol
  probes.bridge_midspan_disp.max: [2.756815558e-06, 9.695e-09]
  probes.bridge_midspan_disp.min: [-9.695335286e-03, 9.696e-09]
  probes.bridge_midspan_disp.abs_max: [9.695335286e-03, 9.696e-09]
  probes.bridge_midspan_acc.max: [6.783451757e-02, 9.237e-08]
  probes.bridge_midspan_acc.min: [-9.236360714e-02, 9.237e-08]
  probes.bridge_midspan_acc.abs_max: [9.236360714e-02, 9.237e-08]
  probes.rail_transition_disp.max: [3.681521463e-03, 3.683e-09]
  probes.rail_transition_disp.min: [-1.209929778e-04, 3.682e-09]
  probes.rail_transition_disp.abs_max: [3.681521463e-03, 3.683e-09]
  probes.rail_transition_acc.max: [8.279688886e+00, 8.584e-06]
  probes.rail_transition_acc.min: [-8.583075344e+00, 8.584e-06]
  probes.rail_transition_acc.abs_max: [8.583075344e+00, 8.584e-06]
  probes.wheel1_force.max: [2.690905344e+05, 2.692e-01]
  probes.wheel1_force.min: [2.211349667e+05, 2.692e-01]
  probes.wheel1_force.abs_max: [2.690905344e+05, 2.692e-01]
  probes.wheel2_force.max: [2.692927936e+05, 2.694e-01]
  probes.wheel2_force.min: [2.198769890e+05, 2.694e-01]
  probes.wheel2_force.abs_max: [2.692927936e+05, 2.694e-01]
  probes.wheel3_force.max: [2.689372101e+05, 2.690e-01]
  probes.wheel3_force.min: [2.230972202e+05, 2.690e-01]
  probes.wheel3_force.abs_max: [2.689372101e+05, 2.690e-01]
  probes.wheel4_force.max: [2.691897590e+05, 2.693e-01]
  probes.wheel4_force.min: [2.256903111e+05, 2.693e-01]
  probes.wheel4_force.abs_max: [2.691897590e+05, 2.693e-01]
  probes.carbody_disp.max: [2.342747806e-01, 2.344e-07]
  probes.carbody_disp.min: [2.327188486e-01, 2.344e-07]
  probes.carbody_disp.abs_max: [2.342747806e-01, 2.344e-07]
  probes.carbody_acc.max: [7.240387524e-01, 7.241e-07]
  probes.carbody_acc.min: [-6.956356704e-01, 7.241e-07]
  probes.carbody_acc.abs_max: [7.240387524e-01, 7.241e-07]
  deck_filter.f1_Hz: [1.32052, 1.132e-05]
  deck_filter.f3_Hz: [2.33436, 1.233e-05]
  deck_filter.cutoff_Hz: [30, 1.000e+00]
  dynamic_amplification.spans.0.dynamic_m: [2.750784303e-02, 2.752e-08]
  dynamic_amplification.spans.0.static_m: [2.716909533e-02, 2.718e-08]
  dynamic_amplification.spans.0.daf: [1.012468, 2.012e-06]
  dynamic_amplification.spans.1.dynamic_m: [1.971156722e-04, 2.751e-08]
  dynamic_amplification.spans.1.static_m: [1.935136202e-04, 2.717e-08]
  dynamic_amplification.spans.1.daf: [1.018614, 2.019e-06]
  dynamic_amplification.spans.2.dynamic_m: [4.947960838e-04, 2.751e-08]
  dynamic_amplification.spans.2.static_m: [2.008398424e-04, 2.717e-08]
  dynamic_amplification.spans.2.daf: [2.463635, 3.464e-06]
  checks.deck_acceleration.value: [0.176158324, 3.501e-06]
  checks.wheel_unloading.value: [0.135504465, 6.010e-07]
  checks.car_body_acceleration.value: [0.538453668, 6.868e-06]
  checks.sperling.value: [1.92229983, 4.260e-06]
