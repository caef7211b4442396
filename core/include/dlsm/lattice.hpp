// Regular lattices (2D hexagonal, 3D simple cubic with face diagonals) with optional seeded jitter.
#pragma once
#include <cstdint>
#include <vector>

namespace dlsm {

/// Particle positions and the bond topology of a packing. Positions are SoA [m].
struct Lattice {
  int dim = 3;
  double spacing = 0.0;     ///< nominal spacing d [m]
  double thickness = 0.0;   ///< layer thickness h of a 2D plan view [m] (0 in 3D)
  double volume = 0.0;      ///< volume represented, N x cell volume [m^3]
  int n[3] = {0, 0, 0};     ///< particles along x, y, z
  double extent[3] = {0, 0, 0};  ///< domain size covered by the cells [m]
  std::vector<double> x0[3];     ///< initial positions, x0[c][p]
  std::vector<std::int32_t> bond_i, bond_j;  ///< bonds with bond_i < bond_j, sorted

  std::size_t n_particles() const { return x0[0].size(); }
  std::size_t n_bonds() const { return bond_i.size(); }
  /// Microstructure coefficient alpha = sum l0^2 / V (paper eq 3), from the actual bonds.
  double alpha() const;
  /// Bond rest lengths l0 from the (possibly jittered) positions.
  std::vector<double> rest_lengths() const;
};

/// 2D hexagonal (triangular) lattice on [0, lx] x [0, ly]; rows spaced d sqrt(3)/2, alternate
/// rows shifted by d/2; six neighbours at distance d (isotropic fabric). thickness h gives V = A h.
Lattice hexagonal_lattice(double lx, double ly, double d, double thickness);

/// 3D simple cubic lattice on [0, lx] x [0, ly] x [0, lz] with the 6 nearest and 12 face-diagonal
/// neighbours: the l0^2-weighted fabric is isotropic (sum l^2 n_x^4 = 3 sum l^2 n_x^2 n_y^2).
Lattice cubic_lattice(double lx, double ly, double lz, double d);

/// A packing given by its particles and bonds (e.g. the irregular packing that dlsm.packing builds
/// with a Delaunay triangulation). positions: N x dim, row-major [m]; bonds: M x 2 particle
/// indices with i < j, sorted and unique; extent: the domain's size per axis [m]; thickness h of a
/// 2D plan view (0 in 3D). The volume is the domain's (extent product, times h in 2D), so alpha
/// (eq 3) is that of the packing as built. n[] holds N along x only (no grid).
Lattice packed_lattice(int dim, const std::vector<double>& positions,
                       const std::vector<std::int32_t>& bonds, double spacing, double thickness,
                       const double extent[3]);

/// Move every particle by a uniform random offset in [-amplitude/2, amplitude/2] d per axis
/// (in-plane only for 2D); seeded, identical on every platform. amplitude in [0, 0.5).
void jitter(Lattice& lattice, double amplitude, std::uint64_t seed);

/// Portable 64-bit generator (splitmix64): same stream on every compiler and platform.
class SeededStream {
 public:
  explicit SeededStream(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  double uniform();  ///< in [0, 1)
 private:
  std::uint64_t state_;
};

}  // namespace dlsm
