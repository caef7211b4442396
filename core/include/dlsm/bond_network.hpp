// Bonds, their state bits, and the CSR adjacency that lets each particle gather its own forces.
#pragma once
#include <cstdint>
#include <vector>

#include "dlsm/lattice.hpp"

namespace dlsm {

/// Per-bond state bits.
enum BondState : std::uint8_t {
  kSpringIntact = 1,  ///< spring carries tension (else compression-only contact)
  kWaterIntact = 2,   ///< water bond (suction) still acts
  kWeak = 4,          ///< water bond has the lowered air-entry threshold kappa u_w*
};

/// Bonds stored once (i < j, sorted by i, then j) plus a CSR list of half-bonds per particle (local
/// strain, particle stress, the gather sweep). The force sweeps compute each bond once and sum
/// every particle's bonds in an order fixed by the fixed particle blocks below (scatter_sweep.hpp,
/// gather_sweep.hpp): deterministic for any thread count, no atomics.
struct BondNetwork {
  std::vector<std::int32_t> i, j;     ///< bond end particles
  std::vector<double> l0;             ///< rest length [m]
  std::vector<std::uint8_t> state;    ///< BondState bits
  std::vector<std::int32_t> row;      ///< CSR row pointers, size N + 1
  std::vector<std::int32_t> nbr;      ///< neighbour particle of each half-bond
  std::vector<std::int32_t> bond;     ///< bond index of each half-bond
  std::vector<std::int32_t> up;       ///< bonds with i == p are up[p] .. up[p + 1] - 1
  std::vector<std::int32_t> split;    ///< bonds of p ending in p's own block: up[p] .. split[p] - 1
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

/// How many of n_bonds water bonds are weak at random ratio r: round(r n_bonds), the one
/// rounding rule of every draw (here and the random field's, bindings/dlsm/weak_bonds.py).
/// ratio in [0, 1].
std::size_t weak_bond_count(std::size_t n_bonds, double ratio);
/// Choose weak_bond_count(n_bonds, ratio) bonds by a seeded partial Fisher-Yates shuffle (the paper's
/// "random ratio"); returns their indices, sorted. ratio in [0, 1].
std::vector<std::int32_t> choose_weak_bonds(std::size_t n_bonds, double ratio, std::uint64_t seed);

}  // namespace dlsm
