# Tiny demonstration (seconds): a 2D plan view of a short restrained bar drying with 10 % weak
# water bonds. Same physics as the paper's constrained bar, at a fraction of the size.
name: demo
seed: 1
geometry: {model: 2d, length: 0.060, width: 0.012, thickness: 0.012, spacing: 0.002}
packing: {jitter: 0.2}
material:
  E: 95528.54603823538       # Pa; this and the values marked (cal) are the `calibrate` rule's output
  nu: 0.3
  density: 1936.0          # kg/m^3, saturated Bioley silt at w0 (Table 1: Gs = 2.76)
  formulation: plane_stress
  air_entry_stress: 5072.378314883568  # Pa, sigma_s* (eq 12) (cal)
  tensile_strength: 3700.0   # Pa, sigma_t* (eq 13) (cal)
drying: {law: exponential, eps_v_final: 0.145, a: exact, w0: 0.31870050279450174, w_final: 0.22}
heterogeneity: {random_ratio: 0.10, kappa: 0.7294408599499207}   # kappa (cal)
restraint:
  base: {region: ends, stiffness: 1.0e9, strength: 1.0e6}
solver: {steps: 3000, relax_steps: 500}
output: {samples: 50, frames: 2}
