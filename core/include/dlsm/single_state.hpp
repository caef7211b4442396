// The state of the float32 step (ModelParameters.precision = float32; core/src/single_step.cpp).
#pragma once
#include <cstddef>
#include <vector>

namespace dlsm {

/// What the float32 step reads and writes, in displacement form: positions are x0 + u, with x0
/// kept in double. A float32 position of a 0.3 m plate would hold only about 2e-8 m, 1e-5 of a
/// 2 mm spacing; a displacement of 1e-4 m holds 7e-12 m. Where float32 would still lose the
/// answer, a compensation term keeps it (u_lo).
struct SingleState {
  std::vector<float> u[3];     ///< displacement x - x0 [m]
  std::vector<float> u_lo[3];  ///< what rounding took from u in its updates: u + u_lo is the sum
  std::vector<float> v[3];     ///< velocity [m/s]
  std::vector<float> X[3];     ///< reference vector x0_j - x0_i of each bond, rounded once [m]
  std::vector<float> l0;       ///< rest length of each bond [m]
  std::vector<float> eps;      ///< local strain, N x sym_size (shear law)
  std::vector<float> f;        ///< bond forces of the step, dim x N [N]
  bool active = false;         ///< the model runs the float32 step (ModelParameters.precision)

  bool on() const { return active; }
  std::size_t bytes() const {
    std::size_t n = l0.size() + eps.size() + f.size();
    for (int c = 0; c < 3; ++c) n += u[c].size() + u_lo[c].size() + v[c].size() + X[c].size();
    return n * sizeof(float);
  }
};

}  // namespace dlsm
