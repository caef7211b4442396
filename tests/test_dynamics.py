"""Time integration against independent truths: energy conservation and the P-wave speed."""
import numpy as np
import pytest

import dlsm
from scenes import elastic_2d, elastic_3d, energy_at_integer_step


def energy_history(scene, steps, every, amplitude=1e-5, seed=2):
    """(kinetic, total) energy every `every` steps after a random initial displacement, both at
    integer steps: v_n = (v_{n-1/2} + v_{n+1/2}) / 2 is paired with x_n."""
    m = dlsm.build(scene).model
    rng = np.random.default_rng(seed)
    for c in range(m.dim):
        m.position(c)[:] += amplitude * rng.standard_normal(m.n_particles)
    return np.array([energy_at_integer_step(m, every) for _ in range(steps // every)])


@pytest.mark.parametrize("make", [lambda s: elastic_3d(n=6, nu=0.25, jitter=0.2, damping_ratio=0.0, dt_safety=s),
                                  lambda s: elastic_2d(nu=0.25, formulation="plane_strain", jitter=0.2,
                                                       damping_ratio=0.0, dt_safety=s)], ids=["3d", "2d"])
def test_undamped_energy_is_conserved(make):
    """Central differences are symplectic: without damping the energy of conservative springs
    (k_s = 0 at nu = 1/4) oscillates by O(dt^2) and does not drift. Halving dt must cut the
    oscillation about fourfold."""
    spread = []
    for safety in (0.4, 0.2):
        e = energy_history(make(safety), int(8000 * 0.2 / safety), 20)[:, 1]
        n = len(e) // 5
        assert abs(e[-n:].mean() / e[:n].mean() - 1) < 1e-3  # no secular drift
        spread.append(np.abs(e / e.mean() - 1).max())
    print(f"energy oscillation {spread[0]:.2e} at dt_safety 0.4, {spread[1]:.2e} at 0.2")
    assert spread[0] < 0.02
    assert 3 < spread[0] / spread[1] < 5


def test_damped_system_comes_to_rest():
    """Central springs (k_s = 0): the damped lattice returns to rest. (With k_s > 0 the DLSM
    small-strain shear spring exerts an O(theta^2) couple under rigid rotation, see README.)"""
    ke = energy_history(elastic_3d(n=6, nu=0.25, jitter=0.2, damping_ratio=1.0), 4000, 10)[:, 0]
    assert ke[-1] < 1e-12 * ke.max()


def longitudinal_period(n, d=1e-3, rows=7):
    """Free-free strip of n particles along x, plane stress with nu = 0 (no lateral coupling), so
    the bar speed is sqrt(E/rho). Start in the fundamental mode u = A cos(pi x / L) and time the
    period of the end displacement."""
    scene = elastic_2d(nx=n, ny=rows, d=d, nu=0.0, damping_ratio=0.0, dt_safety=0.2)
    sim = dlsm.build(scene)
    m = sim.model
    L = sim.lattice.extent[0]
    x = np.asarray(m.reference_position(0))
    m.position(0)[:] = x + 1e-7 * np.cos(np.pi * x / L)
    c_bar = np.sqrt(scene["material"]["E"] / scene["material"]["density"])
    T_exact = 2 * L / c_bar
    end = np.flatnonzero(x > L - d)
    steps = int(1.6 * T_exact / m.dt)
    u_end, t = [], []
    for _ in range(steps):
        m.advance(1)
        u_end.append(np.mean(m.position(0)[end] - x[end]))
        t.append(m.time)
    u_end, t = np.array(u_end), np.array(t)
    # Zero crossings, linearly interpolated: half a period apart.
    s = np.flatnonzero(np.sign(u_end[:-1]) != np.sign(u_end[1:]))
    tz = t[s] - u_end[s] * (t[s + 1] - t[s]) / (u_end[s + 1] - u_end[s])
    return 2 * np.mean(np.diff(tz)), T_exact


def test_p_wave_speed_converges_to_bar_speed():
    """Against sqrt(E/rho): the lattice dispersion error falls with particles per wavelength; the
    free edges of a strip of few rows add a bias that falls with the number of rows."""
    errors = []
    for n in (10, 20, 40):
        T, T_exact = longitudinal_period(n)
        err = T_exact / T - 1  # relative error of the wave speed
        errors.append(abs(err))
        print(f"{2 * n:4d} particles per wavelength, 7 rows: wave speed error {err:+.3%}")
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 0.04
    by_rows = []
    for rows in (3, 7, 15):
        T, T_exact = longitudinal_period(40, rows=rows)
        by_rows.append(abs(T_exact / T - 1))
        print(f"  80 particles per wavelength, {rows:2d} rows: wave speed error {by_rows[-1]:+.3%}")
    assert by_rows[0] > by_rows[1] > by_rows[2]
    assert by_rows[2] < 0.025


def test_damping_does_not_depend_on_the_time_step():
    """Mass-proportional damping is a physical coefficient [1/s]: the kinetic energy after the
    same physical time is the same for two time steps (to the O(dt^2) integration error)."""
    def ke_after(safety, t_end=0.02):
        s = elastic_3d(n=6, nu=0.25, jitter=0.2, damping_ratio=0.05, dt_safety=safety)
        m = dlsm.build(s).model
        x = np.asarray(m.reference_position(0))
        m.position(0)[:] = x + 1e-6 * np.sin(np.pi * x / x.max())
        m.advance(int(round(t_end / m.dt)))
        return m.kinetic_energy() + m.elastic_energy(), m.dt

    (e1, dt1), (e2, dt2) = ke_after(0.4), ke_after(0.2)
    assert dt1 == pytest.approx(2 * dt2, rel=1e-9)
    assert e1 == pytest.approx(e2, rel=0.05)
