# Paper Fig 11: the same plate as a 2D plan view (d >= the 4 mm thickness), particle size swept.
name: plate_2d
seed: 1
geometry: {model: 2d, length: 0.300, width: 0.300, thickness: 0.004, spacing: 0.003}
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
  base: {region: all, stiffness: 2.0e6, strength: 500.0}
  walls: {stiffness: 1.0e9, strength: 1.0e6}
solver: {steps: 20000, relax_steps: 2000}
output: {samples: 50, frames: 2}
