"""Cauchy-Born calibration (paper eqs 1-3, DESIGN 3.2) checked by patch tests: a homogeneous strain
applied to the lattice must give back the continuum stress of E and nu."""
import numpy as np
import pytest

from dlsm import _core

F = _core.Formulation


def test_formulas_match_paper_equations():
    E, nu, a = 2.0e5, 0.2, 1500.0
    k = _core.calibrate(E, nu, a, F.three_d)
    assert k.k_n == pytest.approx(3 * E / (a * (1 - 2 * nu)), rel=1e-15)
    assert k.k_s == pytest.approx(3 * (1 - 4 * nu) * E / (a * (1 + nu) * (1 - 2 * nu)), rel=1e-15)
    assert _core.calibrate(E, 0.25, a, F.three_d).k_s == 0.0  # nu = 1/4: central springs only
    assert _core.calibrate(E, 1 / 3, a, F.plane_stress).k_s == 0.0


@pytest.mark.parametrize("form,nu", [(F.three_d, 0.3), (F.plane_strain, 0.26), (F.plane_stress, 0.34),
                                     (F.three_d, -1.0), (F.three_d, 0.5)])
def test_refuses_nu_with_negative_shear_stiffness(form, nu):
    with pytest.raises(ValueError, match="nu"):
        _core.calibrate(1e5, nu, 100.0, form)


def interior_particle(lat):
    x0 = lat.x0
    centre = np.array(lat.extent[: lat.dim]) / 2
    return int(np.argmin(((x0 - centre) ** 2).sum(1)))


def local_alpha(lat, p):
    """A particle's own alpha: its half-bonds' l0^2 over its cell volume (eq 3 per particle)."""
    l, bonds = lat.rest_lengths(), lat.bonds
    return (l[(bonds == p).any(1)] ** 2).sum() / 2 / (lat.volume / lat.n_particles)


def moduli_from_stiffness(s, shear, form):
    C11, C12 = s[0, 0], s[1, 1]
    if form == F.plane_stress:
        nu_r = C12 / C11
        return C11 * (1 - nu_r**2), nu_r, shear
    # 3D and plane strain: C11 = E(1-nu)/((1+nu)(1-2nu)), C12 = E nu/((1+nu)(1-2nu))
    nu_r = C12 / (C11 + C12)
    return C11 * (1 + nu_r) * (1 - 2 * nu_r) / (1 - nu_r), nu_r, shear


def patch_moduli(lat, form, E, nu, particles=None, alpha=None):
    """Apply +-h homogeneous strains (the central difference removes the geometric nonlinearity)
    and read the stiffness of the virial stress of each particle; return rows (E, nu, G)."""
    x0 = lat.x0
    ps = [interior_particle(lat)] if particles is None else list(particles)
    k = _core.calibrate(E, nu, local_alpha(lat, ps[0]) if alpha is None else alpha, form)
    prm = _core.ModelParameters()  # every value explicit: the engine has no defaults
    prm.k_n, prm.k_s, prm.density = k.k_n, k.k_s, 1000.0
    prm.damping, prm.dt, prm.dt_safety = 0.0, 0.0, 0.5
    prm.water_bonds = prm.spring_failure = False
    prm.drying_steps, prm.relax_steps, prm.hold_duration = 1, 0, 0.0
    m = _core.Model(lat, prm, _core.Restraints(), np.zeros(0, np.int32))
    dim, h = lat.dim, 1e-6

    def stresses(eps):
        for c in range(dim):
            m.position(c)[:] = x0[:, c] + (x0 @ eps.T)[:, c]
        return np.array([m.particle_stress(p) for p in ps])

    e = np.zeros((dim, dim))
    e[0, 0] = h
    s = (stresses(e) - stresses(-e)) / (2 * h)  # d sigma / d eps_xx
    g = np.zeros((dim, dim))
    g[0, 1] = g[1, 0] = h
    shear = (stresses(g) - stresses(-g))[:, 0, 1] / (2 * h) / 2  # G = sigma_xy / (2 eps_xy)
    return np.array([moduli_from_stiffness(s[i], shear[i], form) for i in range(len(ps))])


@pytest.mark.parametrize("nu", [0.0, 0.1, 0.2, 0.25, -0.3])
def test_patch_cubic_3d_recovers_E_and_nu(nu):
    lat = _core.cubic_lattice(0.008, 0.008, 0.008, 0.001)
    E = 1e5
    E_r, nu_r, G = patch_moduli(lat, F.three_d, E, nu)[0]
    assert abs(E_r / E - 1) < 1e-9
    assert abs(nu_r - nu) < 1e-9
    assert abs(G / (E / (2 * (1 + nu))) - 1) < 1e-9  # isotropy: the shear modulus too


@pytest.mark.parametrize("form,nu", [(F.plane_stress, 0.0), (F.plane_stress, 0.2), (F.plane_stress, 0.3),
                                     (F.plane_strain, 0.2), (F.plane_strain, 0.25)])
def test_patch_hexagonal_2d_recovers_E_and_nu(form, nu):
    lat = _core.hexagonal_lattice(0.012, 0.012, 0.001, 0.01)
    E = 1e5
    E_r, nu_r, G = patch_moduli(lat, form, E, nu)[0]
    assert abs(E_r / E - 1) < 1e-9
    assert abs(nu_r - nu) < 1e-9
    assert abs(G / (E / (2 * (1 + nu))) - 1) < 1e-9


def test_patch_error_on_jittered_packings_is_measured():
    """Irregular packings are only near-isotropic. Calibrate with the mean alpha of the interior
    particles and compare the mean interior stiffness (the homogenised response) with E and nu."""
    rows = []
    for jit in (0.0, 0.1, 0.2, 0.3):
        lat = _core.hexagonal_lattice(0.03, 0.03, 0.001, 0.01)
        _core.jitter(lat, jit, 7)
        x0 = lat.x0
        inner = np.flatnonzero(((x0 > 0.006) & (x0 < 0.024)).all(1))
        alpha = np.mean([local_alpha(lat, p) for p in inner])
        res = patch_moduli(lat, F.plane_stress, 1e5, 0.2, inner, alpha=alpha)
        E_err, nu_err = res[:, 0].mean() / 1e5 - 1, res[:, 1].mean() - 0.2
        rows.append((jit, E_err, nu_err))
        print(f"jitter {jit:.1f} d: mean E error {E_err:+.3%}, nu error {nu_err:+.4f}, "
              f"scatter of particle E {res[:, 0].std() / 1e5:.2%}")
    assert abs(rows[0][1]) < 1e-9 and abs(rows[0][2]) < 1e-9  # regular: exact
    # Disorder costs accuracy, growing with the jitter amplitude; moderate at the default 0.2 d.
    assert abs(rows[1][1]) < abs(rows[3][1])
    assert abs(rows[2][1]) < 0.01 and abs(rows[2][2]) < 0.005
