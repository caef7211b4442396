"""Numerical stability on hard cases: each test asserts what the engine guarantees (README
"Accuracy and stability"), not only that nothing crashed."""
import numpy as np
import pytest

import dlsm
from scenes import drying, elastic_2d, elastic_3d, energy_at_integer_step


def test_time_step_at_and_above_the_stability_limit():
    sim = dlsm.build(elastic_2d(jitter=0.2))
    limit = sim.model.stable_dt()
    # At the limit: accepted, and bounded without damping. At omega_max dt = 1.98 the leapfrog's
    # shadow energy of the top mode is about 1 / (1 - (omega dt / 2)^2) = 45 times its own, so
    # the total oscillates far above its start (3.6-8.2 times, measured 2026-12-24) but does not
    # grow; a mode past the limit would grow geometrically, by orders of magnitude in 2,000 steps.
    ok = dlsm.build(elastic_2d(jitter=0.2, dt=0.999 * limit, damping_ratio=0.0)).model
    rng = np.random.default_rng(0)
    ok.position(0)[:] += 1e-6 * rng.standard_normal(ok.n_particles)
    e0 = ok.elastic_energy()
    energy = np.array([energy_at_integer_step(ok, 100)[1] for _ in range(20)]) / e0
    assert energy.max() < 50
    with pytest.raises(ValueError, match="above the stability limit"):
        dlsm.build(elastic_2d(jitter=0.2, dt=1.01 * limit))


@pytest.mark.parametrize("value,message", [(float("nan"), "NaN velocity"), (1e6, "more than d/4")])
def test_nan_or_runaway_motion_stops_the_run_with_a_clear_error(value, message):
    m = dlsm.build(elastic_2d(jitter=0.2)).model
    m.advance(10)
    m.velocity(0)[7] = value
    with pytest.raises(dlsm.NumericalInstabilityError, match=message):
        m.advance(100)
    assert m.step <= 10 + 64  # stopped at the next health check, not at the end


@pytest.mark.parametrize("nu,formulation", [(0.49, "plane_strain"), (0.3, "3d"), (0.35, "plane_stress"),
                                            (0.499, "3d")])
def test_nu_with_negative_shear_stiffness_is_refused_with_the_reason(nu, formulation):
    s = elastic_3d(nu=nu) if formulation == "3d" else elastic_2d(nu=nu, formulation=formulation)
    with pytest.raises(ValueError, match="nu") as err:
        dlsm.build(s)
    assert "allowed" in str(err.value)


@pytest.mark.parametrize("nu", [0.25, 1 / 3 - 1e-9])
def test_nu_at_the_limits_runs_stably_for_long(nu):
    s = elastic_2d(nu=nu, formulation="plane_stress" if nu > 0.3 else "plane_strain", jitter=0.2,
                   damping_ratio=0.0)
    m = dlsm.build(s).model
    rng = np.random.default_rng(1)
    m.position(0)[:] += 1e-6 * rng.standard_normal(m.n_particles)
    e0 = m.elastic_energy()  # at rest
    energy = np.array([energy_at_integer_step(m, 1000)[1] for _ in range(50)]) / e0
    # Central differences conserve a shadow energy within O((omega dt)^2) of the true one, so
    # the total oscillates about a constant: bounded, and no drift between the halves of
    # 50,000 steps (measured 2026-12-24: 8-11 % above the start, drift 0.09 %).
    assert energy.max() < 1.3 and energy.min() > 0.7
    assert abs(energy[25:].mean() - energy[:25].mean()) < 1e-2


def test_shattered_lattice_of_loose_particles():
    """Every spring broken (tiny strength, fast drying, strong base): the particles become loose,
    interact only by compression contact and must stay finite, with zero strain (no bonds)."""
    s = drying(elastic_2d(jitter=0.2), random_ratio=1.0, kappa=0.1, air_entry_stress=500.0,
               tensile_strength=1.0, steps=3000, relax_steps=2000)
    s["restraint"] = {"base": {"region": "all", "stiffness": 5e7, "strength": 1e9}}
    sim = dlsm.build(s)
    sim.model.advance(5000)
    assert sim.model.count_broken_springs() == sim.model.n_bonds
    assert np.isfinite(sim.model.compute_forces()).all()
    assert np.isfinite(sim.displacement).all()


def test_particles_left_with_one_or_two_bonds_stay_finite():
    """A sparse chain-like strip (two rows) dried hard: particles have 1-3 bonds; degenerate local
    strains are zero, never NaN, and the run completes."""
    s = drying(elastic_2d(nx=40, ny=2, jitter=0.2), random_ratio=0.5, kappa=0.5, steps=3000)
    s["restraint"] = {"base": {"region": "ends", "stiffness": 1e9, "strength": 1e9}}
    ds = dlsm.run_scene(s)
    assert np.isfinite(ds.displacement.values).all()
    assert ds.n_broken.values[-1] > 0


def test_random_ratio_one_is_the_homogeneous_soil_with_the_weak_threshold():
    """r = 1 makes every water bond weak: bit for bit the r = 0 run with sigma_s* lowered to
    kappa sigma_s* (no heterogeneity is left, whatever the ratio's name suggests)."""
    def scene(r, sigma):
        s = drying(elastic_2d(jitter=0.05), random_ratio=r, kappa=0.6, air_entry_stress=sigma,
                   tensile_strength=500.0, steps=3000)
        s["restraint"] = {"base": {"region": "ends", "stiffness": 1e9, "strength": 1e9}}
        return s

    a = dlsm.run_scene(scene(1.0, 5.0e3))
    b = dlsm.run_scene(scene(0.0, 0.6 * 5.0e3))
    assert a.sizes["event"] > 0
    assert np.array_equal(a.event_bond.values, b.event_bond.values)
    assert np.array_equal(a.displacement.values, b.displacement.values)


def test_drying_far_beyond_the_calibrated_range():
    """eps_v^f = 0.9 (30 % linear shrinkage, 6x the calibrated value), free: still a uniform
    shrinkage within 0.5 % with no failure."""
    s = drying(elastic_2d(jitter=0.2), random_ratio=0.3, steps=6000, relax_steps=2000,
               air_entry_stress=1e6)
    s["drying"]["eps_v_final"] = 0.9
    ds = dlsm.run_scene(s)
    assert ds.eps_s.values[-1] == pytest.approx(0.3, rel=1e-12)
    assert ds.strain_length.values[-1] == pytest.approx(0.3, rel=5e-3)
    assert ds.bond_broken.values.sum() == 0


def test_restraint_a_million_times_stiffer_than_the_lattice():
    """The stable step follows the stiffest spring (the restraint): the run stays stable and the
    restrained particles do not move."""
    base = elastic_2d(jitter=0.2)
    soft = dlsm.build(base)
    k_n = soft.model.parameters.k_n
    area = soft.lattice.volume / soft.lattice.n_particles / soft.lattice.thickness
    s = drying(base, random_ratio=0.0, air_entry_stress=1e9, tensile_strength=None, steps=2000)
    s["restraint"] = {"base": {"region": "ends", "stiffness": 1e6 * k_n / area, "strength": 1e12}}
    sim = dlsm.build(s)
    # omega_max^2 lies between the restraint's k_r / m and k_r / m plus the lattice's own
    # omega_max^2 (Weyl's inequality for a sum of two stiffnesses), 1e-6 of it here, so the
    # engine's limit 2 / sqrt(1.02 omega_max^2) (its 2 % margin) is that of k_r / m alone.
    omega2_restraint = 1e6 * k_n / sim.model.particle_mass
    assert sim.model.stable_dt() == pytest.approx(2 / np.sqrt(1.02 * omega2_restraint), rel=1e-5)
    sim.model.advance(3000)
    u = np.abs(sim.displacement).max(axis=1)
    x = np.asarray(sim.model.reference_position(0))
    ends = (x < 1e-3) | (x > sim.lattice.extent[0] - 1e-3)
    assert u[ends].max() < 1e-4 * u[~ends].max()
    assert np.isfinite(u).all()


def test_a_million_steps_undamped_energy_stays_bounded():
    m = dlsm.build(elastic_2d(nx=4, ny=4, nu=0.25, formulation="plane_strain", jitter=0.2,
                              damping_ratio=0.0)).model
    rng = np.random.default_rng(4)
    m.position(0)[:] += 1e-6 * rng.standard_normal(m.n_particles)
    e0 = m.elastic_energy()  # at rest
    energy = np.array([energy_at_integer_step(m, 10_000)[1] for _ in range(100)]) / e0
    assert m.step == 1_000_000
    # Bounded about a constant shadow energy, and no secular drift between the first and the
    # last half million steps (measured 2026-12-24 for seeds 4-6: 2-16 % above the start,
    # drift 0.03-0.3 %).
    assert energy.max() < 1.3 and energy.min() > 0.7
    assert abs(energy[50:].mean() - energy[:50].mean()) < 1e-2


def test_a_million_steps_damped_comes_to_rest():
    m = dlsm.build(elastic_2d(nx=4, ny=4, nu=0.25, formulation="plane_strain", jitter=0.2,
                              damping_ratio=0.5)).model
    rng = np.random.default_rng(4)
    m.position(0)[:] += 1e-6 * rng.standard_normal(m.n_particles)
    m.advance(1_000_000)
    assert m.kinetic_energy() < 1e-20 * m.particle_mass
    assert m.elastic_energy() < 1e-25


@pytest.mark.parametrize("steps", [300, 600])
def test_violent_cracking_stays_stable(steps):
    """Drying in a few hundred steps shatters a restrained plate dynamically. Cracking leaves
    near-colinear bond pairs whose least-squares strain would be ill-conditioned; the engine
    drops those (zero strain) so the step chosen at the start stays stable."""
    s = drying(elastic_2d(nx=70, ny=70, jitter=0.1), random_ratio=0.2, kappa=0.6,
               air_entry_stress=4.0e3, tensile_strength=800.0, steps=steps, relax_steps=steps)
    s["restraint"] = {"base": {"region": "all", "stiffness": 5e7, "strength": 2e3}}
    ds = dlsm.run_scene(s)
    assert ds.n_broken.values[-1] > 0.1 * ds.sizes["bond"]
    assert np.isfinite(ds.displacement.values).all()
    # Calming down: the relaxation leaves under 1 % of the peak kinetic energy (measured
    # 2026-12-24: 1.2e-3 after 300 relaxation steps, 3.8e-6 after 600).
    assert ds.kinetic_energy.values[-1] < 1e-2 * ds.kinetic_energy.values.max()
