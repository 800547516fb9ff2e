# Regression baseline of beam-sprung-mass (tests/test_baselines.c compares a fresh run with it;
# `make baseline` rewrites it, and the commit that changes it says why).
# cases/beam-sprung-mass.yaml: the whole case
case: cases/beam-sprung-mass.yaml
overrides: []
exact:  # equal as printed
  complete: "true"
  model.dofs.bridge: "150"
  model.dofs.rail: "0"
  model.dofs.vehicles: "1"
  model.dofs.total: "151"
  model.elements.bridge: "50"
  model.elements.rail: "0"
  model.vehicles: "1"
  model.wheels: "1"
  model.nnz_matrix: "1359"
  solver.steps: "900"
  solver.analyses: "5"
  solver.factorisations: "5"
  solver.refactorisations: "896"
  solver.contact_resolves: "0"
  solver.steps_resolved: "0"
  solver.wheel_steps_out_of_contact: "0"
  solver.steps_contact_unsettled: "0"
  dynamic_amplification.static_positions: "101"
  checks.deck_acceleration.pass: "true"
  checks.wheel_unloading.pass: "true"
  checks.contact_loss.value: "0"
  checks.contact_loss.pass: "true"
values:  # [stored, atol]: a fresh run passes if |fresh - stored| <= 1e-06 |stored| + atol
  probes.bridge_midspan_disp.max: [2.406890873e-03, 2.408e-09]
  probes.bridge_midspan_disp.min: [-1.643441655e-04, 2.407e-09]
  probes.bridge_midspan_disp.abs_max: [2.406890873e-03, 2.408e-09]
  probes.mass_acc.max: [1.420554328e-01, 1.481e-07]
  probes.mass_acc.min: [-1.480071561e-01, 1.481e-07]
  probes.mass_acc.abs_max: [1.480071561e-01, 1.481e-07]
  deck_filter.f1_Hz: [4.77785, 1.478e-05]
  deck_filter.f3_Hz: [43.0007, 1.430e-04]
  deck_filter.cutoff_Hz: [43.0007, 1.430e-04]
  dynamic_amplification.spans.0.dynamic_m: [2.413259370e-03, 2.414e-09]
  dynamic_amplification.spans.0.static_m: [2.206153599e-03, 2.207e-09]
  dynamic_amplification.spans.0.daf: [1.093876, 2.094e-06]
  checks.deck_acceleration.value: [0.350087201, 3.501e-06]
  checks.wheel_unloading.value: [0.0144806761, 6.001e-07]
