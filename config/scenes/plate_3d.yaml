# Paper Fig 10: crack pattern test, 300 x 300 x 4 mm plate in a mould (base + walls), 3D, r = 10 %.
name: plate_3d
seed: 1
geometry: {model: 3d, length: 0.300, width: 0.300, thickness: 0.004, spacing: 0.002}
packing: {jitter: 0.2}   # 0.05 d leaves cracks on the lattice diagonals (measured)
material:
  E: 95528.54603823538       # Pa; this and the values marked (cal) are the `calibrate` rule's output
  nu: 0.2                  # 3D with the DLSM shear spring (k_s = k_n / 6); above 1/4 k_s < 0 is refused (docs/model.md)
  density: 1936.0
  air_entry_stress: 5072.378314883568  # Pa, sigma_s* (eq 12) (cal)
  tensile_strength: 3700.0   # Pa, sigma_t* (eq 13) (cal)
drying: {law: exponential, eps_v_final: 0.145, a: exact, w0: 0.31870050279450174, w_final: 0.22}
heterogeneity: {random_ratio: 0.10, kappa: 0.7294408599499207}   # kappa (cal)
restraint:
  base: {region: all, stiffness: 2.0e6, strength: 500.0}
  walls: {stiffness: 1.0e9, strength: 1.0e6}
solver: {steps: 20000, relax_steps: 2000}
output: {samples: 50, frames: 2}
