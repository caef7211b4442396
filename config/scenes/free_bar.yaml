# Paper Figs 3 and 8: free drying of a 295 x 49 x 12 mm bar on a Teflon (frictionless) base, 3D.
# No restraint: the bar must shrink uniformly along the calibrated curve and never crack (claim C1).
name: free_bar
seed: 1
geometry: {model: 3d, length: 0.295, width: 0.049, thickness: 0.012, spacing: 0.002}
packing: {jitter: 0.05}
material:
  E: 1.0e5
  nu: 0.25                 # 3D: the largest nu with k_s >= 0 (k_s = 0 here, central springs)
  density: 1936.0
  air_entry_stress: 4.65e3
  tensile_strength: 1.5e3
drying: {law: exponential, eps_v_final: 0.145, a: exact, w0: 0.319, w_final: 0.22}
heterogeneity: {random_ratio: 0.10, kappa: 0.8}
restraint: {}
solver: {steps: 20000}
output: {samples: 30, frames: 30}
