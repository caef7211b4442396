"""The DLSM shear spring in 3D: stability of the assembled stiffness, against the independent truth
that an elastic body has no mode of negative energy apart from its six rigid motions.

The stiffness K = -df/du is assembled column by column from the engine's own forces (central
differences at the reference state, where the forces are linear in u). The DLSM shear force uses
the particles' local strain, so K is not exactly symmetric; its eigenvalues are checked as they
are. K is linear in the two spring constants, K = k_n K_n + k_s K_s, which gives the stiffness of
a lattice with k_s < 0 (nu > 1/4, which the engine refuses) from two that it builds."""
import numpy as np
import pytest

from pathlib import Path

import dlsm
from dlsm.scene import load_scene
from scenes import elastic_3d


def stiffness(nu, seed=1, n=4, jitter=0.2):
    """(K, k_n, k_s) of a jittered n^3 lattice at Poisson's ratio nu."""
    scene = elastic_3d(n=n, nu=nu, jitter=jitter)
    scene["seed"] = seed
    m = dlsm.build(scene).model
    dim, count = m.dim, m.n_particles
    x0 = np.stack([np.asarray(m.reference_position(c)) for c in range(dim)], axis=1)
    h = 1e-9 * scene["geometry"]["spacing"]
    K = np.zeros((count * dim, count * dim))
    for p in range(count):
        for c in range(dim):
            for sign in (1.0, -1.0):
                for cc in range(dim):
                    m.position(cc)[:] = x0[:, cc]
                m.position(c)[p] = x0[p, c] + sign * h
                K[:, p * dim + c] -= sign * m.compute_forces().reshape(-1) / (2 * h)
    return K, m.parameters.k_n, m.parameters.k_s


def spring_parts(seed=1):
    """K_n and K_s (stiffness per unit k_n and per unit k_s) of one lattice."""
    central, kn_central, ks_central = stiffness(0.25, seed)
    assert ks_central == 0.0
    k_n_part = central / kn_central
    shear, kn_shear, ks_shear = stiffness(0.2, seed)
    return k_n_part, (shear - kn_shear * k_n_part) / ks_shear


def ratio_ks_kn(nu):
    """k_s / k_n of the 3D calibration (paper eqs 1-2): (1 - 4 nu) / (1 + nu)."""
    return (1 - 4 * nu) / (1 + nu)


def spectrum(K):
    w = np.linalg.eigvals(K)
    scale = np.abs(w).max()
    return w, scale


@pytest.mark.parametrize("seed", [1, 2])
@pytest.mark.parametrize("nu", [0.0, 0.1, 0.2])
def test_active_shear_springs_leave_no_unstable_mode(nu, seed):
    K, k_n, k_s = stiffness(nu, seed)
    assert k_s == pytest.approx(ratio_ks_kn(nu) * k_n)
    w, scale = spectrum(K)
    # Six rigid modes (three translations, three rotations to first order) and nothing else at
    # zero; no eigenvalue with a negative real part. The asymmetry of the DLSM shear force leaves
    # small imaginary parts (below 1 % of the largest eigenvalue; they grow with k_s), which make
    # the undamped lattice flutter (test below).
    assert np.sum(np.abs(w) < 1e-9 * scale) == 6
    assert w.real.min() > -1e-9 * scale
    assert np.abs(w.imag).max() < 1e-2 * scale
    # ... and the asymmetry is there: the shear force is not an energy gradient.
    assert np.abs(K - K.T).max() > 1e-4 * np.abs(K).max()
    assert np.abs(w.imag).max() > 1e-6 * scale
    smallest_deformation = np.sort(np.abs(w))[6]
    assert smallest_deformation > 1e-3 * scale


def test_stiffness_is_linear_in_the_spring_constants():
    """The superposition below is exact: K at nu = 0.1 equals k_n K_n + k_s K_s built from the
    lattices at nu = 1/4 and 0.2 (a consistency check of the decomposition)."""
    k_n_part, k_s_part = spring_parts()
    K, k_n, k_s = stiffness(0.1)
    assert np.abs(K - (k_n * k_n_part + k_s * k_s_part)).max() < 1e-6 * np.abs(K).max()


def test_negative_shear_springs_stay_stable_up_to_about_nu_0_4_on_intact_lattices():
    """What nu > 1/4 (k_s < 0) would do on an intact jittered lattice: the stiffness keeps no
    negative mode up to nu = 0.4 and has one at nu = 0.45. The engine still refuses nu > 1/4 in
    3D: a cracked lattice, whose particles lose bonds and whose local strains are estimated from
    fewer neighbours, is not covered by this check (docs/model.md)."""
    for seed in (1, 2):
        k_n_part, k_s_part = spring_parts(seed)
        lowest = {}
        for nu in (0.3, 0.35, 0.4, 0.45):
            w, scale = spectrum(k_n_part + ratio_ks_kn(nu) * k_s_part)
            lowest[nu] = w.real.min() / scale
        assert min(lowest[nu] for nu in (0.3, 0.35, 0.4)) > -1e-9, lowest
        assert lowest[0.45] < -1e-4, lowest


def _perturbed(damping_ratio, dt_safety=0.5, d=1e-3):
    m = dlsm.build(elastic_3d(n=3, d=d, nu=0.2, jitter=0.2, damping_ratio=damping_ratio, dt_safety=dt_safety)).model
    assert "shear" in m.laws
    rng = np.random.default_rng(4)
    m.position(0)[:] += 1e-6 * d / 1e-3 * rng.standard_normal(m.n_particles)
    return m


def smallest_study_damping():
    """The lightest mass-proportional damping coefficient [1/s] of any study: se_damping's
    zeta = 0.1 on the 295 mm bar (the plates' zeta = 0.5 on 300 mm gives about 5 times more)."""
    scene = load_scene(Path(__file__).parents[1] / "config" / "scenes" / "restrained_bar.yaml").to_dict()
    scene["solver"]["damping_ratio"] = 0.1  # a copy: a validated scene is read-only
    return dlsm.build(scene).model.parameters.damping


def test_the_studies_damping_outweighs_the_flutter():
    """At the scenes' spacing (d = 2 mm) and the lightest damping any study uses (the same
    coefficient in 1/s, not the same ratio: the ratio refers to each body's fundamental mode), a
    lattice with active shear springs comes to rest instead of fluttering (200,000 steps)."""
    c = smallest_study_damping()
    unit = _perturbed(1.0, d=2e-3).parameters.damping
    m = _perturbed(c / unit, d=2e-3)
    assert m.parameters.damping == pytest.approx(c)
    energy = [m.kinetic_energy() + m.elastic_energy()]
    for _ in range(10):
        m.advance(20_000)
        energy.append(m.kinetic_energy() + m.elastic_energy())
    assert m.step == 200_000
    # It falls by nine orders within the first 20,000 steps and stays there; undamped, the same
    # lattice blows up within 5 s of model time (23 s are run here).
    assert max(energy[1:]) < 1e-9 * energy[0]


def time_to_blow_up(dt_safety):
    m = _perturbed(0.0, dt_safety)
    with pytest.raises(dlsm.NumericalInstabilityError):
        m.advance(2_000_000)
    return m.time


def test_undamped_shear_springs_flutter_at_a_rate_the_time_step_does_not_set():
    """The DLSM shear force acts on the two particles of a bond from their local strains, which
    depend on their other neighbours too: it is not the gradient of the shear energy, so the
    undamped lattice gains energy (flutter of the complex eigenvalue pairs above) and blows up.
    The model time it takes does not depend on the time step (within 20 % between dt_safety 0.5
    and 0.25): it is the model's, not the integrator's. Damping removes it (test above)."""
    t_coarse, t_fine = time_to_blow_up(0.5), time_to_blow_up(0.25)
    assert t_fine == pytest.approx(t_coarse, rel=0.2)
