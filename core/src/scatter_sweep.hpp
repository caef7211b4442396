// The fixed-block scatter sweep (3D with shear springs, and lattices the gather plan does not
// fit): each bond computed once from its lower end and added to both ends, in an order fixed by
// the lattice alone. The gather sweep (gather_sweep.hpp) reproduces this order bit for bit.
#pragma once
#include <algorithm>
#include <vector>

#include "bond_law.hpp"
#include "parallel.hpp"

namespace dlsm::detail_ {

/// Bond scatter over the fixed blocks of `bn` on `threads` threads. inner(k, tid): the bonds with
/// both ends in block k; cross(k, tid): the bonds from block k to block k + 1; done(k, tid): runs
/// once every bond touching block k has been swept. Every block receives inner(k), then the
/// even-numbered of cross(k - 1) / cross(k), then the odd one: a fixed order for any thread
/// count, so the sums are bitwise equal. Threads own contiguous blocks and run the crosses
/// between their own blocks at once (data still in cache); the others follow after barriers
/// (even crosses, then odd: each touches two blocks, so same-parity crosses never overlap).
template <class Inner, class Cross, class Done>
void sweep_blocks(const BondNetwork& bn, int threads, Inner&& inner, Cross&& cross, Done&& done) {
  const int nb = bn.n_blocks();
  if (nb == 0) return;
  std::vector<unsigned char> crossed(nb, 0), finished(nb, 0);
#pragma omp parallel num_threads(std::min(threads, nb))
  {
    const int tid = omp_get_thread_num(), nt = omp_get_num_threads();
    // Thread t owns blocks [nb t / nt, nb (t + 1) / nt).
    const auto first = [&](int t) { return static_cast<int>(static_cast<long long>(nb) * t / nt); };
    const auto owner = [&](int k) {
      return static_cast<int>((static_cast<long long>(k + 1) * nt - 1) / nb);
    };
    const int b0 = first(tid), b1 = first(tid + 1);
    // cross(m) runs in this thread's first pass if both its blocks are ours and, when m is odd,
    // also the even crosses next to it (m - 1, m + 1, where they exist).
    const auto local = [&](int m) {
      return owner(m) == owner(m + 1) &&
             (m % 2 == 0 || (owner(m - 1) == owner(m) && (m + 2 >= nb || owner(m + 2) == owner(m))));
    };
    const auto complete = [&](int q) {
      return (q == 0 || crossed[q - 1]) && (q == nb - 1 || crossed[q]);
    };
    for (int k = b0; k < b1; ++k) {
      inner(k, tid);
      // Crosses now possible: m = k - 1 if even (needs inner(k - 1), inner(k)), then the odd
      // ones whose even neighbours are done (m = k - 2, or m = k - 1 next to the last block).
      const int m0 = std::max(b0, k - 2);
      for (int m = m0; m <= k - 1; ++m)
        if (m % 2 == 0 && !crossed[m] && local(m)) { cross(m, tid); crossed[m] = 1; }
      for (int m = m0; m <= k - 1; ++m)
        if (m % 2 == 1 && !crossed[m] && local(m) && (m + 1 >= nb - 1 || crossed[m + 1])) {
          cross(m, tid);
          crossed[m] = 1;
        }
      for (int q = m0; q <= k; ++q)
        if (!finished[q] && complete(q)) { done(q, tid); finished[q] = 1; }
    }
#pragma omp barrier
    // The rest: an unfinished block has a deferred cross; it is complete after its odd cross
    // (or its only cross, at either end of the lattice).
#pragma omp for schedule(static)
    for (int m = 0; m < nb - 1; m += 2)
      if (!crossed[m]) {
        cross(m, tid);
        if (m == 0 && !finished[0]) done(0, tid);
        if (m + 1 == nb - 1 && !finished[m + 1]) done(m + 1, tid);
      }
#pragma omp for schedule(static) nowait
    for (int m = 1; m < nb - 1; m += 2)
      if (!crossed[m]) {
        cross(m, tid);
        if (!finished[m]) done(m, tid);
        if (!finished[m + 1]) done(m + 1, tid);
      }
  }
}

/// Bond sweep of block [lo, hi) in bond order (Cross: the bonds from it to the next block, whose
/// lower ends lie within `reach` of hi): each bond force is computed once, +fb on i, -fb on j.
/// f of the block is zeroed first: every contribution to it comes later (sweep_blocks).
template <int D, bool Shear, bool Water, bool Check, bool Cross, bool Soft>
inline void force_block(const View<D>& wr, const std::int32_t* up, const std::int32_t* split,
                        const std::int32_t* jj, int lo, int hi, int reach, double eps_s,
                        double* const* fv, Pending* pend) {
  const View<D> w = wr;  // a local copy: the force stores cannot alias it (no reloads)
  double* __restrict f[D];
  for (int c = 0; c < D; ++c) f[c] = fv[c];
  if (!Cross)
    for (int c = 0; c < D; ++c) std::fill(f[c] + lo, f[c] + hi, 0.0);
  constexpr int S = sym_size(D);
  for (int i = Cross ? std::max(lo, hi - reach) : lo; i < hi; ++i) {
    if (Cross && split[i] == up[i + 1]) continue;  // no bond of i leaves the block
    double fi[D], xi[D], x0i[D], ei[S];
    for (int c = 0; c < D; ++c) {
      fi[c] = f[c][i]; xi[c] = w.x[c][i]; x0i[c] = Shear ? w.x0[c][i] : 0.0;
    }
    for (int k = 0; k < S; ++k) ei[k] = Shear ? w.eps[std::size_t(i) * S + k] : 0.0;
    const int b_end = Cross ? up[i + 1] : split[i];
    // In stages of up to kStage bonds: first every bond's length and shear direction
    // (independent square roots and divisions, so they overlap), then the forces. The same
    // operations on the same values as one bond at a time, so the same bits. (A separate stage
    // for the F / r divisions measured slower.)
    constexpr int kStage = 16;
    for (int b0 = Cross ? split[i] : up[i]; b0 < b_end; b0 += kStage) {
      const int m = std::min(kStage, b_end - b0);
      double dxs[kStage][D], rs[kStage], uss[kStage][D];
      for (int k = 0; k < m; ++k) {
        rs[k] = bond_geometry<D>(w, xi, jj[b0 + k], dxs[k]);
        if (Shear) shear_direction<D>(w, x0i, ei, jj[b0 + k], b0 + k, uss[k]);
      }
      for (int k = 0; k < m; ++k) {
        const int b = b0 + k, j = jj[b];
        double fb[D], un;
        const double e = bond_shrinkage<D>(w, i, j, eps_s);
        normal_law_at<D, Water, Soft>(w, dxs[k], rs[k], b, e, fb, &un);
        shear_law_at<D, Shear, Water, Check, Soft>(w, uss[k], b, bond_suction<D>(w, i, j, e), un, fb,
                                                   pend);
        for (int c = 0; c < D; ++c) { fi[c] += fb[c]; f[c][j] -= fb[c]; }
      }
    }
    for (int c = 0; c < D; ++c) f[c][i] = fi[c];
  }
}

/// All bond forces into f (zeroed here) with the fixed-block sweep; then done(k, tid) per block.
/// Soft: the softening law (bond_law.hpp); each bond is computed once, so with Check its
/// history update is race-free. Softening scenes run this sweep only (sweep_choice.cpp).
template <int D, bool Shear, bool Water, bool Check, bool Soft, class Done>
void sweep_forces(const View<D>& w, const BondNetwork& bn, int threads, double eps_s,
                  double* const* f, std::vector<Pending>* pending, std::vector<int>* ids,
                  Done&& done) {
  const int n = static_cast<int>(bn.n_particles()), B = bn.block, reach = bn.reach;
  const std::int32_t *up = bn.up.data(), *split = bn.split.data(), *jj = bn.j.data();
  auto pend = [&](int tid) { return pending ? &(*pending)[tid] : nullptr; };
  sweep_blocks(
      bn, threads,
      [&](int k, int tid) {
        if (ids) (*ids)[k] = tid;
        force_block<D, Shear, Water, Check, false, Soft>(w, up, split, jj, k * B,
                                                         std::min(n, (k + 1) * B), reach, eps_s, f,
                                                         pend(tid));
      },
      [&](int k, int tid) {
        force_block<D, Shear, Water, Check, true, Soft>(w, up, split, jj, k * B, (k + 1) * B, reach,
                                                        eps_s, f, pend(tid));
      },
      done);
}

}  // namespace dlsm::detail_
