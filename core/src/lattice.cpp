#include "dlsm/lattice.hpp"

#include <cmath>

#include "dlsm/errors.hpp"

namespace dlsm {

std::uint64_t SeededStream::next() {  // splitmix64 (Steele, Lea, Flood 2014)
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double SeededStream::uniform() { return (next() >> 11) * (1.0 / 9007199254740992.0); }

double Lattice::alpha() const {
  double s = 0.0;
  for (double l : rest_lengths()) s += l * l;
  return s / volume;  // eq 3
}

std::vector<double> Lattice::rest_lengths() const {
  std::vector<double> l(n_bonds());
  for (std::size_t b = 0; b < l.size(); ++b) {
    double r2 = 0.0;
    for (int c = 0; c < dim; ++c) {
      const double dx = x0[c][bond_j[b]] - x0[c][bond_i[b]];
      r2 += dx * dx;
    }
    l[b] = std::sqrt(r2);
  }
  return l;
}

namespace {

int cells_along(const char* name, double length, double pitch) {
  require_range(name, length, 0.0, INFINITY);
  const long n = std::lround(length / pitch);
  if (n < 1 || n > 100000000L)
    throw_invalid(name, length, "at least one particle spacing and at most 1e8 spacings");
  return static_cast<int>(n);
}

void check_size(std::size_t n) {
  if (n > 200000000ull) throw_invalid("number of particles", n, "at most 2e8");
}

}  // namespace

Lattice hexagonal_lattice(double lx, double ly, double d, double thickness) {
  require_range("geometry.spacing (particle size d, m)", d, 0.0, INFINITY);
  require_range("geometry.thickness (layer thickness h, m)", thickness, 0.0, INFINITY);
  const double dy = d * std::sqrt(3.0) / 2.0;
  Lattice L;
  L.dim = 2;
  L.spacing = d;
  L.thickness = thickness;
  L.n[0] = cells_along("geometry.length (x size, m)", lx, d);
  L.n[1] = cells_along("geometry.width (y size, m)", ly, dy);
  L.n[2] = 1;
  check_size(static_cast<std::size_t>(L.n[0]) * L.n[1]);
  L.extent[0] = L.n[0] * d;
  L.extent[1] = L.n[1] * dy;
  const int nx = L.n[0], ny = L.n[1];
  for (int r = 0; r < ny; ++r)
    for (int c = 0; c < nx; ++c) {
      L.x0[0].push_back((c + 0.25 + 0.5 * (r & 1)) * d);
      L.x0[1].push_back((r + 0.5) * dy);
    }
  L.x0[2].assign(L.x0[0].size(), 0.0);
  auto id = [nx](int c, int r) { return r * nx + c; };
  for (int r = 0; r < ny; ++r)
    for (int c = 0; c < nx; ++c) {
      const int p = id(c, r);
      // Neighbours with a larger index, in increasing index order.
      if (c + 1 < nx) { L.bond_i.push_back(p); L.bond_j.push_back(id(c + 1, r)); }
      if (r + 1 < ny) {
        const int left = (r & 1) ? c : c - 1;  // odd rows are shifted right by d/2
        for (int cc = left; cc <= left + 1; ++cc)
          if (cc >= 0 && cc < nx) { L.bond_i.push_back(p); L.bond_j.push_back(id(cc, r + 1)); }
      }
    }
  L.volume = L.n_particles() * d * dy * thickness;
  return L;
}

Lattice cubic_lattice(double lx, double ly, double lz, double d) {
  require_range("geometry.spacing (particle size d, m)", d, 0.0, INFINITY);
  Lattice L;
  L.dim = 3;
  L.spacing = d;
  L.n[0] = cells_along("geometry.length (x size, m)", lx, d);
  L.n[1] = cells_along("geometry.width (y size, m)", ly, d);
  L.n[2] = cells_along("geometry.thickness (z size, m)", lz, d);
  const int nx = L.n[0], ny = L.n[1], nz = L.n[2];
  check_size(static_cast<std::size_t>(nx) * ny * nz);
  for (int c = 0; c < 3; ++c) L.extent[c] = L.n[c] * d;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        L.x0[0].push_back((i + 0.5) * d);
        L.x0[1].push_back((j + 0.5) * d);
        L.x0[2].push_back((k + 0.5) * d);
      }
  // The 9 "forward" offsets of the 18 neighbours; listed so that each particle's bonds come out
  // with increasing neighbour index.
  static const int off[9][3] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0}, {0, -1, 1},
                                {-1, 0, 1}, {0, 0, 1},  {1, 0, 1},  {0, 1, 1}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int p = (k * ny + j) * nx + i;
        for (const auto& o : off) {
          const int a = i + o[0], b = j + o[1], c = k + o[2];
          if (a < 0 || a >= nx || b < 0 || b >= ny || c < 0 || c >= nz) continue;
          L.bond_i.push_back(p);
          L.bond_j.push_back((c * ny + b) * nx + a);
        }
      }
  L.volume = L.n_particles() * d * d * d;
  return L;
}

Lattice packed_lattice(int dim, const std::vector<double>& positions,
                       const std::vector<std::int32_t>& bonds, double spacing, double thickness,
                       const double extent[3]) {
  if (dim != 2 && dim != 3) throw_invalid("packing dimension", dim, "2 or 3");
  require_range("geometry.spacing (particle size d, m)", spacing, 0.0, INFINITY);
  if (dim == 2) require_range("geometry.thickness (layer thickness h, m)", thickness, 0.0, INFINITY);
  if (positions.size() % dim != 0) throw_invalid("packing positions (values)", positions.size(), "a multiple of dim");
  if (bonds.size() % 2 != 0) throw_invalid("packing bonds (indices)", bonds.size(), "pairs");
  const std::size_t n = positions.size() / dim;
  check_size(n);
  Lattice L;
  L.dim = dim;
  L.spacing = spacing;
  L.thickness = dim == 2 ? thickness : 0.0;
  L.n[0] = static_cast<int>(n);
  L.n[1] = L.n[2] = 1;
  double volume = dim == 2 ? thickness : 1.0;
  for (int c = 0; c < dim; ++c) {
    require_range("packing extent (m)", extent[c], 0.0, INFINITY);
    L.extent[c] = extent[c];
    volume *= extent[c];
  }
  L.volume = volume;
  for (int c = 0; c < 3; ++c) L.x0[c].assign(n, 0.0);
  for (std::size_t p = 0; p < n; ++p)
    for (int c = 0; c < dim; ++c) L.x0[c][p] = positions[p * dim + c];
  const std::size_t m = bonds.size() / 2;
  L.bond_i.resize(m);
  L.bond_j.resize(m);
  for (std::size_t b = 0; b < m; ++b) {
    const std::int32_t i = bonds[2 * b], j = bonds[2 * b + 1];
    if (i < 0 || j < 0 || static_cast<std::size_t>(j) >= n || i >= j)
      throw_invalid("packing bond (i, j) index", b, "0 <= i < j < number of particles");
    // The engine's sweeps assume bonds sorted by (i, j) without repeats.
    if (b > 0 && !(L.bond_i[b - 1] < i || (L.bond_i[b - 1] == i && L.bond_j[b - 1] < j)))
      throw_invalid("packing bond (i, j) index", b, "bonds sorted by (i, j), no repeats");
    L.bond_i[b] = i;
    L.bond_j[b] = j;
  }
  for (double l : L.rest_lengths())
    if (!(l > 0.0)) throw_invalid("packing bond rest length (m)", l, "> 0 (two particles coincide)");
  return L;
}

void jitter(Lattice& lattice, double amplitude, std::uint64_t seed) {
  require_range("packing.jitter (fraction of d)", amplitude, 0.0, 0.5, true, false);
  if (amplitude == 0.0) return;
  SeededStream rng(seed);
  const double a = amplitude * lattice.spacing;
  for (std::size_t p = 0; p < lattice.n_particles(); ++p)
    for (int c = 0; c < lattice.dim; ++c) lattice.x0[c][p] += a * (rng.uniform() - 0.5);
}

}  // namespace dlsm
