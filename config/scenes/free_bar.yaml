# Paper Figs 3 and 8: free drying of a 295 x 49 x 12 mm bar on a Teflon (frictionless) base, 3D.
# No restraint: the bar must shrink uniformly along the calibrated curve and never crack (claim C1).
name: free_bar
seed: 1
geometry: {model: 3d, length: 0.295, width: 0.049, thickness: 0.012, spacing: 0.002}
packing: {jitter: 0.05}
material:
  E: 95528.54603823538       # Pa; this and the values marked (cal) are the `calibrate` rule's output
  nu: 0.2                  # 3D with the DLSM shear spring (k_s = k_n / 6); above 1/4 k_s < 0 is refused (docs/model.md)
  density: 1936.0
  air_entry_stress: 5072.378314883568  # Pa, sigma_s* (eq 12) (cal)
  tensile_strength: 3700.0   # Pa, sigma_t* (eq 13) (cal)
drying: {law: exponential, eps_v_final: 0.145, a: exact, w0: 0.31870050279450174, w_final: 0.22}
heterogeneity: {random_ratio: 0.10, kappa: 0.7294408599499207}   # kappa (cal)
restraint: {}
solver: {steps: 20000}
output: {samples: 30, frames: 30}
