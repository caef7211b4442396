# Paper Fig 10: crack pattern test, 300 x 300 x 4 mm plate in a mould (base + walls), 3D, r = 10 %.
name: plate_3d
seed: 1
geometry: {model: 3d, length: 0.300, width: 0.300, thickness: 0.004, spacing: 0.002}
packing: {jitter: 0.2}   # 0.05 d leaves cracks on the lattice diagonals (measured)
material:
  E: 1.0e5
  nu: 0.25
  density: 1936.0
  air_entry_stress: 4.65e3
  tensile_strength: 1.5e3
drying: {law: exponential, eps_v_final: 0.145, a: exact, w0: 0.319, w_final: 0.22}
heterogeneity: {random_ratio: 0.10, kappa: 0.8}
restraint:
  base: {region: all, stiffness: 2.0e6, strength: 500.0}
  walls: {stiffness: 1.0e9, strength: 1.0e6}
solver: {steps: 20000, relax_steps: 2000}
output: {samples: 50, frames: 2}
