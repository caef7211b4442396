// Stable explicit step from the operator itself: omega_max^2 = largest eigenvalue of M^-1 K.
#include <cmath>
#include <vector>

#include "dlsm/lattice.hpp"
#include "dlsm/model.hpp"

namespace dlsm {

double Model::omega_max_squared(int iterations) const {
  // Power iteration on v -> M^-1 K v, with K v = -f(x0 + h v) / h evaluated by the engine's own
  // force laws (normal, shear, restraint springs), h small enough that the geometric
  // nonlinearity is below round-off. It takes f(x0) = 0: true at the reference state, where the
  // Model calls it (its constructor: no anchor has slipped, no bond is broken), not mid-run.
  const std::size_t n = n_particles();
  std::vector<double> v[3], xs[3], f[3];
  SeededStream rng(12345);
  for (int c = 0; c < laws_.dim; ++c) {
    v[c].resize(n);
    for (auto& q : v[c]) q = rng.uniform() - 0.5;
  }
  double lambda = 0.0;
  for (int it = 0; it < iterations; ++it) {
    double vmax = 0.0, vv = 0.0;
    for (int c = 0; c < laws_.dim; ++c)
      for (double q : v[c]) { vmax = std::max(vmax, std::abs(q)); vv += q * q; }
    const double h = 1e-7 * spacing_ / vmax;
    for (int c = 0; c < laws_.dim; ++c) {
      xs[c].resize(n);
      for (std::size_t i = 0; i < n; ++i) xs[c][i] = x0_[c][i] + h * v[c][i];
    }
    for (int c = laws_.dim; c < 3; ++c) xs[c].clear();
    forces_at(xs, 0.0, false, f);
    restraint_forces(xs, f);
    double vKv = 0.0, yy = 0.0;
    for (int c = 0; c < laws_.dim; ++c)
      for (std::size_t i = 0; i < n; ++i) {
        const double y = -f[c][i] / (h * mass_);
        vKv += v[c][i] * y;
        yy += y * y;
        f[c][i] = y;
      }
    lambda = std::max(lambda, vKv / vv);  // Rayleigh quotient: a lower bound that converges up
    const double norm = std::sqrt(yy);
    if (!(norm > 0.0)) break;
    for (int c = 0; c < laws_.dim; ++c)
      for (std::size_t i = 0; i < n; ++i) v[c][i] = f[c][i] / norm;
  }
  return lambda;
}

double Model::stable_dt() const {
  const double w2 = omega_max_squared();
  // Central differences are stable for omega dt <= 2. The power-iteration estimate converges
  // from below, so a 2 % margin keeps the returned limit on the safe side.
  return 2.0 / std::sqrt(1.02 * w2);
}

}  // namespace dlsm
