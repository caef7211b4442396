// Bonds, their state bits, and the CSR adjacency that lets each particle gather its own forces.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "dlsm/lattice.hpp"

#ifdef DLSM_HAVE_OPENMP
#include <omp.h>
#endif

namespace dlsm {

/// Per-bond state bits.
enum BondState : std::uint8_t {
  kSpringIntact = 1,  ///< spring carries tension (else compression-only contact)
  kWaterIntact = 2,   ///< water bond (suction) still acts
  kWeak = 4,          ///< water bond has the lowered air-entry threshold kappa u_w*
};

/// Bonds stored once (i < j, sorted by i) plus a CSR list of half-bonds per particle (local
/// strain operator, particle stress). The sweeps (forces, strain) go over the bonds in order and
/// scatter each bond to both ends, in fixed particle blocks (sweep_blocks): deterministic for
/// any thread count, no atomics.
struct BondNetwork {
  std::vector<std::int32_t> i, j;     ///< bond end particles
  std::vector<double> l0;             ///< rest length [m]
  std::vector<std::uint8_t> state;    ///< BondState bits
  std::vector<std::int32_t> row;      ///< CSR row pointers, size N + 1
  std::vector<std::int32_t> nbr;      ///< neighbour particle of each half-bond
  std::vector<std::int32_t> bond;     ///< bond index of each half-bond
  std::vector<std::int32_t> up;       ///< bonds with i == p are up[p] .. up[p + 1] - 1
  std::int32_t reach = 0;             ///< max (j - i) over the bonds
  /// Particles per sweep block: a multiple of 4096 and >= reach, so a bond from block k ends in
  /// block k or k + 1. Depends on the topology only, never on the thread count.
  std::int32_t block = 1;

  BondNetwork() = default;
  BondNetwork(const Lattice& lattice, bool water);
  std::size_t size() const { return i.size(); }
  int n_blocks() const { return static_cast<int>((n_particles() + block - 1) / block); }
  std::size_t n_particles() const { return up.empty() ? 0 : up.size() - 1; }
  std::size_t bytes() const;
};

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
#ifdef DLSM_HAVE_OPENMP
    const int tid = omp_get_thread_num(), nt = omp_get_num_threads();
#else
    const int tid = 0, nt = 1;
#endif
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

/// Choose round(ratio * n_bonds) bonds by a seeded partial Fisher-Yates shuffle (the paper's
/// "random ratio"); returns their indices, sorted. ratio in [0, 1].
std::vector<std::int32_t> choose_weak_bonds(std::size_t n_bonds, double ratio, std::uint64_t seed);

}  // namespace dlsm
