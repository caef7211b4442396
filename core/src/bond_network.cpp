#include "dlsm/bond_network.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "dlsm/errors.hpp"

namespace dlsm {

BondNetwork::BondNetwork(const Lattice& lattice, bool water)
    : i(lattice.bond_i), j(lattice.bond_j), l0(lattice.rest_lengths()) {
  const std::size_t n = lattice.n_particles(), m = i.size();
  const std::uint8_t s0 = kSpringIntact | (water ? kWaterIntact : 0);
  state.assign(m, s0);
  for (std::size_t b = 0; b < m; ++b) {
    if (i[b] < 0 || j[b] < 0 || static_cast<std::size_t>(i[b]) >= n ||
        static_cast<std::size_t>(j[b]) >= n || i[b] >= j[b])
      throw_invalid("bond " + std::to_string(b) + " particles", i[b],
                    "0 <= i < j < n_particles");
    if (!(l0[b] > 0.0)) throw_invalid("bond " + std::to_string(b) + " rest length", l0[b], "> 0");
  }
  // CSR by particle; within a row, neighbours in increasing index order (fixed summation order).
  row.assign(n + 1, 0);
  for (std::size_t b = 0; b < m; ++b) { ++row[i[b] + 1]; ++row[j[b] + 1]; }
  std::partial_sum(row.begin(), row.end(), row.begin());
  nbr.resize(2 * m);
  bond.resize(2 * m);
  std::vector<std::int32_t> fill(row.begin(), row.end() - 1);
  for (std::size_t b = 0; b < m; ++b) {
    nbr[fill[i[b]]] = j[b]; bond[fill[i[b]]++] = static_cast<std::int32_t>(b);
    nbr[fill[j[b]]] = i[b]; bond[fill[j[b]]++] = static_cast<std::int32_t>(b);
  }
  std::vector<std::int32_t> order;
  for (std::size_t p = 0; p < n; ++p) {
    const int lo = row[p], hi = row[p + 1];
    order.resize(hi - lo);
    std::iota(order.begin(), order.end(), lo);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return nbr[a] < nbr[b]; });
    std::vector<std::int32_t> nb(hi - lo), bb(hi - lo);
    for (int k = 0; k < hi - lo; ++k) { nb[k] = nbr[order[k]]; bb[k] = bond[order[k]]; }
    std::copy(nb.begin(), nb.end(), nbr.begin() + lo);
    std::copy(bb.begin(), bb.end(), bond.begin() + lo);
  }
  // Sweep order: bonds sorted by i (as the lattices make them), so the bonds of p as lower end
  // are one range up[p] .. up[p + 1] - 1.
  up.assign(n + 1, 0);
  reach = 0;
  for (std::size_t b = 0; b < m; ++b) {
    if (b && i[b] < i[b - 1])
      throw_invalid("bond " + std::to_string(b) + " lower particle", i[b],
                    ">= that of bond " + std::to_string(b - 1) + " (bonds sorted by i)");
    if (b && i[b] == i[b - 1] && j[b] <= j[b - 1])
      throw_invalid("bond " + std::to_string(b) + " upper particle", j[b],
                    "> that of bond " + std::to_string(b - 1) + " (bonds of one i sorted by j)");
    ++up[i[b] + 1];
    reach = std::max(reach, j[b] - i[b]);
  }
  std::partial_sum(up.begin(), up.end(), up.begin());
  // Block size: a multiple of 4096 particles covering twice the reach, so that most bonds have
  // both ends in one block (a larger multiple buys nothing: the halo is already small); never more than the
  // whole lattice.
  constexpr std::int64_t kUnit = 4096;
  const auto up_to_unit = [](std::int64_t v) {
    return (std::max<std::int64_t>(v, 1) + kUnit - 1) / kUnit * kUnit;
  };
  block = static_cast<std::int32_t>(
      std::min(up_to_unit(2 * static_cast<std::int64_t>(reach)), up_to_unit(n)));
  // Each particle's bonds split where they leave its block (they are sorted by j): the sweep's
  // inner and cross passes then run over plain ranges, with no per-bond test.
  split.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    const std::int64_t end = std::min<std::int64_t>(n, (p / block + 1) * std::int64_t(block));
    std::int32_t b = up[p];
    while (b < up[p + 1] && j[b] < end) ++b;
    split[p] = b;
  }
}

std::size_t BondNetwork::bytes() const {
  return i.size() * 4 + j.size() * 4 + l0.size() * 8 + state.size() + row.size() * 4 +
         nbr.size() * 4 + bond.size() * 4 + up.size() * 4 + split.size() * 4;
}

std::size_t weak_bond_count(std::size_t n_bonds, double ratio) {
  require_range("heterogeneity.random_ratio (fraction of weak water bonds)", ratio, 0.0, 1.0,
                true, true);
  return static_cast<std::size_t>(std::llround(ratio * n_bonds));
}

std::vector<std::int32_t> choose_weak_bonds(std::size_t n_bonds, double ratio,
                                            std::uint64_t seed) {
  const std::size_t k = weak_bond_count(n_bonds, ratio);
  std::vector<std::int32_t> idx(n_bonds);
  std::iota(idx.begin(), idx.end(), 0);
  SeededStream rng(seed);
  for (std::size_t a = 0; a < k; ++a) {  // partial Fisher-Yates
    const std::size_t b = a + static_cast<std::size_t>(rng.uniform() * (n_bonds - a));
    std::swap(idx[a], idx[std::min(b, n_bonds - 1)]);
  }
  idx.resize(k);
  std::sort(idx.begin(), idx.end());
  return idx;
}

}  // namespace dlsm
