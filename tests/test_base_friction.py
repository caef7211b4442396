"""Friction and adhesion on the mould floor between the notches (restraint.base.friction).

Truths: the springs are elastic-perfectly plastic, so with zero strength they carry no force and
the run is the one without them, bit for bit (at the same time step); their capacity is strength
x plan area per particle, on exactly the particles outside the notches; a stiff strong floor
holds the soil in place, a weak one lets it slip part of the way."""
import copy

import numpy as np
import pytest

import dlsm
from dlsm.errors import SceneError
from dlsm.simulation import restraint_arrays
from scenes import drying, elastic_2d

NOTCHES = {"region": "notches", "components": "x", "notch_spacing": 0.01, "notch_width": 0.002,
           "stiffness": 1e9, "strength": 1e6}


def notched_bar(friction=None, r=0.0, tensile_strength=None):
    s = elastic_2d(nx=30, ny=6)
    s = drying(s, random_ratio=r, tensile_strength=tensile_strength, steps=3000, relax_steps=500)
    s["restraint"] = {"base": dict(NOTCHES)}
    if friction is not None:
        s["restraint"]["base"]["friction"] = dict(friction)
    return s


def test_friction_springs_sit_between_the_notches_with_their_capacity():
    scene = dlsm.load_scene(notched_bar({"stiffness": 2e6, "strength": 300.0}))
    sim = dlsm.build(scene)
    lat = sim.lattice
    particle, stiffness, capacity, mask = restraint_arrays(scene, lat)
    area = lat.volume / lat.n_particles / lat.thickness
    friction = np.isclose(capacity, 300.0 * area, rtol=1e-12)
    assert friction.sum() > 0 and (~friction).sum() > 0
    assert np.allclose(stiffness[friction], 2e6 * area) and np.all(mask[friction] == 0b011)
    assert np.all(mask[~friction] == 0b001)  # the notches act along x only
    # Every particle has one restraint: notch or floor.
    assert len(np.unique(particle)) == len(particle) == lat.n_particles


def test_zero_strength_is_a_free_floor_bit_for_bit():
    """At the same time step (the floor's stiffness lowers the stability limit, so dt is given)."""
    free_scene = notched_bar(None, r=0.2, tensile_strength=1.5e3)
    dt = 0.5 * dlsm.build(free_scene).dt
    free_scene["solver"]["dt"] = dt
    zero_scene = notched_bar({"stiffness": 2e6, "strength": 0.0}, r=0.2, tensile_strength=1.5e3)
    zero_scene["solver"]["dt"] = dt
    free, zero = dlsm.run_scene(free_scene), dlsm.run_scene(zero_scene)
    assert free.n_broken.values.max() > 0  # it cracks: the comparison covers failures too
    assert np.array_equal(free.displacement.values, zero.displacement.values)
    assert np.array_equal(free.bond_broken.values, zero.bond_broken.values)


def test_a_strong_floor_holds_the_soil_and_a_weak_one_slips():
    """Mean |u| after drying of the particles between the notches: a floor far stiffer (1e12 Pa/m,
    about 1,000 k_n per particle) and stronger than the shrinkage stress holds them (elastic
    springs only), a weak one (springs capped at 50 Pa) lets them slip part of the way."""
    between = restraint_arrays(dlsm.load_scene(notched_bar({"stiffness": 1.0, "strength": 1.0})),
                               dlsm.build(notched_bar(None)).lattice)
    between = between[0][between[3] == 0b011]
    shrink = {}
    for name, friction in (("free", None), ("weak", {"stiffness": 2e6, "strength": 50.0}),
                           ("strong", {"stiffness": 1e12, "strength": 1e6})):
        sim = dlsm.build(notched_bar(friction))
        sim.model.advance(3500)
        shrink[name] = float(np.abs(sim.displacement[between]).mean())
    assert shrink["strong"] < 0.01 * shrink["free"]
    assert shrink["strong"] < shrink["weak"] < shrink["free"]


def test_friction_needs_the_notched_floor():
    scene = notched_bar({"stiffness": 2e6, "strength": 10.0})
    scene["restraint"]["base"] = {"region": "all", "stiffness": 1e6, "strength": 100.0,
                                  "friction": {"stiffness": 2e6, "strength": 10.0}}
    with pytest.raises(SceneError, match="restraint.base.friction"):
        dlsm.build(scene)
    scene = notched_bar({"stiffness": 2e6})
    with pytest.raises(SceneError, match="restraint.base.friction.strength is missing"):
        dlsm.build(copy.deepcopy(scene))


@pytest.mark.parametrize("model", ["2d", "3d"])
def test_each_mould_wall_holds_its_own_area(model):
    """The wall springs of a side sum to the wall's stiffness per area times the side's length x
    depth (within the corners' shares), along the hexagonal rows and across them alike (before
    2026-12-25 every particle took d h, so the sides across the rows held 2 / sqrt(3) of theirs)."""
    from dlsm.scene import validate_scene
    from scenes import elastic_3d

    scene = elastic_2d(nx=20, ny=24) if model == "2d" else elastic_3d(n=10)
    scene["restraint"] = {"walls": {"stiffness": 1.0e9, "strength": 1.0e6}}
    lat = dlsm.build(scene).lattice
    parts, stiff, _, _ = restraint_arrays(validate_scene(scene), lat)
    x = lat.x0[parts, :2]
    lx, ly = lat.extent[:2]
    depth = lat.thickness if model == "2d" else lat.extent[2]
    d = lat.spacing
    for on, length in ((x[:, 0] < d, ly), (x[:, 1] < d, lx)):
        assert stiff[on].sum() == pytest.approx(1.0e9 * length * depth, rel=2.0 / on.sum())
