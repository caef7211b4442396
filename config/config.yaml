# Full reproduction of the paper (Figs 3, 8-11, claims C1-C7). Units: SI (m, Pa, s).
# Every key is explained in config/README.md; the schema is config/schemas/config.schema.yaml.
results: results          # folder for runs, metrics, datasets and the calibration
figures: paper/figures    # where fig03 ... fig11 (PDF and PNG) go
report: paper/report.md   # the report; claims.csv is written beside it
threads: 1                # OpenMP threads per simulation (run jobs in parallel instead)

# Anchors for the parameters the paper does not give; the `calibrate` rule turns them into
# material.E, material.air_entry_stress, material.tensile_strength, heterogeneity.kappa, drying.w0.
calibration:
  eps_v_final: 0.145          # paper Fig 3 / section 3.1: volumetric strain at the end of drying
  w_final: 0.22               # paper section 3.1: w_f = 22 %
  first_crack_stress: 3700.0  # Pa, tension at the first crack, restrained test (Hu, Peron, Hueckel, Laloui 2006)
  first_crack_w: 0.24         # water content of the first crack in that test (Hu et al. 2006)
  air_entry_w: 0.21           # bulk air entry below w_f; w still above 20 % at air entry (Hu et al. 2008)
  tensile_strength_ratio: 1.0 # sigma_t* / first_crack_stress (assumption: the measured stress is the strength)

# The crack studies' numerical scheme, stated once and merged into every study (a study's `set:`
# and swept values win). These are the cheapest settings within tolerance on the
# speed-against-error front (se_* studies below; the report's section "Speed against error: the
# defaults" shows the numbers): dry in 3 fundamental periods T1 = 2 L / c, hold the drying for
# 0.1 T1 after each spring failure, relax 1.2 T1, step at 0.3 of the stability limit (0.5 changes
# the crack count by 11 %). Durations in T1 are physical time: the same for every spacing and step.
numerics:
  solver.dt_safety: 0.3
  solver.tau_periods: 3
  solver.hold_periods: 0.1
  solver.relax_periods: 1.2

# Settings of the crack-network analysis (dlsm.analysis.crack_network: opening threshold, pixel
# size, closing, pruning and merging lengths, T/Y angle). Empty: its documented defaults
# (docs/crack-metrics.md), fixed before the data were seen; a key set here overrides one.
crack_network: {}

# Studies: a base scene, scene overrides (`set`), a sweep (lists, product) or a `table` of
# parameter rows, and seeds (a count or a list). One simulation per (point, seed).
studies:
  free_bar:                   # Figs 3 and 8
    scene: config/scenes/free_bar.yaml
    seeds: 3
    # a drying curve with no cracks: nothing to hold, dt-insensitive; dries slowly instead
    set: {solver.tau_periods: 12, solver.dt_safety: 0.5, solver.hold_periods: 0.0, solver.relax_periods: null, output.frames: 30}
  bar:                        # Fig 9: random ratio sweep on the notched (constrained) bar
    scene: config/scenes/restrained_bar.yaml
    seeds: 10
    sweep:
      heterogeneity.random_ratio: [0.0, 0.05, 0.10, 0.30, 0.50]
  plate:                      # Fig 10: 3D plate in its mould, r = 10 %, four runs as in the paper
    scene: config/scenes/plate_3d.yaml
    seeds: 4
  sizes:                      # Fig 11: particle size sweep on the plate (2D plan view). Five seeds:
    scene: config/scenes/plate_2d.yaml   # Page's trend test over 4 spacings gives p = 1.3e-7 when all five
    seeds: 5                             # agree (C6 is not testable; d = 1 mm costs 86 % of the study)
    sweep:
      geometry.spacing: [0.006, 0.003, 0.002, 0.001]

  # Controls (random ratio r = 0) of the plate scenes: the same scenes, packings and seeds with no
  # weak water bonds, so the effect of the heterogeneity is read against no heterogeneity (the bar's
  # control is the r = 0 point of its own sweep). One seed each: C2 asks whether r = 0 cracks at
  # all, which one cracking run refutes (seed 1 pairs with the first run of its figure).
  plate_r0:                   # control of Fig 10
    scene: config/scenes/plate_3d.yaml
    seeds: 1
    set: {heterogeneity.random_ratio: 0.0}
  # The paper's second plate (300 x 300 x 12 mm), at d = 3 mm so that four particle layers
  # resolve its thickness (the 4 mm plate has two at d = 2 mm; four would need d = 1 mm, about 16
  # times the cost), with its control.
  plate_12mm:
    scene: config/scenes/plate_3d.yaml
    seeds: 4
    set: {geometry.thickness: 0.012, geometry.spacing: 0.003}
  plate_12mm_r0:
    scene: config/scenes/plate_3d.yaml
    seeds: 1
    set: {geometry.thickness: 0.012, geometry.spacing: 0.003, heterogeneity.random_ratio: 0.0}
  sizes_r0:                   # control of Fig 11, at every spacing
    scene: config/scenes/plate_2d.yaml
    seeds: 1
    set: {heterogeneity.random_ratio: 0.0}
    sweep:
      geometry.spacing: [0.006, 0.003, 0.002, 0.001]

  # Crack directions against the packing (issue 16 item 4): Fig 11's plate, 150 x 150 mm at
  # d = 2 mm, on the regular (hexagonal, jittered as in Fig 11) and the irregular packing
  # (Poisson-disk particles, Delaunay bonds, springs from the patch test), same seeds, both at
  # nu = 0.25 (the irregular packing reaches at most nu = 0.29 with k_s >= 0, so Fig 11's 0.3 is
  # out of its reach). A quarter of the plate: on the whole one an irregular run takes 10 min (its
  # failures come one by one, so the drying is held 4 times longer than on the lattice).
  packing:
    scene: config/scenes/plate_2d.yaml
    seeds: 6
    set: {geometry.spacing: 0.002, geometry.length: 0.15, geometry.width: 0.15, material.nu: 0.25}
    table:
      - {packing.kind: regular, packing.jitter: 0.05}
      - {packing.kind: irregular, packing.jitter: 0.0}

  # Fig 11 a second time, in the fracture-energy law (issue 16): the particle spacing stays at
  # d = 2 mm (resolution) and the physical length of the heterogeneity, the correlation length
  # of the weak bonds' random field, is swept in its place (G_f as in the convergence study).
  sizes_law:
    scene: config/scenes/plate_2d.yaml
    seeds: 4
    set: {geometry.spacing: 0.002, material.failure_law: softening, material.fracture_energy: 1.0}
    sweep:
      heterogeneity.correlation_length: [0.004, 0.008, 0.016, 0.032]

  # The experiments' boundary conditions that the paper does not give (issue 17 item 2), varied:
  # friction and adhesion of the bar's soil on the mould floor between the notches (Peron et al.
  # 2009 describe a notched base; the scene's default lets the soil slide freely there), from 0
  # to 1 kPa (self-weight alone gives rho g h = 228 Pa of normal stress at h = 12 mm, so Coulomb
  # friction with mu = 0.3-0.5 gives 70-115 Pa; the rest is adhesion), and the adhesion of the
  # plate to its mould walls (the scene's default: 1 MPa, perfectly bonded) from 100 Pa.
  bar_friction:
    scene: config/scenes/restrained_bar.yaml
    seeds: 5
    set: {heterogeneity.random_ratio: 0.10, restraint.base.friction.stiffness: 2.0e+6, restraint.base.friction.strength: 0.0}
    sweep:
      restraint.base.friction.strength: [0.0, 100.0, 300.0, 1000.0]
  # A thickness series at one particle spacing (claim C9, against drying experiments): a smaller
  # plate (100 x 100 mm, the 3D plate's mould) at h = 4, 8, 12 and 16 mm, all at d = 2 mm (2 to 8
  # particle layers), so that the exponent of the cell area does not carry the spacing's effect
  # (the paper's two plates differ in both), with one r = 0 control per thickness (C2).
  thickness:
    scene: config/scenes/plate_3d.yaml
    seeds: 4
    set: {geometry.length: 0.1, geometry.width: 0.1, geometry.spacing: 0.002}
    sweep:
      geometry.thickness: [0.004, 0.008, 0.012, 0.016]
  thickness_process:          # the thickness series with the field and the air-entry distribution; each
    scene: config/scenes/plate_3d.yaml   # plate dries for five time constants of its own exchange
    seeds: 4
    set: {geometry.length: 0.1, geometry.width: 0.1, geometry.spacing: 0.002, heterogeneity.air_entry: van_genuchten, heterogeneity.correlation_length: 0.01,
          drying.field.diffusivity: 9.0e-8, drying.field.evaporation_rate: 2.3e-8, drying.field.crack_faces: true}
    table:
      - {geometry.thickness: 0.004, drying.field.duration: 126000.0}
      - {geometry.thickness: 0.008, drying.field.duration: 252000.0}
      - {geometry.thickness: 0.012, drying.field.duration: 378000.0}
      - {geometry.thickness: 0.016, drying.field.duration: 504000.0}
  # The same series for each ingredient alone and for the full model (the drying-process issue's
  # item 7): the field alone (two-valued air entry), the air-entry distribution alone (uniform
  # drying), and field, distribution and the softening law; seeds and durations as above.
  thickness_field:
    scene: config/scenes/plate_3d.yaml
    seeds: 4
    set: {geometry.length: 0.1, geometry.width: 0.1, geometry.spacing: 0.002,
          drying.field.diffusivity: 9.0e-8, drying.field.evaporation_rate: 2.3e-8, drying.field.crack_faces: true}
    table:
      - {geometry.thickness: 0.004, drying.field.duration: 126000.0}
      - {geometry.thickness: 0.008, drying.field.duration: 252000.0}
      - {geometry.thickness: 0.012, drying.field.duration: 378000.0}
      - {geometry.thickness: 0.016, drying.field.duration: 504000.0}
  thickness_distribution:
    scene: config/scenes/plate_3d.yaml
    seeds: 4
    set: {geometry.length: 0.1, geometry.width: 0.1, geometry.spacing: 0.002, heterogeneity.air_entry: van_genuchten, heterogeneity.correlation_length: 0.01}
    sweep:
      geometry.thickness: [0.004, 0.008, 0.012, 0.016]
  thickness_both_soft:
    scene: config/scenes/plate_3d.yaml
    seeds: 4
    set: {geometry.length: 0.1, geometry.width: 0.1, geometry.spacing: 0.002, heterogeneity.air_entry: van_genuchten, heterogeneity.correlation_length: 0.01,
          drying.field.diffusivity: 9.0e-8, drying.field.evaporation_rate: 2.3e-8, drying.field.crack_faces: true,
          material.failure_law: softening, material.fracture_energy: 1.0}
    table:
      - {geometry.thickness: 0.004, drying.field.duration: 126000.0}
      - {geometry.thickness: 0.008, drying.field.duration: 252000.0}
      - {geometry.thickness: 0.012, drying.field.duration: 378000.0}
      - {geometry.thickness: 0.016, drying.field.duration: 504000.0}
  thickness_suction:          # the distribution with the retention curve's suction, uniform drying:
    scene: config/scenes/plate_3d.yaml   # the 3D twin of process_suction (C9 for the curve's row)
    seeds: 4
    set: {geometry.length: 0.1, geometry.width: 0.1, geometry.spacing: 0.002, heterogeneity.air_entry: van_genuchten, heterogeneity.correlation_length: 0.01,
          heterogeneity.suction: retention_curve}
    sweep:
      geometry.thickness: [0.004, 0.008, 0.012, 0.016]
  thickness_full:             # the full model: field, distribution, the softening law and the suction of
    scene: config/scenes/plate_3d.yaml   # the retention curve (heterogeneity.suction, docs/model.md)
    seeds: 4
    set: {geometry.length: 0.1, geometry.width: 0.1, geometry.spacing: 0.002, heterogeneity.air_entry: van_genuchten, heterogeneity.correlation_length: 0.01,
          heterogeneity.suction: retention_curve,
          drying.field.diffusivity: 9.0e-8, drying.field.evaporation_rate: 2.3e-8, drying.field.crack_faces: true,
          material.failure_law: softening, material.fracture_energy: 1.0}
    table:
      - {geometry.thickness: 0.004, drying.field.duration: 126000.0}
      - {geometry.thickness: 0.008, drying.field.duration: 252000.0}
      - {geometry.thickness: 0.012, drying.field.duration: 378000.0}
      - {geometry.thickness: 0.016, drying.field.duration: 504000.0}
  thickness_r0:
    scene: config/scenes/plate_3d.yaml
    seeds: 1
    set: {geometry.length: 0.1, geometry.width: 0.1, geometry.spacing: 0.002, heterogeneity.random_ratio: 0.0}
    sweep:
      geometry.thickness: [0.004, 0.008, 0.012, 0.016]

  # Drying as a process (section drying_process; process_paper is also the stages study of claims
  # C10-C12: Fig 11's plate with 61 frames of the displacement on the drying clock, 60 samples so
  # that every frame has its sample's water content). The field's constants: D = 9e-8 m^2/s, the
  # consolidation coefficient k E_oed / gamma_w of a silt (k = 0.06 cm/day, assumed: a hundredth
  # of Carsel and Parrish's 1988 silt mean; E_oed from the calibrated E); E0 = 2.3e-8 m/s (2 mm/day, an assumed laboratory
  # evaporation rate); T = 126,000 s, five time constants of the 4 mm plate's linear exchange.
  process_paper:
    scene: config/scenes/plate_2d.yaml
    seeds: 6
    set: {geometry.spacing: 0.003, output.samples: 60, output.frames: 61}
  process_r0:
    scene: config/scenes/plate_2d.yaml
    seeds: 1
    set: {geometry.spacing: 0.003, heterogeneity.random_ratio: 0.0, output.samples: 60, output.frames: 61}
  process_field:
    scene: config/scenes/plate_2d.yaml
    seeds: 6
    set: {geometry.spacing: 0.003, output.samples: 60, output.frames: 61, drying.field.diffusivity: 9.0e-8, drying.field.evaporation_rate: 2.3e-8,
          drying.field.duration: 126000.0, drying.field.crack_faces: true}
  process_distribution:
    scene: config/scenes/plate_2d.yaml
    seeds: 6
    set: {geometry.spacing: 0.003, output.samples: 60, output.frames: 61, heterogeneity.air_entry: van_genuchten, heterogeneity.correlation_length: 0.01}
  process_distribution_white:   # the control of the draw's correlation: white noise at the bond scale
    scene: config/scenes/plate_2d.yaml
    seeds: 6
    set: {geometry.spacing: 0.003, output.samples: 60, output.frames: 61, heterogeneity.air_entry: van_genuchten}
  process_both:
    scene: config/scenes/plate_2d.yaml
    seeds: 6
    set: {geometry.spacing: 0.003, output.samples: 60, output.frames: 61, heterogeneity.air_entry: van_genuchten, heterogeneity.correlation_length: 0.01, drying.field.diffusivity: 9.0e-8,
          drying.field.evaporation_rate: 2.3e-8, drying.field.duration: 126000.0, drying.field.crack_faces: true}
  process_both_soft:
    scene: config/scenes/plate_2d.yaml
    seeds: 6
    set: {geometry.spacing: 0.003, output.samples: 60, output.frames: 61, heterogeneity.air_entry: van_genuchten, heterogeneity.correlation_length: 0.01, drying.field.diffusivity: 9.0e-8,
          drying.field.evaporation_rate: 2.3e-8, drying.field.duration: 126000.0, drying.field.crack_faces: true,
          material.failure_law: softening, material.fracture_energy: 1.0}
  # The retention curve's suction (heterogeneity.suction: retention_curve): the air-entry test reads the
  # van Genuchten curve's suction at each particle's water content, the curve the distribution is drawn
  # from (n = 1.37, w_r from the calibrated air entry); alone with the distribution (uniform drying),
  # and in the full model with the field and the softening law.
  process_suction:
    scene: config/scenes/plate_2d.yaml
    seeds: 6
    set: {geometry.spacing: 0.003, output.samples: 60, output.frames: 61, heterogeneity.air_entry: van_genuchten, heterogeneity.correlation_length: 0.01,
          heterogeneity.suction: retention_curve}
  process_full:
    scene: config/scenes/plate_2d.yaml
    seeds: 6
    set: {geometry.spacing: 0.003, output.samples: 60, output.frames: 61, heterogeneity.air_entry: van_genuchten, heterogeneity.correlation_length: 0.01,
          heterogeneity.suction: retention_curve, drying.field.diffusivity: 9.0e-8,
          drying.field.evaporation_rate: 2.3e-8, drying.field.duration: 126000.0, drying.field.crack_faces: true,
          material.failure_law: softening, material.fracture_energy: 1.0}

  plate_walls:
    scene: config/scenes/plate_2d.yaml
    seeds: 6
    set: {geometry.spacing: 0.003}
    sweep:
      restraint.walls.strength: [100.0, 1000.0, 10000.0, 1.0e+6]

  kappa:                      # "Add a sweep" example: the weak-bond air-entry factor kappa
    scene: config/scenes/restrained_bar.yaml
    seeds: 5
    set: {heterogeneity.random_ratio: 0.10}
    sweep:
      heterogeneity.kappa: [0.6, 0.73, 0.9]

  # Speed against error (numerical knobs on the bar at r = 10 %). Durations are in fundamental
  # periods T1 = 2 L / c of the longest side (T1 = 844 steps of the 2 mm bar at dt_safety 0.5,
  # about 1,400 at 0.3).
  se_tau:                     # drying duration tau: how slow must the drying be to be quasi-static?
    scene: config/scenes/restrained_bar.yaml
    seeds: 10
    set: {solver.hold_periods: 0.0, heterogeneity.random_ratio: 0.10}   # plain drying, no hold
    sweep:
      solver.tau_periods: [3, 6, 12, 24, 48, 96]
  se_hold:                    # adaptive: hold the drying after each spring failure, at tau = 3 T1
    scene: config/scenes/restrained_bar.yaml
    seeds: 10
    set: {heterogeneity.random_ratio: 0.10}
    sweep:
      solver.hold_periods: [0.0, 0.1, 0.25, 0.5, 1.0]
  se_dt:                      # time-step safety factor (fraction of 2 / omega_max), tau fixed
    scene: config/scenes/restrained_bar.yaml
    seeds: 20
    set: {heterogeneity.random_ratio: 0.10}
    sweep:
      solver.dt_safety: [0.15, 0.3, 0.5, 0.8]
  se_damping:                 # fraction of critical damping of the fundamental mode
    scene: config/scenes/restrained_bar.yaml
    seeds: 10
    set: {heterogeneity.random_ratio: 0.10}
    sweep:
      solver.damping_ratio: [0.1, 0.25, 0.5, 1.0, 2.0]
  se_spacing:                 # particle spacing d (the bar's resolution)
    scene: config/scenes/restrained_bar.yaml
    seeds: 3
    set: {heterogeneity.random_ratio: 0.10}
    sweep:
      geometry.spacing: [0.004, 0.003, 0.002, 0.0015, 0.001]

  # A quasi-static reference that does not share the damping knob: the slowest drying of se_tau
  # (96 T1, no hold) at four dampings. If the crack statistics there do not depend on zeta, the
  # knob studies' reference (se_tau's slowest drying at zeta = 0.5) is not circular; if they do,
  # the report says by how much (section "Is the drying quasi-static?").
  qs_damping:
    scene: config/scenes/restrained_bar.yaml
    seeds: 5
    set: {heterogeneity.random_ratio: 0.10, solver.tau_periods: 96, solver.hold_periods: 0.0}
    sweep:
      solver.damping_ratio: [0.25, 0.5, 1.0, 2.0]

  # Convergence (mesh objectivity, claim C8): the bar and a 100 mm plate at five d, 4 to 1 mm, in
  # the fracture-energy law with a physical heterogeneity length (softening, G_f = 1 J/m^2,
  # weak bonds from a random field with a 10 mm correlation length) and in paper mode (brittle
  # springs, bond-scale white noise), same seeds. G_f = 1 J/m^2 is an assumption (no measurement
  # for this soil; 7 x what the brittle rule dissipates at d = 2 mm); any G_f above the snap-back
  # limit at the coarsest d (0.58 J/m^2 at 4 mm) keeps the law objective.
  conv_bar:
    scene: config/scenes/restrained_bar.yaml
    seeds: 8
    set: {heterogeneity.random_ratio: 0.10, material.failure_law: softening, material.fracture_energy: 1.0,
          heterogeneity.correlation_length: 0.01}
    sweep:
      geometry.spacing: [0.004, 0.002828, 0.002, 0.001414, 0.001]
  conv_bar_paper:
    scene: config/scenes/restrained_bar.yaml
    seeds: 8
    set: {heterogeneity.random_ratio: 0.10}
    sweep:
      geometry.spacing: [0.004, 0.002828, 0.002, 0.001414, 0.001]
  conv_plate:
    scene: config/scenes/plate_2d.yaml
    seeds: 8
    set: {geometry.length: 0.1, geometry.width: 0.1, material.failure_law: softening,
          material.fracture_energy: 1.0, heterogeneity.correlation_length: 0.01}
    sweep:
      geometry.spacing: [0.004, 0.002828, 0.002, 0.001414, 0.001]
  conv_plate_paper:
    scene: config/scenes/plate_2d.yaml
    seeds: 8
    set: {geometry.length: 0.1, geometry.width: 0.1}
    sweep:
      geometry.spacing: [0.004, 0.002828, 0.002, 0.001414, 0.001]
  # C8's controls (reported beside the law, not decided on): the law with air entry off (an
  # air-entry stress no bond reaches, so only springs could fail; two seeds: whether anything
  # cracks at any d), and the law in the drying-process model (the moisture field and the van
  # Genuchten air entry on the random field's ranks).
  conv_plate_no_air_entry:
    scene: config/scenes/plate_2d.yaml
    seeds: 2
    set: {geometry.length: 0.1, geometry.width: 0.1, material.failure_law: softening,
          material.fracture_energy: 1.0, heterogeneity.correlation_length: 0.01, material.air_entry_stress: 1.0e+12}
    sweep:
      geometry.spacing: [0.004, 0.002828, 0.002, 0.001414, 0.001]
  conv_plate_process:
    scene: config/scenes/plate_2d.yaml
    seeds: 8
    set: {geometry.length: 0.1, geometry.width: 0.1, material.failure_law: softening,
          material.fracture_energy: 1.0, heterogeneity.correlation_length: 0.01, heterogeneity.air_entry: van_genuchten,
          drying.field.diffusivity: 9.0e-8, drying.field.evaporation_rate: 2.3e-8, drying.field.duration: 126000.0,
          drying.field.crack_faces: true}
    sweep:
      geometry.spacing: [0.004, 0.002828, 0.002, 0.001414, 0.001]

# Which study feeds which paper figure.
paper:
  fig03: free_bar
  fig08: free_bar
  fig09: bar
  fig10: plate
  fig11: sizes

# The r = 0 control study of each crack figure whose study has no r = 0 point of its own (C2 per
# scene; the report sets each control beside its figure's runs).
controls:
  fig10: plate_r0
  fig11: sizes_r0

# The air-entry margin of every crack scene (claim C2's diagnostic): each r = 0 sweep point of these
# studies run with failure off; its peak effective strain over air entry, in the report.
air_entry_margin: [bar, plate_r0, plate_12mm_r0, sizes_r0]

# Crack directions against the packing (figure orientation, paper/orientation.csv): the lattice
# harmonic of the crack directions in these studies; packing_study's regular and irregular
# packings are compared.
orientation:
  studies: [packing, sizes, plate]
  packing_study: packing

# Boundary conditions the paper does not give (report section "Boundary conditions the paper
# does not give", figure boundary_conditions): each study's trend of these metrics along its one
# swept restraint parameter, by Page's trend test over seeds.
boundary_conditions:
  - {study: bar_friction, metrics: [graph_n_cracks, net_n_segments, net_n_cells, first_crack_offset_from_middle]}
  - {study: plate_walls, metrics: [first_crack_corner_distance, net_n_cells, net_n_junctions]}

# Fig 11 twice (report section "Particle size: resolution or physics?"): the crack statistics'
# trend against the spacing d in paper mode (`paper`, swept in geometry.spacing) and against the
# heterogeneity's correlation length in the fracture-energy law (`law`), each by Page's trend
# test over seeds.
particle_size:
  paper: sizes
  law: sizes_law
  metrics: [net_density_per_m, net_n_cells, net_mean_cell_area_m2]

# The thickness series (claim C9, cell area against layer thickness, against drying experiments):
# the same plate at increasing geometry.thickness (one spacing), with its r = 0 control (which joins C2).
thickness_series:
  - {study: thickness, control: thickness_r0}

# Further crack scenes whose r = 0 control joins C2: the paper's 12 mm plate (Fig 10's second
# plate, at d = 3 mm), no longer part of the thickness series since its spacing differs.
scene_controls:
  - {study: plate_12mm, control: plate_12mm_r0}

# Comparisons with drying experiments (claims C10-C12; the references in config/experiments/):
# `stages` has displacement frames over the drying, so the crack network is measured at each
# stage (crack intensity factor, junctions and length against water content, Tang et al. 2011)
# and its final junctions are typed (Goehring et al. 2010); `junction_control` sets the
# junctions of the regular beside the irregular packing (the lattice's own angles).
experiments:
  stages: process_paper
  junction_control: packing

# The decision rules of the claims (dlsm.analysis.study.claims.DEFAULTS; docs/claims.md): metrics
# and thresholds, fixed here before the data were seen. Empty: the documented defaults; a key set
# here overrides one (a test changes a threshold and sees the verdict change).
claims: {}

# Extra sweeps: studies whose crack statistics get a trend figure sweep_<study> in the report.
extra: [kappa]

# The report's sections after the figures, in this order; each is written by the rule that
# computes its numbers (a study's figure rule, or report_section; dlsm.analysis.present.sections),
# and one is left out when the config block it belongs to (speed_error for cost and
# simplifications, else its own name) is not set.
report_sections: [speed_error, quasi_static, cost, convergence, particle_size, boundary_conditions, orientation,
                  air_entry_margin, simplifications, drying_process]

# Replication on fresh seeds: every study a claim decides on gets a twin <study>_fresh whose seeds
# are its own plus seed_offset; the claims are decided again on the twins (paper/claims_fresh_seeds.csv,
# the report's column "on fresh seeds"). Not twinned: sizes and plate_12mm (C6 is not testable
# here; the 12 mm plate enters a claim only through its control, C2).
replication:
  seed_offset: 1000
  studies: [free_bar, bar, plate, plate_r0, sizes_r0, plate_12mm_r0, conv_bar, conv_bar_paper,
            conv_plate, conv_plate_paper, thickness, thickness_r0, process_paper, packing]

# Drying as a process (docs/model.md): Fig 11's 2D plate at d = 3 mm in paper mode, with the
# moisture field, with the air-entry distribution, with both, and with both and the softening
# law; `goal` is the issue's target for the full model's avalanche share, fixed before the runs.
# Six seeds each: C10's sign test needs at least five cracked runs to reach p < 0.05.
drying_process:
  variants: {paper: process_paper, paper_r0: process_r0, field: process_field,
             distribution: process_distribution, distribution_white: process_distribution_white,
             both: process_both, both_softening: process_both_soft, suction: process_suction, full: process_full}
  metrics: [avalanche_share, avalanche_share_window, seq_stem_youngest_share, seq_T_share_early, seq_T_share_late,
            net_n_segments, net_n_cells, net_cif]
  thickness: {paper: thickness, field: thickness_field, distribution: thickness_distribution,
              both: thickness_process, both_softening: thickness_both_soft, suction: thickness_suction,
              full: thickness_full}
  goal: 0.2

# The quasi-static check: crack statistics of `study` (swept in damping at the slowest drying)
# must agree across the damping values within `tolerance` (relative, of their mean over zeta).
# `usable_max`: the largest damping the crack studies can use (zeta <= 1: the fundamental mode is
# not overdamped), whose spread and the default's deviation are reported apart, so that one
# level outside the range does not drag the mean (set 2026-12-24, after the spread was seen).
quasi_static:
  study: qs_damping
  tolerance: 0.05
  metrics: [net_n_segments, net_density_per_m]
  usable_max: 1.0

# The convergence study (figure convergence, claim C8): per scene the study in the fracture-energy
# law and its paper-mode twin, swept in geometry.spacing, and optionally controls beside them
# (no_air_entry, process: reported, not decided). C8 holds when every metric of the law changes by
# at most `tolerance` (relative) between the two finest spacings in every scene.
convergence:
  scenes:
    bar: {law: conv_bar, paper: conv_bar_paper}
    plate: {law: conv_plate, paper: conv_plate_paper, no_air_entry: conv_plate_no_air_entry, process: conv_plate_process}
  metrics: [net_density_per_m, net_n_segments, net_cif, net_mean_width_m, dissipated_per_crack_area_J_m2]
  tolerance: 0.10

# Knob studies of the speed-against-error figure and each one's reference: the finest end of its
# own sweep, or the slowest drying of se_tau (the quasi-static reference of the time knobs).
speed_error:
  se_tau: max
  se_hold: {study: se_tau, end: max}
  se_dt: min
  se_damping: {study: se_tau, end: max}
  se_spacing: min
