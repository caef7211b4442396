"""The float32 step (solver.precision = float32) against independent truths and the float64 path:
free shrinkage, energy over a million undamped steps, the same bits for any thread count, and the
scene's refusals."""
import copy

import numpy as np
import pytest

import dlsm
from scenes import drying, elastic_2d, elastic_3d
from test_determinism import cracking_scene
from test_drying import bond_elongation


def in_float32(scene):
    s = copy.deepcopy(scene)
    s["solver"]["precision"] = "float32"
    return s


@pytest.mark.parametrize("base", [elastic_2d(jitter=0.2), elastic_3d(n=6, jitter=0.2)], ids=["2d", "3d"])
def test_free_shrinkage_within_1e_5_of_float64(base):
    """Unrestrained drying: every bond shortens by eps_s l0 (test_drying.py). The float32 strain of
    every bond is that of float64 to 1e-5 of eps_s (the issue asks 1e-4), and both follow the schedule."""
    scene = drying(base, random_ratio=0.3, kappa=0.5, steps=4000, relax_steps=1000)
    strains = {}
    for precision in ("float64", "float32"):
        s = copy.deepcopy(scene)
        s["solver"]["precision"] = precision
        sim = dlsm.build(s)
        assert sim.model.single_precision == (precision == "float32")
        sim.model.advance(5000)
        eps_s = sim.model.parameters.drying.shrinkage_strain(sim.model.time)
        strains[precision] = -bond_elongation(sim.model) / np.asarray(sim.model.bond_l0) / eps_s
        assert np.abs(strains[precision] - 1).max() < 1e-3
    assert np.abs(strains["float32"] - strains["float64"]).max() < 1e-5  # measured 6.6e-7 (2d), 3.9e-7 (3d)


def test_a_million_undamped_steps_keep_the_energy_bounded_in_float32():
    """As test_hard_cases.py's float64 test: leapfrog keeps a shadow energy, so the energy
    oscillates but does not drift; float32 rounding must not make it drift either."""
    m = dlsm.build(in_float32(elastic_2d(nx=4, ny=4, nu=0.25, formulation="plane_strain", jitter=0.2,
                                         damping_ratio=0.0))).model
    assert m.single_precision
    rng = np.random.default_rng(4)
    m.position(0)[:] += 1e-6 * rng.standard_normal(m.n_particles)
    e0 = m.kinetic_energy() + m.elastic_energy()
    energy = []
    for _ in range(10):
        m.advance(100_000)
        energy.append(m.kinetic_energy() + m.elastic_energy())
    assert m.step == 1_000_000
    assert max(energy) < 1.3 * e0 and min(energy) > 0.7 * e0


def test_same_bits_for_one_and_two_threads_in_float32():
    scene = in_float32(cracking_scene())
    a, b = dlsm.run_scene(scene, threads=1), dlsm.run_scene(scene, threads=2)
    assert a.attrs["scene.solver.precision"] == "float32"
    assert a.n_broken.values[-1] > 0
    for name in ("displacement", "event_step", "event_bond", "event_kind", "kinetic_energy",
                 "elastic_energy", "bond_broken"):
        assert np.array_equal(a[name].values, b[name].values), name


def test_precision_is_checked_by_name():
    scene = elastic_2d()
    scene["solver"]["precision"] = "float16"
    with pytest.raises(dlsm.SceneError, match="solver.precision.*float16.*float64.*float32"):
        dlsm.build(scene)
    soft = drying(elastic_2d(), tensile_strength=1.5e3)
    soft["material"].update(failure_law="softening", fracture_energy=0.5)
    soft["solver"]["precision"] = "float32"
    with pytest.raises(dlsm.SceneError, match="solver.precision.*float32.*float64 for material.failure_law"):
        dlsm.build(soft)
