// Throughput ceiling of the bond sweep on this machine: how fast could a kernel of the model's
// arithmetic be, written the way the hardware likes best?
//
// An idealised central (and, with --shear, DLSM shear) force step on the bench lattice (50^3
// jittered simple cubic). What the engine has to do and this probe does not: every particle is
// treated as interior (the middle particle's bond offsets everywhere, the lattice padded so all
// loads stay in bounds), so every load of positions and strains is a contiguous 4-wide vector
// load; no failure checks, events, water bonds or restraints; no local-strain pass (constant
// strains); no block order (each particle sums its bonds in CSR order). What it does: in
// cache-sized chunks, a bond pass (F / r of each bond once, paper eqs 8-9, from the bond's rest
// length and state read in the engine's particle-major layout; with --shear also the shear
// direction u_s) and at once a particle gather (+/- bond forces in CSR order, velocity update);
// positions move after a barrier. One bond in 8 has a broken spring (contact only, no shear), so
// the states matter. Before timing, the forces of every interior particle are
// compared with the force law written out half-bond by half-bond (exact_force_check_rel_diff:
// 0 means bitwise equal), so the figures are for the real arithmetic.
//
// Variants (--variant): exact (sqrt and division, per-bond rest length and state), lane-major
// (exact, with the rest lengths and states stored in groups of four particles, so the four lanes
// read each with one contiguous load instead of four strided ones), no-bond-data (rest length
// and state constant: no per-bond memory), no-divider (also no sqrt or division: r = r^2, F * r;
// wrong forces, timing only). The spread between them says what bounds the step.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef __AVX__
#include <immintrin.h>
#endif
#ifdef DLSM_HAVE_OPENMP
#include <omp.h>
#else
inline int omp_get_thread_num() { return 0; }
#endif

#include "dlsm/bond_network.hpp"
#include "dlsm/lattice.hpp"

namespace {

constexpr double kn = 1e3, hks = 0.5 * 2e2;  // normal stiffness, half the shear stiffness

using Lanes = double __attribute__((vector_size(32)));
using Mask = long long __attribute__((vector_size(32)));

inline Lanes load(const double* a) {
  Lanes v;
  std::memcpy(&v, a, sizeof v);
  return v;
}
inline void store(double* a, Lanes v) { std::memcpy(a, &v, sizeof v); }

inline Lanes sqrt_lanes(Lanes a) {
#ifdef __AVX__
  return reinterpret_cast<Lanes>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(a)));
#else
  for (int t = 0; t < 4; ++t) a[t] = std::sqrt(a[t]);
  return a;
#endif
}

enum class Variant { Exact, LaneMajor, NoBondData, NoDivider };

struct Setup {
  int n = 0, pad = 0, np = 0;   // particles, padding each side, padded count
  int m = 0, c = 0;             // up-bond slots, CSR slots of an interior particle
  std::vector<int> up_off;      // j - i of each up slot
  std::vector<int> csr_off;     // q - p of each CSR slot
  std::vector<long> csr_g;      // where the bond quantity of CSR slot s lives, relative to p
  std::vector<int> csr_sign;    // +1: own bond (p is its lower end), -1: incoming
  std::vector<double> x[3], x0[3], v[3], l0, eps[6];
  std::vector<std::uint8_t> state;
  // lane-major: bond k of particle i at ((g m + k) 4 + i - 4 g - lane0, g = (i - lane0) / 4; every
  // lane group of the sweep starts at lane0 modulo 4.
  std::vector<double> l0_lanes;
  std::vector<std::uint8_t> state_lanes;
  int lane0 = 0;
  std::size_t n_bonds = 0;
  double a1 = 0.999, a2 = 1e-9;  // velocity update v = a1 v + a2 f (a1 = 0, a2 = 1: v = f)
  dlsm::BondNetwork bonds;       // the real lattice's bonds, for the check
  std::size_t lane_at(int i, int k) const {
    const std::size_t g = static_cast<std::size_t>(i - lane0) / 4;
    return (g * m + k) * 4 + (i - lane0) % 4;
  }
};

Setup make_setup(double size, double spacing) {
  dlsm::Lattice lat = dlsm::cubic_lattice(size, size, size, spacing);
  dlsm::jitter(lat, 0.1, 7);
  const dlsm::BondNetwork bn(lat, true);
  Setup s;
  s.bonds = bn;
  s.n = static_cast<int>(bn.n_particles());
  s.n_bonds = bn.size();
  // An interior particle: the middle of the cube.
  const int side = static_cast<int>(std::lround(std::cbrt(static_cast<double>(s.n))));
  const int p0 = (side / 2) * side * side + (side / 2) * side + side / 2;
  s.m = bn.up[p0 + 1] - bn.up[p0];
  s.c = bn.row[p0 + 1] - bn.row[p0];
  s.pad = bn.reach + 8;
  s.np = s.n + 2 * s.pad;
  for (int k = 0; k < s.m; ++k) s.up_off.push_back(bn.j[bn.up[p0] + k] - p0);
  for (int k = 0; k < s.c; ++k) {
    const int q = bn.nbr[bn.row[p0] + k], b = bn.bond[bn.row[p0] + k], lo = bn.i[b];
    s.csr_off.push_back(q - p0);
    s.csr_g.push_back(static_cast<long>(b - bn.up[lo]) * s.np + (lo - p0));
    s.csr_sign.push_back(lo == p0 ? 1 : -1);
  }
  for (int d = 0; d < 3; ++d) {
    s.x[d].assign(s.np, 0.0);
    for (int i = 0; i < s.np; ++i) {
      const int src = std::clamp(i - s.pad, 0, s.n - 1);
      s.x[d][i] = lat.x0[d][src] + (i - s.pad - src) * spacing;
    }
    s.x0[d] = s.x[d];
    s.v[d].assign(s.np, 0.0);
  }
  for (int i = 0; i < s.np; ++i) s.x[0][i] *= 1.0 + 1e-4 * std::sin(0.37 * i);  // some strain
  // Rest lengths and states from the interior pattern, particle-major as in the engine's
  // BondNetwork (bond k of particle i at i m + k). One bond in 8 (a fixed hash) has a broken
  // spring: compression-only contact, no shear.
  s.l0.assign(static_cast<std::size_t>(s.m) * s.np, 0.0);
  s.state.assign(static_cast<std::size_t>(s.m) * s.np, dlsm::kSpringIntact | dlsm::kWaterIntact);
  for (std::size_t b = 0; b < s.state.size(); ++b)
    if ((b * 2654435761u) >> 7 & 1 && (b * 40503u) >> 5 & 1 && (b * 2246822519u) >> 9 & 1)
      s.state[b] = dlsm::kWaterIntact;
  for (int k = 0; k < s.m; ++k)
    for (int i = 0; i + s.up_off[k] < s.np; ++i) {
      double r2 = 0.0;
      for (int d = 0; d < 3; ++d) {
        const double dx = s.x0[d][i + s.up_off[k]] - s.x0[d][i];
        r2 += dx * dx;
      }
      s.l0[static_cast<std::size_t>(i) * s.m + k] = std::sqrt(r2);
    }
  s.lane0 = s.pad % 4;  // the sweep's lane groups start at pad + 4 k (run, chunk)
  s.l0_lanes.assign(static_cast<std::size_t>(s.m) * (s.np + 4), 0.0);
  s.state_lanes.assign(s.l0_lanes.size(), 0);
  for (int i = s.lane0; i < s.np; ++i)
    for (int k = 0; k < s.m; ++k) {
      const std::size_t at = s.lane_at(i, k), b = static_cast<std::size_t>(i) * s.m + k;
      s.l0_lanes[at] = s.l0[b];
      s.state_lanes[at] = s.state[b];
    }
  for (auto& e : s.eps) e.assign(s.np, 1e-4);
  return s;
}

/// One chunk [lo, hi): bond pass over its particles' up bonds, then the gather of its particles.
template <Variant V, bool Shear>
void chunk(const Setup& s, double* __restrict g, double* __restrict us, int lo, int hi,
           bool gather) {
  const double a1 = s.a1, a2 = s.a2, lconst = 1e-3;
  const double* X = s.x[0].data();
  const double* Y = s.x[1].data();
  const double* Z = s.x[2].data();
  const std::size_t np = s.np, span = s.m * np + 8;  // us: component-major, slot-major
  const Lanes zero = {0.0, 0.0, 0.0, 0.0};
  for (int i = lo; i + 4 <= hi; i += 4) {
    const Lanes xo = load(X + i), yo = load(Y + i), zo = load(Z + i);
    Lanes eo[6], x0o[3];
    if (Shear) {
      for (int k = 0; k < 6; ++k) eo[k] = load(s.eps[k].data() + i);
      for (int d = 0; d < 3; ++d) x0o[d] = load(s.x0[d].data() + i);
    }
    for (int k = 0; k < s.m; ++k) {
      const int q = i + s.up_off[k];
      const std::size_t at = k * np + i;
      const Lanes dx = load(X + q) - xo, dy = load(Y + q) - yo, dz = load(Z + q) - zo;
      const Lanes r2 = dx * dx + dy * dy + dz * dz;
      Lanes L = {lconst, lconst, lconst, lconst};
      Mask intact = {-1, -1, -1, -1};
      if (V == Variant::LaneMajor) {  // the four lanes' rest lengths and states, contiguous
        const std::size_t b = s.lane_at(i, k);
        using Bytes = std::uint8_t __attribute__((vector_size(4)));
        Bytes st;
        std::memcpy(&st, s.state_lanes.data() + b, sizeof st);
        L = load(s.l0_lanes.data() + b);
        const Mask zero_m = {0, 0, 0, 0};
        intact = reinterpret_cast<Mask>((__builtin_convertvector(st, Mask) & 1) != zero_m);
      }
      if (V == Variant::Exact) {
        // Per-bond data in the engine's layout (bonds of a particle together): lane t reads
        // bond k of particle i + t.
        for (int t = 0; t < 4; ++t) {
          const std::size_t b = static_cast<std::size_t>(i + t) * s.m + k;
          L[t] = s.l0[b];
          intact[t] = -static_cast<long long>(s.state[b] & 1);
        }
      }
      const Lanes r = V == Variant::NoDivider ? r2 : sqrt_lanes(r2);
      const Lanes un = r - L;
      Lanes F = kn * un;
      F = (intact | (un < zero)) ? F : zero;
      store(g + at, V == Variant::NoDivider ? F * r : F / r);
      if (Shear) {
        Lanes e[6], X0[3];
        for (int j = 0; j < 6; ++j) e[j] = eo[j] + load(s.eps[j].data() + q);
        for (int d = 0; d < 3; ++d) X0[d] = load(s.x0[d].data() + q) - x0o[d];
        const Lanes t0 = e[0] * X0[0] + e[3] * X0[1] + e[4] * X0[2];
        const Lanes t1 = e[3] * X0[0] + e[1] * X0[1] + e[5] * X0[2];
        const Lanes t2 = e[4] * X0[0] + e[5] * X0[1] + e[2] * X0[2];
        const Lanes xt = X0[0] * t0 + X0[1] * t1 + X0[2] * t2;
        const Lanes sn = V == Variant::NoDivider ? xt * (L * L) : xt / (L * L);
        // The shear spring acts on intact springs only (shear_law_at).
        store(us + at, intact ? t0 - sn * X0[0] : zero);
        store(us + span + at, intact ? t1 - sn * X0[1] : zero);
        store(us + 2 * span + at, intact ? t2 - sn * X0[2] : zero);
      }
    }
  }
  if (!gather) return;
  double* VX = const_cast<double*>(s.v[0].data());
  double* VY = const_cast<double*>(s.v[1].data());
  double* VZ = const_cast<double*>(s.v[2].data());
  for (int p = lo; p + 4 <= hi; p += 4) {
    Lanes fx = zero, fy = zero, fz = zero;
    const Lanes xo = load(X + p), yo = load(Y + p), zo = load(Z + p);
    for (int k = 0; k < s.c; ++k) {
      const int q = p + s.csr_off[k];
      const long at = s.csr_g[k] + p;
      const Lanes gk = load(g + at);
      fx += gk * (load(X + q) - xo);
      fy += gk * (load(Y + q) - yo);
      fz += gk * (load(Z + q) - zo);
      if (Shear) {
        const double sg = s.csr_sign[k] * hks;  // -u_s on the upper end
        fx += sg * load(us + at);
        fy += sg * load(us + span + at);
        fz += sg * load(us + 2 * span + at);
      }
    }
    store(VX + p, a1 * load(VX + p) + a2 * fx);
    store(VY + p, a1 * load(VY + p) + a2 * fy);
    store(VZ + p, a1 * load(VZ + p) + a2 * fz);
  }
}

/// The probe's forces on every particle with the interior bond pattern, against the force law
/// written out half-bond by half-bond on the real lattice: the largest difference over the
/// largest force (0 when bitwise equal). Proves the probe does the model's arithmetic.
template <Variant V, bool Shear>
double check_forces(Setup& s, int threads, int chunk_size, int* checked);

template <Variant V, bool Shear>
double run(Setup& s, int threads, int chunk_size, int steps) {
  // One bond-quantity buffer per thread (its range plus the halo below it, recomputed: no thread
  // reads what another writes).
  const int reach = s.pad - 8;
  std::vector<std::vector<double>> gbuf(threads), ubuf(threads);
  for (int t = 0; t < threads; ++t) {
    gbuf[t].assign(static_cast<std::size_t>(s.m) * s.np + 8, 0.0);
    if (Shear) ubuf[t].assign(3 * (static_cast<std::size_t>(s.m) * s.np + 8), 0.0);
  }
  const double dt = 1e-6;
  // One force evaluation; then (move) the positions.
  auto step = [&](bool move) {
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num();
      // Ranges cut at multiples of 4, so every lane group starts at pad + 4 k (lane_at).
      const long lo = s.pad + static_cast<long>(s.n) * t / threads / 4 * 4;
      const long hi = t + 1 == threads ? s.pad + s.n : s.pad + static_cast<long>(s.n) * (t + 1) / threads / 4 * 4;
      double* g = gbuf[t].data();
      double* us = Shear ? ubuf[t].data() : nullptr;
      const int halo = static_cast<int>(lo - (reach + 3) / 4 * 4);  // whole groups of 4
      chunk<V, Shear>(s, g, us, halo, static_cast<int>(lo), false);
      for (long c = lo; c < hi; c += chunk_size)
        chunk<V, Shear>(s, g, us, static_cast<int>(c), static_cast<int>(std::min(hi, c + chunk_size)),
                        true);
      if (move) {
#pragma omp barrier
        for (long p = lo; p < hi; ++p)
          for (int d = 0; d < 3; ++d) s.x[d][p] += dt * s.v[d][p];
      }
    }
  };
  if (steps == 0) {  // forces only, positions left where they are
    step(false);
    return 0.0;
  }
  for (int k = 0; k < 5; ++k) step(true);
  std::vector<double> times;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) step(true);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(times.begin(), times.end());
  return static_cast<double>(s.n_bonds) * steps / times[2];
}

template <Variant V, bool Shear>
double check_forces(Setup& s, int threads, int chunk_size, int* checked) {
  std::vector<double> v0[3];
  for (int d = 0; d < 3; ++d) { v0[d] = s.v[d]; std::fill(s.v[d].begin(), s.v[d].end(), 0.0); }
  s.a1 = 0.0; s.a2 = 1.0;
  run<V, Shear>(s, threads, chunk_size, 0);  // one force evaluation: v = f
  s.a1 = 0.999; s.a2 = 1e-9;
  const dlsm::BondNetwork& bn = s.bonds;
  double worst = 0.0, fmax = 0.0;
  *checked = 0;
  for (int p = 0; p < s.n; ++p) {
    if (bn.row[p + 1] - bn.row[p] != s.c) continue;
    bool interior = true;
    for (int k = 0; k < s.c && interior; ++k) interior = bn.nbr[bn.row[p] + k] - p == s.csr_off[k];
    if (!interior) continue;
    ++*checked;
    const int P = p + s.pad;
    double f[3] = {0.0, 0.0, 0.0};
    for (int k = bn.row[p]; k < bn.row[p + 1]; ++k) {
      const int Q = bn.nbr[k] + s.pad;
      double dx[3], X0[3], r2 = 0.0, l2 = 0.0;
      for (int d = 0; d < 3; ++d) {
        dx[d] = s.x[d][Q] - s.x[d][P];
        r2 += dx[d] * dx[d];
        X0[d] = s.x0[d][Q] - s.x0[d][P];
        l2 += X0[d] * X0[d];
      }
      // The bond's state, stored at its lower end's up slot.
      const int lower = std::min(P, Q);
      const int slot = static_cast<int>(
          std::find(s.up_off.begin(), s.up_off.end(), std::abs(Q - P)) - s.up_off.begin());
      const bool intact = s.state[static_cast<std::size_t>(lower) * s.m + slot] & dlsm::kSpringIntact;
      const double r = std::sqrt(r2), L = std::sqrt(l2);
      const double g = intact || r < L ? kn * (r - L) / r : 0.0;  // broken: contact only
      double us[3] = {0.0, 0.0, 0.0};
      if (Shear && intact) {
        double e[6];
        for (int j = 0; j < 6; ++j) e[j] = s.eps[j][P] + s.eps[j][Q];
        const double t0 = e[0] * X0[0] + e[3] * X0[1] + e[4] * X0[2];
        const double t1 = e[3] * X0[0] + e[1] * X0[1] + e[5] * X0[2];
        const double t2 = e[4] * X0[0] + e[5] * X0[1] + e[2] * X0[2];
        const double sn = (X0[0] * t0 + X0[1] * t1 + X0[2] * t2) / (L * L);
        us[0] = t0 - sn * X0[0]; us[1] = t1 - sn * X0[1]; us[2] = t2 - sn * X0[2];
      }
      for (int d = 0; d < 3; ++d) {
        f[d] += g * dx[d];
        if (Shear) f[d] += hks * us[d];
      }
    }
    for (int d = 0; d < 3; ++d) {
      worst = std::max(worst, std::abs(s.v[d][P] - f[d]));
      fmax = std::max(fmax, std::abs(f[d]));
    }
  }
  for (int d = 0; d < 3; ++d) s.v[d] = v0[d];
  return fmax > 0.0 ? worst / fmax : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 1, chunk_size = 128, steps = 50;
  bool shear = false;
  std::string variant = "exact";
  try {
    for (int a = 1; a < argc; ++a) {
      const std::string arg = argv[a];
      const auto value = [&]() -> std::string {
        if (a + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
        return argv[++a];
      };
      if (arg == "--threads") threads = std::stoi(value());
      else if (arg == "--chunk") chunk_size = std::stoi(value());
      else if (arg == "--steps") steps = std::stoi(value());
      else if (arg == "--variant") variant = value();
      else if (arg == "--shear") shear = true;
      else throw std::invalid_argument("unknown argument " + arg);
    }
    if (threads < 1 || threads > 64) throw std::invalid_argument("--threads must be in 1..64");
#ifndef DLSM_HAVE_OPENMP
    if (threads != 1) throw std::invalid_argument("built without OpenMP: --threads must be 1");
#endif
    if (chunk_size < 4 || chunk_size % 4) throw std::invalid_argument("--chunk must be a positive multiple of 4");
    if (steps < 1) throw std::invalid_argument("--steps must be >= 1");
    if (variant != "exact" && variant != "lane-major" && variant != "no-bond-data" &&
        variant != "no-divider")
      throw std::invalid_argument(
          "--variant must be exact, lane-major, no-bond-data or no-divider, not " + variant);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sweep_ceiling: %s\n", e.what());
    return 2;
  }
  Setup s = make_setup(0.05, 0.001);  // the bench lattice: 50^3 particles
  int checked = 0;
  // The exact variants are checked themselves; the others, which do not compute the model's
  // forces, by the exact kernel they simplify.
  double check = 0.0;
  if (variant == "lane-major")
    check = shear ? check_forces<Variant::LaneMajor, true>(s, threads, chunk_size, &checked)
                  : check_forces<Variant::LaneMajor, false>(s, threads, chunk_size, &checked);
  else
    check = shear ? check_forces<Variant::Exact, true>(s, threads, chunk_size, &checked)
                  : check_forces<Variant::Exact, false>(s, threads, chunk_size, &checked);
  double rate = 0.0;
  if (variant == "exact") rate = shear ? run<Variant::Exact, true>(s, threads, chunk_size, steps)
                                       : run<Variant::Exact, false>(s, threads, chunk_size, steps);
  else if (variant == "lane-major")
    rate = shear ? run<Variant::LaneMajor, true>(s, threads, chunk_size, steps)
                 : run<Variant::LaneMajor, false>(s, threads, chunk_size, steps);
  else if (variant == "no-bond-data")
    rate = shear ? run<Variant::NoBondData, true>(s, threads, chunk_size, steps)
                 : run<Variant::NoBondData, false>(s, threads, chunk_size, steps);
  else  // no-divider
    rate = shear ? run<Variant::NoDivider, true>(s, threads, chunk_size, steps)
                 : run<Variant::NoDivider, false>(s, threads, chunk_size, steps);

  std::printf("{\"probe\": \"sweep_ceiling\", \"variant\": \"%s\", \"shear\": %s, \"threads\": %d, "
              "\"chunk\": %d, \"n_particles\": %d, \"n_bonds\": %zu, \"bond_updates_per_s\": %.4g, "
              "\"exact_force_check_rel_diff\": %.3g, \"checked_particles\": %d}\n",
              variant.c_str(), shear ? "true" : "false", threads, chunk_size, s.n, s.n_bonds, rate,
              check, checked);
  return check == 0.0 && checked > 0 ? 0 : 1;  // a probe that does not do the model's arithmetic
}
