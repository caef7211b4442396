// Fingerprint of the engine's arithmetic: runs three small drying, cracking scenes and prints a
// hash of every bit of their final state (positions, velocities, failure events). The test
// `cross_build_bits` (CMakeLists.txt) builds this program twice, against the engine tuned for the
// build machine (-march=native) and against a generic x86-64 build, and requires the same output:
// results must not depend on the instruction set the engine was compiled for. The test
// `cross_cpu_libm_bits` runs it again with glibc's FMA and AVX2 code paths switched off (as on a
// CPU without them): results must not depend on the C library's choice of code path either.
// The first line hashes the drying law's transcendental functions over many arguments (eqs 5,
// 14): the C library's expm1 differs between those paths for about 1 argument in 1,400; the
// second the retention curve's suction (its powers).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "cracking_drying.hpp"
#include "dlsm/drying_schedule.hpp"
#include "dlsm/retention_curve.hpp"

using namespace dlsm;

namespace {

/// FNV-1a over raw bytes.
struct Hash {
  std::uint64_t h = 1469598103934665603ull;
  void add(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) { h ^= b[k]; h *= 1099511628211ull; }
  }
};

/// The jittered lattice L drying and cracking (cracking_drying.hpp) with restraints on every third
/// particle, for steps steps: the hash of its final state.
std::uint64_t run(Lattice L, bool shear, std::int64_t steps) {
  jitter(L, 0.2, 5);
  ModelParameters p = testing_::cracking_drying(L, shear, steps / 2);
  Restraints r;
  for (std::size_t q = 0; q < L.n_particles(); q += 3) r.add(static_cast<int>(q), 200.0, 1.0, 3);
  Model m(L, p, r, testing_::cracking_weak_bonds(L));
  m.advance(steps);
  Hash h;
  for (int c = 0; c < m.dim(); ++c) {
    h.add(m.position(c).data(), m.position(c).size() * sizeof(double));
    h.add(m.velocity(c).data(), m.velocity(c).size() * sizeof(double));
  }
  for (const Event& e : m.events()) {
    h.add(&e.step, sizeof e.step);
    h.add(&e.w, sizeof e.w);
    h.add(&e.bond, sizeof e.bond);
    h.add(&e.kind, sizeof e.kind);
  }
  std::printf("  %zu events", m.events().size());
  return h.h;
}

}  // namespace

/// eps_s(t) of eq 5 at 200,001 times for three exponents a (eq 14, from three eps_v^f).
std::uint64_t drying_law() {
  Hash h;
  for (double eps_v : {0.145, 0.3, 1.7}) {
    DryingSchedule d;
    d.a = exponent_from_volumetric_strain(eps_v);
    d.tau = 1.0;
    h.add(&d.a, sizeof d.a);
    for (int k = 0; k <= 200000; ++k) {
      const double e = d.shrinkage_strain(k * 5e-6);
      h.add(&e, sizeof e);
    }
  }
  for (int k = 1; k <= 100000; ++k) {
    const double a = exponent_from_volumetric_strain(k * 2.9e-5);
    h.add(&a, sizeof a);
  }
  return h.h;
}

/// The retention curve's suction strain (retention_curve.cpp: its own exp and log) at 200,001
/// water contents for four shapes n, n = 1.01 reaching the branch past S^(-1/m)'s overflow.
std::uint64_t retention_curve() {
  Hash h;
  for (double n : {1.01, 1.09, 1.37, 2.68}) {
    RetentionCurve c;
    c.residual_water = 0.1;
    c.saturated_water = 0.32;
    c.n = n;
    c.median_strain = 0.053;
    for (int k = 0; k <= 200000; ++k) {
      const double s = c.suction_strain(0.1 + k * 1.1e-6);
      h.add(&s, sizeof s);
    }
  }
  return h.h;
}

/// The C library's expm1 and log1p over the arguments of drying_law (--libm-probe): shows that
/// GLIBC_TUNABLES did switch glibc's code path, so cross_cpu_libm_bits tested something.
std::uint64_t libm_probe() {
  Hash h;
  for (int k = 0; k <= 200000; ++k) {
    const double e = std::expm1(-0.05 * k * 5e-6), l = std::log1p(-k * 4e-6);
    h.add(&e, sizeof e);
    h.add(&l, sizeof l);
  }
  return h.h;
}

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--libm-probe") == 0) {
    std::printf("C library expm1, log1p:  hash %016llx\n", static_cast<unsigned long long>(libm_probe()));
    return 0;
  }
  std::printf("drying_law:  hash %016llx\n", static_cast<unsigned long long>(drying_law()));
  std::printf("retention_curve:  hash %016llx\n", static_cast<unsigned long long>(retention_curve()));
  const struct {
    const char* name;
    Lattice lattice;
    bool shear;
  } scenes[] = {
      {"2d_shear", hexagonal_lattice(0.12, 0.04, 0.001, 0.004), true},
      {"3d_shear", cubic_lattice(0.016, 0.016, 0.008, 0.001), true},
      {"3d_central", cubic_lattice(0.016, 0.016, 0.008, 0.001), false},
  };
  for (const auto& s : scenes) {
    std::printf("%s:", s.name);
    const std::uint64_t h = run(s.lattice, s.shear, 1200);
    std::printf("  hash %016llx\n", static_cast<unsigned long long>(h));
  }
  return 0;
}
