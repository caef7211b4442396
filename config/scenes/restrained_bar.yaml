# Paper Fig 9: constrained (notched-base) drying of a 295 x 49 mm bar, 2D plan view, h = 12 mm.
name: restrained_bar
seed: 1
geometry: {model: 2d, length: 0.295, width: 0.049, thickness: 0.012, spacing: 0.002}
packing: {jitter: 0.05}
material:
  E: 1.0e5
  nu: 0.3
  density: 1936.0
  formulation: plane_stress
  air_entry_stress: 4.65e3
  tensile_strength: 1.5e3
drying: {law: exponential, eps_v_final: 0.145, a: exact, w0: 0.319, w_final: 0.22}
heterogeneity: {random_ratio: 0.10, kappa: 0.8}
restraint:
  # Notches across the width lock the longitudinal displacement only (the soil slides along them).
  base: {region: notches, components: x, notch_spacing: 0.05, notch_width: 0.004, stiffness: 1.0e9, strength: 1.0e6}
solver: {steps: 20000, relax_steps: 2000}
output: {samples: 100, frames: 2}
