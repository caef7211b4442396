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
//
// Four doubles per vector (one 256-bit AVX register), as the engine does. (A float32 path was
// probed here and retired with the engine's float32 step: docs/numerics.md.)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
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

/// W values of T as one vector (GCC vector extension), and its comparison mask.
template <class T, int W>
struct Vec;
template <>
struct Vec<double, 4> {
  typedef double L __attribute__((vector_size(32)));
  typedef long long M __attribute__((vector_size(32)));
};

/// W bond states (bytes) as one vector.
template <int W>
struct ByteVec;
template <>
struct ByteVec<4> {
  typedef std::uint8_t B __attribute__((vector_size(4)));
};

template <class V, class T>
inline V load(const T* a) {
  V v;
  std::memcpy(&v, a, sizeof v);
  return v;
}
template <class V, class T>
inline void store(T* a, V v) { std::memcpy(a, &v, sizeof v); }

/// Square root of each lane (one packed instruction where the build allows it).
template <class V>
inline V sqrt_lanes(V a) {
#ifdef __AVX__
  return reinterpret_cast<V>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(a)));
#else
  for (int t = 0; t < static_cast<int>(sizeof(a) / sizeof(a[0])); ++t) a[t] = std::sqrt(a[t]);
  return a;
#endif
}

enum class Variant { Exact, LaneMajor, NoBondData, NoDivider };

template <class T, int W>
struct Setup {
  int n = 0, pad = 0, np = 0;   // particles, padding each side, padded count
  int m = 0, c = 0;             // up-bond slots, CSR slots of an interior particle
  std::vector<int> up_off;      // j - i of each up slot
  std::vector<int> csr_off;     // q - p of each CSR slot
  std::vector<long> csr_g;      // where the bond quantity of CSR slot s lives, relative to p
  std::vector<int> csr_sign;    // +1: own bond (p is its lower end), -1: incoming
  // x: positions; x0: reference positions
  std::vector<T> x[3], x0[3], v[3], l0, eps[6];
  std::vector<std::uint8_t> state;
  // lane-major: bond k of particle i at ((g m + k) W + i - W g - lane0, g = (i - lane0) / W;
  // every lane group of the sweep starts at lane0 modulo W.
  std::vector<T> l0_lanes;
  std::vector<std::uint8_t> state_lanes;
  int lane0 = 0;
  std::size_t n_bonds = 0;
  T a1 = T(0.999), a2 = T(1e-9);  // velocity update v = a1 v + a2 f (a1 = 0, a2 = 1: v = f)
  dlsm::BondNetwork bonds;        // the real lattice's bonds, for the check
  std::size_t lane_at(int i, int k) const {
    const std::size_t g = static_cast<std::size_t>(i - lane0) / W;
    return (g * m + k) * W + (i - lane0) % W;
  }
};

/// The bench lattice.
Setup<double, 4> make_setup(double size, double spacing) {
  dlsm::Lattice lat = dlsm::cubic_lattice(size, size, size, spacing);
  dlsm::jitter(lat, 0.1, 7);
  const dlsm::BondNetwork bn(lat, true);
  Setup<double, 4> s;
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
  for (auto& e : s.eps) e.assign(s.np, 1e-4);
  return s;
}

/// The setup with the lane-major copies laid out for W lanes.
template <class T, int W>
Setup<T, W> convert(const Setup<double, 4>& d) {
  Setup<T, W> s;
  s.n = d.n; s.pad = d.pad; s.np = d.np; s.m = d.m; s.c = d.c;
  s.up_off = d.up_off; s.csr_off = d.csr_off; s.csr_g = d.csr_g; s.csr_sign = d.csr_sign;
  s.state = d.state; s.n_bonds = d.n_bonds; s.bonds = d.bonds;
  const auto cast = [](const std::vector<double>& a) { return std::vector<T>(a.begin(), a.end()); };
  for (int c = 0; c < 3; ++c) {
    s.x0[c] = cast(d.x0[c]); s.v[c] = cast(d.v[c]); s.x[c] = cast(d.x[c]);
  }
  for (int k = 0; k < 6; ++k) s.eps[k] = cast(d.eps[k]);
  s.l0 = cast(d.l0);
  s.lane0 = s.pad % W;  // the sweep's lane groups start at pad + W k (run, chunk)
  s.l0_lanes.assign(static_cast<std::size_t>(s.m) * (s.np + W), T(0));
  s.state_lanes.assign(s.l0_lanes.size(), 0);
  for (int i = s.lane0; i < s.np; ++i)
    for (int k = 0; k < s.m; ++k) {
      const std::size_t at = s.lane_at(i, k), b = static_cast<std::size_t>(i) * s.m + k;
      s.l0_lanes[at] = s.l0[b];
      s.state_lanes[at] = s.state[b];
    }
  return s;
}

/// One chunk [lo, hi): bond pass over its particles' up bonds, then the gather of its particles.
template <Variant V, bool Shear, class T, int W>
void chunk(const Setup<T, W>& s, T* __restrict g, T* __restrict us, int lo, int hi, bool gather) {
  using Lanes = typename Vec<T, W>::L;
  using Mask = typename Vec<T, W>::M;
  using Elem = std::remove_reference_t<decltype(Mask{}[0])>;
  const T a1 = s.a1, a2 = s.a2, lconst = T(1e-3), knt = T(kn);
  const T* X = s.x[0].data();
  const T* Y = s.x[1].data();
  const T* Z = s.x[2].data();
  const std::size_t np = s.np, span = s.m * np + 8;  // us: component-major, slot-major
  const Lanes zero = {};
  for (int i = lo; i + W <= hi; i += W) {
    const Lanes xo = load<Lanes>(X + i), yo = load<Lanes>(Y + i), zo = load<Lanes>(Z + i);
    Lanes eo[6], x0o[3];
    if (Shear) {
      for (int d = 0; d < 3; ++d) x0o[d] = load<Lanes>(s.x0[d].data() + i);
      for (int k = 0; k < 6; ++k) eo[k] = load<Lanes>(s.eps[k].data() + i);
    }
    for (int k = 0; k < s.m; ++k) {
      const int q = i + s.up_off[k];
      const std::size_t at = k * np + i;
      Lanes L = zero + lconst;
      Mask intact = Mask{} - 1;
      if (V == Variant::LaneMajor) {  // the W lanes' rest lengths and states, contiguous
        const std::size_t b = s.lane_at(i, k);
        typename ByteVec<W>::B st;
        std::memcpy(&st, s.state_lanes.data() + b, sizeof st);
        L = load<Lanes>(s.l0_lanes.data() + b);
        intact = reinterpret_cast<Mask>((__builtin_convertvector(st, Mask) & 1) != Mask{});
      }
      if (V == Variant::Exact) {
        // Per-bond data in the engine's layout (bonds of a particle together): lane t reads
        // bond k of particle i + t.
        for (int t = 0; t < W; ++t) {
          const std::size_t b = static_cast<std::size_t>(i + t) * s.m + k;
          L[t] = s.l0[b];
          intact[t] = -static_cast<Elem>(s.state[b] & 1);
        }
      }
      Lanes gq;
      {
        const Lanes dx = load<Lanes>(X + q) - xo, dy = load<Lanes>(Y + q) - yo, dz = load<Lanes>(Z + q) - zo;
        const Lanes r2 = dx * dx + dy * dy + dz * dz;
        const Lanes r = V == Variant::NoDivider ? r2 : sqrt_lanes(r2);
        const Lanes un = r - L;
        Lanes F = knt * un;
        F = (intact | (un < zero)) ? F : zero;
        gq = V == Variant::NoDivider ? F * r : F / r;
      }
      store(g + at, gq);
      if (Shear) {
        Lanes e[6], X0[3];
        for (int j = 0; j < 6; ++j) e[j] = eo[j] + load<Lanes>(s.eps[j].data() + q);
        for (int d = 0; d < 3; ++d) X0[d] = load<Lanes>(s.x0[d].data() + q) - x0o[d];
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
  T* VX = const_cast<T*>(s.v[0].data());
  T* VY = const_cast<T*>(s.v[1].data());
  T* VZ = const_cast<T*>(s.v[2].data());
  for (int p = lo; p + W <= hi; p += W) {
    Lanes fx = zero, fy = zero, fz = zero;
    const Lanes xo = load<Lanes>(X + p), yo = load<Lanes>(Y + p), zo = load<Lanes>(Z + p);
    for (int k = 0; k < s.c; ++k) {
      const int q = p + s.csr_off[k];
      const long at = s.csr_g[k] + p;
      const Lanes gk = load<Lanes>(g + at);
      fx += gk * (load<Lanes>(X + q) - xo);
      fy += gk * (load<Lanes>(Y + q) - yo);
      fz += gk * (load<Lanes>(Z + q) - zo);
      if (Shear) {
        const T sg = static_cast<T>(s.csr_sign[k] * hks);  // -u_s on the upper end
        fx += sg * load<Lanes>(us + at);
        fy += sg * load<Lanes>(us + span + at);
        fz += sg * load<Lanes>(us + 2 * span + at);
      }
    }
    store(VX + p, a1 * load<Lanes>(VX + p) + a2 * fx);
    store(VY + p, a1 * load<Lanes>(VY + p) + a2 * fy);
    store(VZ + p, a1 * load<Lanes>(VZ + p) + a2 * fz);
  }
}

template <Variant V, bool Shear, class T, int W>
double run(Setup<T, W>& s, int threads, int chunk_size, int steps) {
  // One bond-quantity buffer per thread (its range plus the halo below it, recomputed: no thread
  // reads what another writes).
  const int reach = s.pad - 8;
  std::vector<std::vector<T>> gbuf(threads), ubuf(threads);
  for (int t = 0; t < threads; ++t) {
    gbuf[t].assign(static_cast<std::size_t>(s.m) * s.np + 8, T(0));
    if (Shear) ubuf[t].assign(3 * (static_cast<std::size_t>(s.m) * s.np + 8), T(0));
  }
  const T dt = T(1e-6);
  // One force evaluation; then (move) the positions.
  auto step = [&](bool move) {
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num();
      // Ranges cut at multiples of W, so every lane group starts at pad + W k (lane_at).
      const long lo = s.pad + static_cast<long>(s.n) * t / threads / W * W;
      const long hi = t + 1 == threads ? s.pad + s.n : s.pad + static_cast<long>(s.n) * (t + 1) / threads / W * W;
      T* g = gbuf[t].data();
      T* us = Shear ? ubuf[t].data() : nullptr;
      const int halo = static_cast<int>(lo - (reach + W - 1) / W * W);  // whole groups of W
      chunk<V, Shear>(s, g, us, halo, static_cast<int>(lo), false);
      for (long c = lo; c < hi; c += chunk_size)
        chunk<V, Shear>(s, g, us, static_cast<int>(c), static_cast<int>(std::min(hi, c + chunk_size)), true);
      if (move) {
#pragma omp barrier
        for (long p = lo; p < hi; ++p)
          for (int d = 0; d < 3; ++d) {
            s.x[d][p] += dt * s.v[d][p];
          }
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

/// The force law written out half-bond by half-bond on particle P of a setup, with the same
/// operations as chunk.
template <bool Shear, class T, int W>
void law_force(const Setup<T, W>& s, int P, T* f) {
  const dlsm::BondNetwork& bn = s.bonds;
  const int p = P - s.pad;
  f[0] = f[1] = f[2] = T(0);
  for (int k = bn.row[p]; k < bn.row[p + 1]; ++k) {
    const int Q = bn.nbr[k] + s.pad;
    T dx[3];
    for (int d = 0; d < 3; ++d) dx[d] = s.x[d][Q] - s.x[d][P];
    // The bond's state and rest length, stored at its lower end's up slot (from the lower end's
    // side, as the bond pass computes it).
    const int lower = std::min(P, Q), upper = std::max(P, Q);
    const int slot = static_cast<int>(
        std::find(s.up_off.begin(), s.up_off.end(), upper - lower) - s.up_off.begin());
    const std::size_t b = static_cast<std::size_t>(lower) * s.m + slot;
    const bool intact = s.state[b] & dlsm::kSpringIntact;
    const T L = s.l0[b];
    T g;
    {
      T lx[3];
      for (int d = 0; d < 3; ++d) lx[d] = s.x[d][upper] - s.x[d][lower];
      const T r = std::sqrt(lx[0] * lx[0] + lx[1] * lx[1] + lx[2] * lx[2]);
      g = intact || r < L ? T(kn) * (r - L) / r : T(0);  // broken: contact only
    }
    T us[3] = {T(0), T(0), T(0)};
    if (Shear && intact) {
      T e[6], Xl[3];
      for (int j = 0; j < 6; ++j) e[j] = s.eps[j][lower] + s.eps[j][upper];
      for (int d = 0; d < 3; ++d) Xl[d] = s.x0[d][upper] - s.x0[d][lower];
      const T t0 = e[0] * Xl[0] + e[3] * Xl[1] + e[4] * Xl[2];
      const T t1 = e[3] * Xl[0] + e[1] * Xl[1] + e[5] * Xl[2];
      const T t2 = e[4] * Xl[0] + e[5] * Xl[1] + e[2] * Xl[2];
      const T sn = (Xl[0] * t0 + Xl[1] * t1 + Xl[2] * t2) / (L * L);
      us[0] = t0 - sn * Xl[0]; us[1] = t1 - sn * Xl[1]; us[2] = t2 - sn * Xl[2];
    }
    const T sign = P == lower ? T(1) : T(-1);
    for (int d = 0; d < 3; ++d) {
      f[d] += g * dx[d];
      if (Shear) f[d] += static_cast<T>(sign * hks) * us[d];
    }
  }
}

/// Whether particle p of the lattice has the interior bond pattern the probe assumes.
template <class T, int W>
bool interior(const Setup<T, W>& s, int p) {
  const dlsm::BondNetwork& bn = s.bonds;
  if (bn.row[p + 1] - bn.row[p] != s.c) return false;
  for (int k = 0; k < s.c; ++k)
    if (bn.nbr[bn.row[p] + k] - p != s.csr_off[k]) return false;
  return true;
}

/// The probe's forces on every particle with the interior bond pattern, against the force law
/// written out half-bond by half-bond (law_force): the largest difference over the largest force
/// (0 when bitwise equal). Proves the probe does the model's arithmetic.
template <Variant V, bool Shear, class T, int W>
double check_forces(Setup<T, W>& s, int threads, int chunk_size, int* checked) {
  std::vector<T> v0[3];
  for (int d = 0; d < 3; ++d) { v0[d] = s.v[d]; std::fill(s.v[d].begin(), s.v[d].end(), T(0)); }
  s.a1 = T(0); s.a2 = T(1);
  run<V, Shear>(s, threads, chunk_size, 0);  // one force evaluation: v = f
  s.a1 = T(0.999); s.a2 = T(1e-9);
  double worst = 0.0, fmax = 0.0;
  *checked = 0;
  for (int p = 0; p < s.n; ++p) {
    if (!interior(s, p)) continue;
    ++*checked;
    const int P = p + s.pad;
    T f[3];
    law_force<Shear>(s, P, f);
    for (int d = 0; d < 3; ++d) {
      // written so that a NaN difference is the worst (std::max would drop it)
      const double diff = std::abs(static_cast<double>(s.v[d][P]) - static_cast<double>(f[d]));
      if (!(diff <= worst)) worst = diff;
      fmax = std::max(fmax, std::abs(static_cast<double>(f[d])));
    }
  }
  for (int d = 0; d < 3; ++d) s.v[d] = v0[d];
  return fmax > 0.0 ? worst / fmax : 0.0;
}

struct Result {
  double rate, check;
};

template <bool Shear>
Result probe(const Setup<double, 4>& reference, const std::string& variant, int threads, int chunk_size,
             int steps) {
  Setup<double, 4> s = convert<double, 4>(reference);
  int checked = 0;
  // The exact variants are checked themselves; the others, which do not compute the model's
  // forces, by the exact kernel they simplify.
  const double chk = variant == "lane-major" ? check_forces<Variant::LaneMajor, Shear>(s, threads, chunk_size, &checked)
                                             : check_forces<Variant::Exact, Shear>(s, threads, chunk_size, &checked);
  if (checked == 0) throw std::runtime_error("no interior particle was checked");
  double rate;
  if (variant == "exact") rate = run<Variant::Exact, Shear>(s, threads, chunk_size, steps);
  else if (variant == "lane-major") rate = run<Variant::LaneMajor, Shear>(s, threads, chunk_size, steps);
  else if (variant == "no-bond-data") rate = run<Variant::NoBondData, Shear>(s, threads, chunk_size, steps);
  else rate = run<Variant::NoDivider, Shear>(s, threads, chunk_size, steps);
  return {rate, chk};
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
    if (steps < 1) throw std::invalid_argument("--steps must be >= 1");
    if (variant != "exact" && variant != "lane-major" && variant != "no-bond-data" &&
        variant != "no-divider")
      throw std::invalid_argument(
          "--variant must be exact, lane-major, no-bond-data or no-divider, not " + variant);
    if (chunk_size < 4 || chunk_size % 4)
      throw std::invalid_argument("--chunk must be a positive multiple of 4 (the lanes)");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sweep_ceiling: %s\n", e.what());
    return 2;
  }
  const Setup<double, 4> reference = make_setup(0.05, 0.001);  // the bench lattice: 50^3 particles
  const Result r = shear ? probe<true>(reference, variant, threads, chunk_size, steps)
                         : probe<false>(reference, variant, threads, chunk_size, steps);
  std::printf("{\"probe\": \"sweep_ceiling\", \"variant\": \"%s\", \"shear\": %s, "
              "\"threads\": %d, \"chunk\": %d, \"n_particles\": %d, \"n_bonds\": %zu, "
              "\"bond_updates_per_s\": %.4g, \"exact_force_check_rel_diff\": %.3g}\n",
              variant.c_str(), shear ? "true" : "false", threads, chunk_size,
              reference.n, reference.n_bonds, r.rate, r.check);
  // Exit 1 for a probe that does not do the model's arithmetic.
  return r.check == 0.0 ? 0 : 1;  // false for NaN too
}
