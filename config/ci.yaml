# Reduced reproduction for CI (a few minutes on 2 cores): coarser lattices, smaller plates, fewer
# seeds and studies. Every paper figure, the speed-against-error table and the report are still
# made. This file is merged over config/config.yaml (Snakemake merges a --configfile into the
# Snakefile's config: mappings key by key, lists replaced), so it states only where it departs;
# the calibration anchors, the paper figures' studies and the numerical scheme come from there.
results: results/ci
figures: results/ci/figures
report: results/ci/report.md

numerics: {solver.relax_periods: 1.0}   # a shorter relaxation after the drying (full: 1.2 T1)

# The studies CI runs (the other speed-against-error studies are left to the full run).
only_studies: [free_bar, bar, plate, sizes, plate_r0, sizes_r0, plate_12mm, plate_12mm_r0, kappa, se_tau,
               se_hold, qs_damping, conv_bar, conv_bar_paper, conv_plate, conv_plate_paper, packing,
               sizes_law, bar_friction, plate_walls, thickness, thickness_r0, process_paper]

studies:
  free_bar: {seeds: 1, set: {geometry.spacing: 0.004, geometry.length: 0.1, output.frames: 5}}
  bar: {seeds: 2, set: {geometry.length: 0.1}}
  plate: {seeds: 2, set: {geometry.length: 0.06, geometry.width: 0.06}}
  sizes:
    seeds: 2
    set: {geometry.length: 0.06, geometry.width: 0.06}
    sweep: {geometry.spacing: [0.006, 0.003, 0.002]}
  plate_r0: {seeds: 1, set: {geometry.length: 0.06, geometry.width: 0.06}}
  plate_12mm: {seeds: 2, set: {geometry.length: 0.06, geometry.width: 0.06}}
  plate_12mm_r0: {seeds: 1, set: {geometry.length: 0.06, geometry.width: 0.06}}
  sizes_r0:
    seeds: 1
    set: {geometry.length: 0.06, geometry.width: 0.06}
    sweep: {geometry.spacing: [0.006, 0.003, 0.002]}
  packing: {seeds: 1, set: {geometry.length: 0.06, geometry.width: 0.06}}
  bar_friction: {seeds: 1, set: {geometry.length: 0.1}, sweep: {restraint.base.friction.strength: [0.0, 300.0, 1000.0]}}
  plate_walls: {seeds: 1, set: {geometry.length: 0.06, geometry.width: 0.06}, sweep: {restraint.walls.strength: [100.0, 10000.0, 1.0e+6]}}
  thickness: {seeds: 2, set: {geometry.length: 0.04, geometry.width: 0.04}, sweep: {geometry.thickness: [0.004, 0.008]}}
  thickness_r0: {seeds: 1, set: {geometry.length: 0.04, geometry.width: 0.04}, sweep: {geometry.thickness: [0.004]}}
  process_paper: {seeds: 2, set: {geometry.length: 0.06, geometry.width: 0.06, output.samples: 10, output.frames: 11}}
  sizes_law:
    seeds: 1
    set: {geometry.length: 0.06, geometry.width: 0.06}
    sweep: {heterogeneity.correlation_length: [0.004, 0.008, 0.016]}
  kappa: {seeds: 2, set: {geometry.length: 0.1}}
  se_tau:
    seeds: 1
    set: {geometry.length: 0.1}
    sweep: {solver.tau_periods: [3, 12]}
  se_hold:
    seeds: 1
    set: {geometry.length: 0.1}
    sweep: {solver.hold_periods: [0.0, 0.5]}
  qs_damping:                 # the damping check at CI's slowest drying
    seeds: 1
    set: {geometry.length: 0.1, solver.tau_periods: 12}
    sweep: {solver.damping_ratio: [0.25, 2.0]}
  conv_bar: {seeds: 1, set: {geometry.length: 0.1}, sweep: {geometry.spacing: [0.004, 0.002]}}
  conv_bar_paper: {seeds: 1, set: {geometry.length: 0.1}, sweep: {geometry.spacing: [0.004, 0.002]}}
  conv_plate: {seeds: 1, set: {geometry.length: 0.04, geometry.width: 0.04}, sweep: {geometry.spacing: [0.004, 0.002]}}
  conv_plate_paper: {seeds: 1, set: {geometry.length: 0.04, geometry.width: 0.04}, sweep: {geometry.spacing: [0.004, 0.002]}}

# The claims again on fresh seeds, for the two cheapest claim studies (the machinery, in seconds).
replication: {seed_offset: 1000, studies: [free_bar, bar]}
