# Paper Fig 9: constrained (notched-base) drying of a 295 x 49 mm bar, 2D plan view, h = 12 mm.
name: restrained_bar
seed: 1
geometry: {model: 2d, length: 0.295, width: 0.049, thickness: 0.012, spacing: 0.002}
packing: {jitter: 0.05}
material:
  E: 95528.54603823538       # Pa; this and the values marked (cal) are the `calibrate` rule's output
  nu: 0.3
  density: 1936.0
  formulation: plane_stress
  air_entry_stress: 5072.378314883568  # Pa, sigma_s* (eq 12) (cal)
  tensile_strength: 3700.0   # Pa, sigma_t* (eq 13) (cal)
drying: {law: exponential, eps_v_final: 0.145, a: exact, w0: 0.31870050279450174, w_final: 0.22}
heterogeneity: {random_ratio: 0.10, kappa: 0.7294408599499207}   # kappa (cal)
restraint:
  # Notches across the width lock the longitudinal displacement only (the soil slides along them).
  base: {region: notches, components: x, notch_spacing: 0.05, notch_width: 0.004, stiffness: 1.0e9, strength: 1.0e6}
solver: {steps: 20000, relax_steps: 2000}
output: {samples: 100, frames: 2}
