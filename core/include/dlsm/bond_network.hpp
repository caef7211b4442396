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

/// Bonds stored once (i < j) plus a CSR list of half-bonds per particle, so the force loop
/// writes only its own particle: deterministic for any thread count, no atomics.
struct BondNetwork {
  std::vector<std::int32_t> i, j;     ///< bond end particles
  std::vector<double> l0;             ///< rest length [m]
  std::vector<std::uint8_t> state;    ///< BondState bits
  std::vector<std::int32_t> row;      ///< CSR row pointers, size N + 1
  std::vector<std::int32_t> nbr;      ///< neighbour particle of each half-bond
  std::vector<std::int32_t> bond;     ///< bond index of each half-bond
  /// Reuse window of the force sweep (power of two, 0 = no reuse): sweeping particles in order,
  /// the bond ids of the half-bonds to higher neighbours come out as 0, 1, 2, ... and a bond is
  /// met again from its other end within `window` later bonds. The sweep then computes each
  /// bond once and keeps its force in a ring of `window` entries (force sweep, model.cpp).
  std::size_t window = 0;

  BondNetwork() = default;
  BondNetwork(const Lattice& lattice, bool water);
  std::size_t size() const { return i.size(); }
  std::size_t bytes() const;
};

/// Choose round(ratio * n_bonds) bonds by a seeded partial Fisher-Yates shuffle (the paper's
/// "random ratio"); returns their indices, sorted. ratio in [0, 1].
std::vector<std::int32_t> choose_weak_bonds(std::size_t n_bonds, double ratio, std::uint64_t seed);

}  // namespace dlsm
