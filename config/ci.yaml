# Reduced reproduction for CI (a few minutes on 2 cores): coarser lattices, smaller plates,
# fewer seeds, shorter drying. Every figure and the report are still made. Replaces
# config/config.yaml when passed with --configfile (the Snakefile does not merge the two).
results: results/ci
figures: results/ci/figures
report: results/ci/report.md
threads: 1
calibration:
  eps_v_final: 0.145
  w_final: 0.22
  first_crack_stress: 3700.0
  first_crack_w: 0.24
  air_entry_w: 0.21
  tensile_strength_ratio: 1.0
studies:
  free_bar:
    scene: config/scenes/free_bar.yaml
    seeds: 1
    set: {solver.tau_periods: 12, geometry.spacing: 0.004, geometry.length: 0.1, output.frames: 5}
  bar:
    scene: config/scenes/restrained_bar.yaml
    seeds: 2
    set: {solver.dt_safety: 0.3, solver.tau_periods: 3, solver.hold_periods: 0.1, solver.relax_periods: 1.0, geometry.length: 0.1}
    sweep:
      heterogeneity.random_ratio: [0.0, 0.05, 0.10, 0.30, 0.50]
  plate:
    scene: config/scenes/plate_3d.yaml
    seeds: 2
    set: {solver.dt_safety: 0.3, solver.tau_periods: 3, solver.hold_periods: 0.1, solver.relax_periods: 1.0, geometry.length: 0.06, geometry.width: 0.06}
  sizes:
    scene: config/scenes/plate_2d.yaml
    seeds: 2
    set: {solver.dt_safety: 0.3, solver.tau_periods: 3, solver.hold_periods: 0.1, solver.relax_periods: 1.0, geometry.length: 0.06, geometry.width: 0.06}
    sweep:
      geometry.spacing: [0.006, 0.003, 0.002]
  # "Add a sweep" worked example (README): the weak-bond factor kappa, in its reduced form.
  kappa:
    scene: config/scenes/restrained_bar.yaml
    seeds: 2
    set: {solver.dt_safety: 0.3, solver.tau_periods: 3, solver.hold_periods: 0.1, solver.relax_periods: 1.0, geometry.length: 0.1, heterogeneity.random_ratio: 0.1}
    sweep:
      heterogeneity.kappa: [0.6, 0.73, 0.9]
  se_tau:
    scene: config/scenes/restrained_bar.yaml
    seeds: 1
    set: {solver.dt_safety: 0.3, solver.relax_periods: 1.0, geometry.length: 0.1, heterogeneity.random_ratio: 0.1}
    sweep:
      solver.tau_periods: [3, 12]
  se_hold:
    scene: config/scenes/restrained_bar.yaml
    seeds: 1
    set: {solver.dt_safety: 0.3, solver.tau_periods: 3, solver.relax_periods: 1.0, geometry.length: 0.1, heterogeneity.random_ratio: 0.1}
    sweep:
      solver.hold_periods: [0.0, 0.5]
paper: {fig03: free_bar, fig08: free_bar, fig09: bar, fig10: plate, fig11: sizes}
extra: [kappa]
speed_error: {se_tau: max, se_hold: {study: se_tau, end: max}}
