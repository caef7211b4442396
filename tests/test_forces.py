"""Force laws against independent truths: rigid motions, Newton's third law, energy gradients."""
import numpy as np
import pytest

import dlsm
from scenes import drying, elastic_2d, elastic_3d


def set_displacement(model, u):
    for c in range(model.dim):
        model.position(c)[:] = model.reference_position(c) + u[:, c]


def x0_of(model):
    return np.stack([np.asarray(model.reference_position(c)) for c in range(model.dim)], axis=1)


@pytest.mark.parametrize("scene", [elastic_3d(jitter=0.2), elastic_2d(jitter=0.2)], ids=["3d", "2d"])
def test_rigid_translation_gives_zero_force(scene):
    m = dlsm.build(scene).model
    x0 = x0_of(m)
    set_displacement(m, np.tile(np.array([1e-4, -2e-4, 3e-4][: m.dim]), (len(x0), 1)))
    f = m.compute_forces()
    assert np.abs(f).max() < 1e-12 * m.parameters.k_n * 1e-3


@pytest.mark.parametrize("scene", [elastic_3d(jitter=0.2), elastic_2d(jitter=0.2)], ids=["3d", "2d"])
def test_rigid_rotation_force_is_second_order(scene):
    """Normal springs are exactly invariant under finite rotation; the DLSM shear spring uses the
    small-strain tensor sym(G) = (cos theta - 1) diag(1, 1, 0): in 2D that strain is isotropic and
    gives no shear displacement (exact invariance); in 3D it leaves a force of order theta^2."""
    m = dlsm.build(scene).model
    x0 = x0_of(m)
    c = x0.mean(0)
    scale = m.parameters.k_n * 1e-3  # k_n d: force of a unit strain

    def force(theta):
        R = np.eye(m.dim)
        R[0, 0] = R[1, 1] = np.cos(theta)
        R[0, 1], R[1, 0] = -np.sin(theta), np.sin(theta)
        set_displacement(m, (x0 - c) @ R.T + c - x0)
        return np.abs(m.compute_forces()).max() / scale

    f1, f2 = force(1e-3), force(2e-3)
    if m.dim == 2:
        assert f1 < 1e-10 and f2 < 1e-10
    else:
        assert f1 < 1e-5  # << theta = 1e-3: no first-order term
        assert f2 / f1 == pytest.approx(4.0, rel=0.05)  # theta^2 scaling


@pytest.mark.parametrize("scene", [elastic_3d(jitter=0.2), elastic_2d(jitter=0.2),
                                   drying(elastic_2d(jitter=0.2), random_ratio=0.3)],
                         ids=["3d", "2d", "2d-water"])
def test_forces_sum_to_zero(scene):
    m = dlsm.build(scene).model
    rng = np.random.default_rng(3)
    set_displacement(m, 1e-5 * rng.standard_normal((m.n_particles, m.dim)))
    f = m.compute_forces()
    assert np.abs(f.sum(0)).max() < 1e-12 * np.abs(f).sum()
    assert np.abs(f).max() > 0  # the check is not vacuous


def with_base(scene, k=2e6):
    scene["restraint"] = {"base": {"region": "all", "stiffness": k, "strength": 1e9}}
    return scene


@pytest.mark.parametrize("scene", [with_base(elastic_3d(nu=0.25, jitter=0.2)),
                                   with_base(elastic_2d(nu=0.25, formulation="plane_strain", jitter=0.2))],
                         ids=["3d", "2d"])
def test_normal_and_restraint_forces_are_energy_gradients(scene):
    """k_s = 0 (nu = 1/4): forces must be -dE/du; checked by central finite differences."""
    m = dlsm.build(scene).model
    assert m.parameters.k_s == 0.0 and "restraint" in m.laws
    rng = np.random.default_rng(5)
    u = 2e-5 * rng.standard_normal((m.n_particles, m.dim))
    set_displacement(m, u)
    f = m.compute_forces()
    h = 1e-9
    for p in rng.choice(m.n_particles, 8, replace=False):
        for c in range(m.dim):
            up = u.copy(); up[p, c] += h
            um = u.copy(); um[p, c] -= h
            set_displacement(m, up); ep = m.elastic_energy()
            set_displacement(m, um); em = m.elastic_energy()
            fd = -(ep - em) / (2 * h)
            assert fd == pytest.approx(f[p, c], rel=1e-5, abs=1e-9 * np.abs(f).max())


def test_restraint_slips_at_its_strength():
    """Elastic - perfectly plastic base: pushed far past its slip displacement, every restraint
    spring carries exactly its capacity (strength x area) and its anchor has moved."""
    s = elastic_2d(jitter=0.2)
    strength, stiffness = 50.0, 1e8
    s["restraint"] = {"base": {"region": "all", "stiffness": stiffness, "strength": strength}}
    sim = dlsm.build(s)
    m = sim.model
    area = sim.lattice.volume / sim.lattice.n_particles / sim.lattice.thickness
    cap = strength * area
    delta = 100 * cap / (stiffness * area)  # 100 x the elastic slip displacement
    m.position(0)[:] += delta  # rigid translation: no lattice force, only restraint forces
    m.advance(1)  # the step's return mapping slides the anchors
    f = m.compute_forces()
    assert np.abs(np.linalg.norm(f, axis=1) / cap - 1).max() < 0.02
    assert np.all(f[:, 0] < 0)  # pulling back towards the (moved) anchors


def test_each_law_runs_only_where_the_scene_uses_it():
    assert dlsm.build(elastic_3d(nu=0.25)).model.laws == "normal"
    assert dlsm.build(elastic_3d(nu=0.2)).model.laws == "normal+shear"
    wet = drying(elastic_2d(), random_ratio=0.1, tensile_strength=None)
    assert dlsm.build(wet).model.laws == "normal+shear+water"
    wet["restraint"] = {"base": {"region": "ends", "stiffness": 1e6, "strength": 1e3}}
    assert dlsm.build(wet).model.laws == "normal+shear+water+restraint"


@pytest.mark.parametrize("scene", [elastic_3d(nu=0.2, jitter=0.2), elastic_2d(nu=0.2, jitter=0.2)], ids=["3d", "2d"])
def test_shear_spring_energy_under_a_uniform_strain_is_the_closed_form(scene):
    """An affine displacement u = eps x: every particle's local strain is eps, each spring's shear
    elongation l0 (eps n0 - (n0 . eps n0) n0) and its normal one l0 n0 . eps n0 (to first order);
    the engine's energy against that sum in numpy, with k_s > 0 (nu < 1/4)."""
    sim = dlsm.build(scene)
    m = sim.model
    k_n, k_s = m.parameters.k_n, m.parameters.k_s
    assert k_s > 0.0
    rng = np.random.default_rng(3)
    a = 1e-6 * rng.standard_normal((m.dim, m.dim))
    eps = 0.5 * (a + a.T)
    x0 = x0_of(m)
    set_displacement(m, x0 @ eps.T)
    i, j = np.asarray(sim.lattice.bonds).T
    X = x0[j] - x0[i]
    l0 = np.linalg.norm(X, axis=1)
    n0 = X / l0[:, None]
    t = n0 @ eps.T
    sn = np.einsum("bc,bc->b", n0, t)
    us = l0[:, None] * (t - sn[:, None] * n0)
    shear = 0.5 * k_s * np.sum(us * us)
    normal = 0.5 * k_n * np.sum((np.linalg.norm(X + X @ eps.T, axis=1) - l0) ** 2)
    assert m.elastic_energy() == pytest.approx(shear + normal, rel=1e-9)
    assert shear > 0.1 * normal  # the shear springs carry a part the test can see
