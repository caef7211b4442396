"""The irregular packing and the relaxed patch test that measures its elastic constants.

Independent truths: on the regular hexagonal lattice the affine field is an equilibrium, so the
relaxed patch test must return the continuum E and nu that eqs 1-2 were derived for (converging
as the sample's edge layer shrinks); an isotropic packing has no preferred bond direction (its
6-fold harmonic vanishes, the hexagonal lattice's is 1); the calibrated springs must carry over
to another sample of the same packing (the calibration is a property of the packing, not of one
sample); an unrestrained body under uniform eigenstrain carries no stress (tests/test_drying.py
runs the free-shrinkage test on this packing too)."""
import numpy as np
import pytest

import dlsm
from dlsm import _core
from dlsm.analysis.measure.crack_orientation import harmonic_amplitude
from dlsm.errors import SceneError
from dlsm.packing import RADIUS_PER_D, irregular_lattice
from dlsm.spring_calibration import (calibrated_springs, elastic_model, moduli, patch_sample,
                                     relaxed_stiffness, stiffness_matrix)
from scenes import drying, irregular_2d

E = 1.0e5
H = 0.01  # layer thickness of the samples [m]


def bond_angles(lattice) -> np.ndarray:
    """Direction of every bond in the plane, in [0, 180) degrees."""
    x, b = lattice.x0, lattice.bonds
    v = x[b[:, 1], :2] - x[b[:, 0], :2]
    return np.degrees(np.arctan2(v[:, 1], v[:, 0])) % 180.0


def stiffness_tensor(lattice, k_n: float, k_s: float) -> np.ndarray:
    """C of a 2D lattice with springs k_n, k_s (one relaxed patch test)."""
    return relaxed_stiffness(patch_sample(lattice), k_n, k_s)


def test_irregular_packing_density_spacing_and_bonds():
    d = 1e-3
    lat = irregular_lattice(0.04, 0.04, d, H, seed=3)
    hexagonal = _core.hexagonal_lattice(0.04, 0.04, d, H)
    # d keeps its meaning: about the hexagonal lattice's number of particles.
    assert lat.n_particles == pytest.approx(hexagonal.n_particles, rel=0.04)
    x, b = lat.x0, lat.bonds
    from scipy.spatial import cKDTree

    nearest = cKDTree(x).query(x, k=2)[0][:, 1]
    assert nearest.min() >= RADIUS_PER_D * d * (1 - 1e-9)  # the Poisson-disk minimum distance
    assert np.all(b[:, 0] < b[:, 1]) and len(np.unique(b, axis=0)) == len(b)
    assert np.bincount(b.ravel(), minlength=lat.n_particles).min() >= 2  # nothing floats free
    assert lat.volume == pytest.approx(0.04 * 0.04 * H)
    # Same seed, same packing; another seed, another.
    again = irregular_lattice(0.04, 0.04, d, H, seed=3)
    assert np.array_equal(again.x0, x) and np.array_equal(again.bonds, b)
    assert not np.array_equal(irregular_lattice(0.04, 0.04, d, H, seed=4).x0[:10], x[:10])


def test_irregular_bonds_have_no_preferred_direction():
    lat = irregular_lattice(0.06, 0.06, 1e-3, H, seed=5)
    angles = bond_angles(lat)
    w = np.ones_like(angles)
    hexagonal = _core.hexagonal_lattice(0.06, 0.06, 1e-3, H)
    assert harmonic_amplitude(bond_angles(hexagonal), np.ones(hexagonal.n_bonds), 6) == pytest.approx(1.0)
    # ~12,000 bonds: an isotropic set gives |<exp(6 i theta)>| of order 1 / sqrt(n) ~ 0.01.
    assert harmonic_amplitude(angles, w, 6) < 0.04
    assert harmonic_amplitude(angles, w, 4) < 0.04
    hist = np.histogram(angles, bins=12, range=(0, 180))[0]
    assert hist.min() > 0.85 * hist.mean() and hist.max() < 1.15 * hist.mean()


@pytest.mark.parametrize("nu", [0.0, 0.2, 0.3])
def test_relaxed_patch_test_recovers_the_hexagonal_lattice_constants(nu):
    """eqs 1-2 are exact for the hexagonal lattice: the patch test gives E and nu back, up to the
    edge layer of the finite sample (its alpha includes the missing bonds at the edge), an error
    that falls as the sample grows."""
    errors = []
    for size in (12, 24):
        lat = _core.hexagonal_lattice(size * 1e-3, size * 1e-3, 1e-3, H)
        k = _core.calibrate(E, nu, lat.alpha(), _core.Formulation.plane_stress)
        m = moduli(stiffness_tensor(lat, k.k_n, k.k_s), "plane_stress")
        errors.append(max(abs(m.E / E - 1), abs(m.nu - nu)))
        assert m.anisotropy < 0.03
        assert m.G == pytest.approx(E / (2 * (1 + nu)), rel=0.02)
    assert errors[0] < 0.01 and errors[1] < 0.6 * errors[0]


def test_stiffness_is_linear_in_the_springs_but_relaxed_C_is_not():
    """The engine's K is k_n K_n + k_s K_s (checked on a model built with both springs against the
    parts the patch sample assembles); the relaxed C of an irregular packing is not linear in
    them, which is why the calibration iterates."""
    lat = irregular_lattice(0.012, 0.012, 1e-3, H, seed=7)
    sample = patch_sample(lat)
    K = stiffness_matrix(elastic_model(lat, 1.2, 0.5))
    combined = (1.2 * sample.K_n + 0.5 * sample.K_s).toarray()
    assert np.abs(K - combined).max() < 1e-9 * np.abs(K).max()
    C = relaxed_stiffness(sample, 1.2, 0.5)
    A, B = relaxed_stiffness(sample, 1.0, 0.0), relaxed_stiffness(sample, 1.0, 1.0) - relaxed_stiffness(sample, 1.0, 0.0)
    assert np.abs(C - (1.2 * A + 0.5 * B)).max() > 1e-3 * np.abs(C).max()


def test_eqs_1_2_overestimate_the_irregular_packing_and_the_patch_test_corrects_it():
    d, nu = 1e-3, 0.25
    sample = irregular_lattice(30 * d, 30 * d, d, H, seed=11)
    k = _core.calibrate(E, nu, sample.alpha(), _core.Formulation.plane_stress)
    assumed = moduli(stiffness_tensor(sample, k.k_n, k.k_s), "plane_stress")
    # Why disorder softens it (minimum potential energy): relaxing the inner particles can only
    # lower the energy of a boundary strain, so C_affine - C_relaxed is positive semidefinite,
    # C_affine = U^T K U / V with every particle moved by the homogeneous strain.
    patch = patch_sample(sample)
    K = k.k_n * patch.K_n + k.k_s * patch.K_s
    strains = (np.array([[1, 0], [0, 0]]), np.array([[0, 0], [0, 1]]), np.array([[0, 0.5], [0.5, 0]]))
    U = np.stack([(patch.x @ eps.T).reshape(-1) for eps in strains], axis=1)
    affine = U.T @ (K @ U) / sample.volume
    relaxed = relaxed_stiffness(patch, k.k_n, k.k_s)
    gap = np.linalg.eigvalsh(affine - 0.5 * (relaxed + relaxed.T))
    assert gap.min() > -1e-9 * np.abs(affine).max() and gap.max() > 1e-3 * np.abs(affine).max()
    # Regression bounds (measured 2026-12-17): E 0.89 E and nu 0.25 -> 0.21.
    assert assumed.E < 0.95 * E and assumed.nu < 0.23
    k_n, k_s, central = calibrated_springs(sample, E, nu, "plane_stress")
    assert k_s > 0 and central.nu > nu
    own = moduli(stiffness_tensor(sample, k_n, k_s), "plane_stress")
    assert own.E == pytest.approx(E, rel=1e-6) and own.nu == pytest.approx(nu, abs=1e-6)
    # The springs carry over to a larger sample of the same packing with another seed (measured
    # 2026-12-17 on three seeds: E within 0.6 %, nu within 0.005; the bounds leave room).
    other = irregular_lattice(40 * d, 40 * d, d, H, seed=12)
    m = moduli(stiffness_tensor(other, k_n, k_s), "plane_stress")
    assert m.E == pytest.approx(E, rel=0.02) and m.nu == pytest.approx(nu, abs=0.01)
    assert m.anisotropy < 0.08  # isotropic within the sample's scatter (0.12 at 12 d, 0.05 at 30 d)


def test_nu_beyond_the_packings_reach_is_refused_with_its_limit():
    sample = irregular_lattice(0.02, 0.02, 1e-3, H, seed=11)
    with pytest.raises(ValueError, match=r"material.nu = 0.33 is beyond.*allowed material.nu <= 0\.2[789]\d"):
        calibrated_springs(sample, E, 0.33, "plane_stress")
    with pytest.raises(ValueError, match=r"plane_strain.*allowed material.nu <= 0\.2[0-3]\d"):
        calibrated_springs(sample, E, 0.25, "plane_strain")


def test_scene_build_uses_the_patch_test_springs():
    sim = dlsm.build(irregular_2d(n=20, nu=0.2))
    k = _core.calibrate(E, 0.2, sim.lattice.alpha(), _core.Formulation.plane_stress)
    assert sim.k_n > 1.05 * k.k_n  # stiffer than eqs 1-2 to give the continuum's E
    assert sim.model.parameters.k_n == sim.k_n
    # ... and they do: the springs were calibrated on a sample of the same packing, and on the
    # scene's own lattice they give E and nu within the transfer bounds above, where those of
    # eqs 1-2 miss E by more than 5 %.
    own = moduli(stiffness_tensor(sim.lattice, sim.k_n, sim.k_s), "plane_stress")
    assert own.E == pytest.approx(E, rel=0.02) and own.nu == pytest.approx(0.2, abs=0.01)
    assumed = moduli(stiffness_tensor(sim.lattice, k.k_n, k.k_s), "plane_stress")
    assert abs(assumed.E / E - 1) > 0.05


@pytest.mark.parametrize("change,match", [
    ({"geometry": {"model": "3d", "length": 0.01, "width": 0.01, "thickness": 0.01, "spacing": 1e-3},
      "material": {"formulation": None}}, "packing.kind"),
    ({"packing": {"kind": "irregular", "jitter": 0.1}}, "packing.jitter"),
    ({"material": {"nu": 0.3}}, r"material.nu = 0.3 is invalid: allowed \(-1, 0.28\] for packing.kind = irregular"),
    ({"material": {"failure_law": "softening", "fracture_energy": 1.0, "tensile_strength": 1e3}},
     "material.failure_law"),
])
def test_scene_refuses_what_the_irregular_packing_does_not_support(change, match):
    scene = drying(irregular_2d(), tensile_strength=1e3)
    for section, values in change.items():
        for key, value in values.items():
            if value is None:
                scene[section].pop(key, None)
            else:
                scene[section][key] = value
    with pytest.raises(SceneError, match=match):
        dlsm.build(scene)


def test_packed_lattice_refuses_bad_topology():
    x = np.array([[0.0, 0.0], [1e-3, 0.0], [0.0, 1e-3]])
    ok = np.array([[0, 1], [0, 2], [1, 2]], np.int32)
    assert _core.packed_lattice(2, x, ok, 1e-3, H, [2e-3, 2e-3]).n_bonds == 3
    for bonds, match in [([[0, 2], [0, 1]], "sorted"), ([[1, 0]], "i < j"), ([[0, 3]], "i < j"),
                         ([[0, 1], [0, 1]], "no repeats")]:
        with pytest.raises(ValueError, match=match):
            _core.packed_lattice(2, x, np.array(bonds, np.int32), 1e-3, H, [2e-3, 2e-3])
    with pytest.raises(ValueError, match="coincide"):
        _core.packed_lattice(2, np.array([[0.0, 0.0], [0.0, 0.0]]), np.array([[0, 1]], np.int32),
                             1e-3, H, [1e-3, 1e-3])
