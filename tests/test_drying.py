"""Drying physics against analytic truths: free shrinkage, a bar with fixed ends, one weak bond."""
import numpy as np
import pytest

import dlsm
from scenes import drying, elastic_2d, elastic_3d, irregular_2d


def bond_elongation(model):
    """u_n = |x_j - x_i| - l0 of every bond."""
    i, j = np.asarray(model.bond_i), np.asarray(model.bond_j)
    dx = np.stack([np.asarray(model.position(c))[j] - np.asarray(model.position(c))[i]
                   for c in range(model.dim)], axis=1)
    return np.linalg.norm(dx, axis=1) - np.asarray(model.bond_l0)


@pytest.mark.parametrize("base", [elastic_2d(jitter=0.2), elastic_3d(n=6, jitter=0.2), irregular_2d()],
                         ids=["2d", "3d", "2d-irregular"])
@pytest.mark.parametrize("r", [0.0, 0.3, 1.0])
def test_free_shrinkage_follows_the_schedule_and_never_cracks(base, r):
    """Unrestrained drying: every bond shortens by eps_s(t) l0 (the water force is balanced by the
    spring), so no water bond reaches air entry and no spring breaks, for any random ratio."""
    scene = drying(base, random_ratio=r, kappa=0.5, steps=4000, relax_steps=1000)
    ds = dlsm.run_scene(scene)
    sim = dlsm.build(scene)
    sim.model.advance(5000)
    eps_s = sim.model.parameters.drying.shrinkage_strain(sim.model.time)
    assert eps_s == pytest.approx(0.145 / 3, rel=1e-12)  # eq 14: eps_s(tau) = eps_v^f / 3
    strain = -bond_elongation(sim.model) / np.asarray(sim.model.bond_l0)
    assert np.abs(strain / eps_s - 1).max() < 1e-3
    assert int(ds.sizes["event"]) == 0 and ds.n_broken.values.max() == 0
    assert ds.n_water_failed.values.max() == 0
    # The body-level strains of the time series track the schedule all along (quasi-static).
    assert np.abs(ds.strain_length.values - ds.eps_s.values).max() < 0.01 * eps_s


def chain(n=20, d=1e-3, r=0.0, air_entry_stress=6.0e3, tensile_strength=500.0, kappa=0.5, k_end=1e10,
          steps=6000):
    """A single row of particles (3D lattice of cross-section 1 x 1) with both ends tied by stiff
    springs. Its particles have colinear bonds only: the local strain is degenerate (set to 0)."""
    s = elastic_3d(n=1, d=d, nu=0.2)
    s["geometry"].update(length=n * d)
    s = drying(s, random_ratio=r, kappa=kappa, air_entry_stress=air_entry_stress,
               tensile_strength=tensile_strength, steps=steps, relax_steps=2000)
    s["restraint"] = {"base": {"region": "ends", "stiffness": k_end, "strength": 1e12}}
    return s


def test_bar_with_fixed_ends_carries_the_suction_tension():
    """Springs in series: with end springs k_r, bond tension T = k_n eps_s l0 / (1 + 2 k_n / (k_r (n-1)))
    (T = k_n eps_s l0 for rigid ends, paper eq 9a with u_n -> 0), before any air entry."""
    scene = chain(air_entry_stress=1e9, tensile_strength=1e9)  # no failure in this run
    sim = dlsm.build(scene)
    m = sim.model
    assert not np.isnan(m.compute_forces()).any()
    m.advance(3000)
    for _ in range(3):
        m.advance(200)
        eps_s = m.parameters.drying.shrinkage_strain(m.time)
        l0 = np.asarray(m.bond_l0)
        tension = m.parameters.k_n * (bond_elongation(m) + eps_s * l0)
        k_r = 1e10 * 1e-6  # stiffness [Pa/m] x plan area d^2
        n_b = m.n_bonds
        expected = m.parameters.k_n * eps_s * l0 / (1 + 2 * m.parameters.k_n / (k_r * n_b))
        assert tension == pytest.approx(expected, rel=2e-3)
        assert tension.min() > 0.99 * m.parameters.k_n * eps_s * l0.min() / (1 + 2 * m.parameters.k_n / (k_r * n_b))


def test_one_weak_bond_gives_exactly_one_crack():
    scene = chain(r=1 / 19)  # 19 bonds: exactly one weak water bond
    ds = dlsm.run_scene(scene)
    weak = np.flatnonzero(ds.bond_weak.values)
    assert len(weak) == 1
    broken = np.flatnonzero(ds.bond_broken.values)
    assert broken.tolist() == weak.tolist()  # the crack is where air entered first
    kinds = ds.event_kind.values
    assert (kinds == 2).sum() == 1
    first_water = ds.event_step.values[kinds == 1].min()
    assert ds.event_step.values[kinds == 2][0] >= first_water  # claim C7: air entry first


def test_no_heterogeneity_no_crack():
    """Paper Fig 9e: with r = 0 every water bond fails at once at air entry, so no bond is left
    pulling on a drained neighbour and no spring breaks."""
    scene = chain(r=0.0, air_entry_stress=4.0e3)
    ds = dlsm.run_scene(scene)
    kinds = ds.event_kind.values
    assert (kinds == 1).sum() == 19  # all water bonds drained ...
    assert len(np.unique(ds.event_step.values[kinds == 1])) == 1  # ... in the same step
    assert (kinds == 2).sum() == 0 and ds.bond_broken.values.sum() == 0
