# Tiny demonstration (seconds): a 2D plan view of a short restrained bar drying with 10 % weak
# water bonds. Same physics as the paper's constrained bar, at a fraction of the size.
name: demo
seed: 1
geometry: {model: 2d, length: 0.060, width: 0.012, thickness: 0.012, spacing: 0.002}
packing: {jitter: 0.2}
material:
  E: 1.0e5                 # Pa, see config/README.md (restrained-test anchor)
  nu: 0.3
  density: 1936.0          # kg/m^3, saturated Bioley silt at w0 (Table 1: Gs = 2.76)
  formulation: plane_stress
  air_entry_stress: 4.65e3 # Pa, sigma_s* (eq 12)
  tensile_strength: 1.5e3  # Pa, sigma_t* (eq 13)
drying: {law: exponential, eps_v_final: 0.145, a: exact, w0: 0.319, w_final: 0.22}
heterogeneity: {random_ratio: 0.10, kappa: 0.8}
restraint:
  base: {region: ends, stiffness: 1.0e9, strength: 1.0e6}
solver: {steps: 3000, relax_steps: 500}
output: {samples: 50, frames: 2}
