"""The softening failure law (material.failure_law: softening): a 2D bar whose middle
cross-section is forced to crack (its two halves moved apart), and the energy its springs dissipate equals the
fracture energy G_f times the cracked section (width x thickness) whatever the spacing d
(docs/model.md, "Fracture energy (softening law)"); the brittle law is the default and dissipates
nothing; a spacing whose softening would snap back is refused, naming the largest spacing."""
import math

import numpy as np
import pytest

from dlsm.errors import SceneError
from dlsm.simulation import build

E, NU, SIGMA_T, G_F = 95528.5, 0.3, 3700.0, 1.0  # Pa, -, Pa, J/m^2
LENGTH, WIDTH, H = 0.012, 0.08, 0.012  # m


def bar(d, length=LENGTH, width=WIDTH, **material):
    mat = {"E": E, "nu": NU, "density": 1936.0, "formulation": "plane_stress",
           "tensile_strength": SIGMA_T, "failure_law": "softening", "fracture_energy": G_F}
    mat.update(material)
    return {"name": "bar", "geometry": {"model": "2d", "length": length, "width": width, "thickness": H,
                                        "spacing": d},
            "material": mat, "restraint": {}, "solver": {"steps": 1, "damping_ratio": 0.5},
            "output": {"samples": 1, "frames": 1}}


def pull_apart(d, steps=200):
    """The bar's middle cross-section x = L/2 forced to crack: the half beyond it moved rigidly
    along x away from the other, in `steps` engine steps (displacement control of every
    particle), until every spring across is past u_f (a diagonal opens by half the gap), then
    held. Returns (simulation, bonds across the section)."""
    sim = build(bar(d), threads=1)
    m = sim.model
    x0 = np.asarray(m.reference_position(0)).copy()
    y0 = np.asarray(m.reference_position(1)).copy()
    bi, bj = np.asarray(m.bond_i), np.asarray(m.bond_j)
    xc = 0.5 * sim.lattice.extent[0]
    across = np.flatnonzero((np.minimum(x0[bi], x0[bj]) < xc) & (np.maximum(x0[bi], x0[bj]) > xc))
    right = x0 > xc
    gap_end = 2.6 * m.parameters.softening_strain * d
    x, y, vx, vy = m.position(0), m.position(1), m.velocity(0), m.velocity(1)
    for s in range(steps + 10):
        x[:] = x0 + right * gap_end * min(s + 1, steps) / steps
        y[:] = y0
        vx[:] = 0.0
        vy[:] = 0.0
        m.advance(1)
    return sim, across


@pytest.mark.parametrize("d", [0.002, 0.001, 0.0005])
def test_one_crack_dissipates_the_fracture_energy_times_its_section(d):
    sim, across = pull_apart(d)
    m = sim.model
    state = np.asarray(m.bond_state)
    broken = np.flatnonzero((state & 1) == 0)
    assert set(broken) == set(across), "the crack is the forced section, nothing else"
    # Every spring of the section is past u_f: each dissipated k_n u* u_f / 2 (exactly).
    l0 = np.asarray(m.bond_l0)[across]
    p = m.parameters
    per_bond = 0.5 * m.parameters.k_n * (p.failure_strain * l0) * (p.softening_strain * l0)
    assert m.dissipated_energy() == pytest.approx(per_bond.sum(), rel=1e-12)
    section = sim.lattice.extent[1] * H  # width x thickness [m^2]
    ratio = m.dissipated_energy() / (G_F * section)
    print(f"d = {d * 1e3:g} mm: {len(across)} springs cut, dissipated {m.dissipated_energy():.6g} J, "
          f"G_f x section {G_F * section:.6g} J, ratio {ratio:.5f}")
    # The edge rows own half a diagonal less: (2 n_rows - 1) / (2 n_rows) of the section.
    assert ratio == pytest.approx(1.0, abs=0.02)
    n_rows = sim.lattice.shape[1]
    assert ratio == pytest.approx((2 * n_rows - 1) / (2 * n_rows), rel=1e-9)


def test_snap_back_spacing_is_refused_naming_the_largest_spacing():
    # u_f = 3 (1 - nu) G_f / (2 sigma_t) of an axial bond (2D plane stress, ideal alpha): the
    # largest spacing is u_f / eps_t = 3 (1 - nu) G_f E / (2 sigma_t^2) = 7.3 mm here.
    d_max = 3 * (1 - NU) * G_F * E / (2 * SIGMA_T**2)
    with pytest.raises(SceneError, match="geometry.spacing") as err:
        build(bar(0.01, length=0.4, width=0.4))  # large: alpha, k_n close to the ideal lattice's
    msg = str(err.value)
    assert "snap back" in msg and "largest spacing allowed is d <" in msg
    named = float(msg.split("largest spacing allowed is d < ")[1].split(" m")[0])
    assert named == pytest.approx(d_max, rel=0.05)  # edge rows lower alpha a little
    build(bar(0.5 * d_max))  # well below it: accepted


def test_brittle_is_the_default_and_dissipates_nothing():
    scene = bar(0.002)
    del scene["material"]["failure_law"], scene["material"]["fracture_energy"]
    sim = build(scene)
    assert sim.scene["material"]["failure_law"] == "brittle"
    assert sim.model.laws == "normal+shear+failure"
    assert sim.model.parameters.failure_law.name == "brittle"
    assert sim.model.dissipated_energy() == 0.0
    with pytest.raises(SceneError, match="material.fracture_energy"):
        build(bar(0.002, failure_law="brittle"))
    with pytest.raises(SceneError, match="material.fracture_energy is missing"):
        scene = bar(0.002)
        del scene["material"]["fracture_energy"]
        build(scene)


def drying_cracking_bar():
    """A drying bar restrained at its ends that cracks with the softening law in 3,000 steps."""
    scene = bar(0.002, length=0.06, width=0.02)
    scene["material"].update(air_entry_stress=5072.4)
    scene["drying"] = {"law": "exponential", "eps_v_final": 0.145, "w0": 0.3187, "w_final": 0.22}
    scene["heterogeneity"] = {"random_ratio": 0.1, "kappa": 0.73}
    scene["restraint"] = {"base": {"region": "ends", "stiffness": 1e9, "strength": 1e6}}
    scene["solver"] = {"steps": 3000, "damping_ratio": 0.5}
    scene["seed"] = 3
    return scene


def test_dissipated_energy_is_a_run_series_that_never_falls():
    """The run's dissipated-energy series ends at the model's total, which is above zero on a bar
    that cracks, and never falls: a softening spring's dissipation is irreversible."""
    from dlsm.dataset import SERIES
    from dlsm.simulation import run

    assert SERIES[-1][0] == "dissipated_energy"
    sim = build(drying_cracking_bar() | {"output": {"samples": 30, "frames": 1}})
    rows = run(sim)["series"]
    energy = np.array([r[-1] for r in rows])
    assert len(rows[0]) == len(SERIES)
    assert energy[-1] > 0 and energy[-1] == sim.model.dissipated_energy()
    assert np.all(np.diff(energy) >= 0)
    assert energy[0] < energy[-1]


def test_softening_runs_bitwise_the_same_for_any_thread_count():
    """A drying, restrained bar that cracks with the softening law: the same bits (positions,
    bond histories, dissipated energy) for 1 and 2 threads, like the brittle law."""
    scene = drying_cracking_bar()
    out = []
    for threads in (1, 2):
        sim = build(scene, threads=threads)
        sim.model.advance(3000)
        m = sim.model
        out.append((np.array(m.position(0)), np.array(m.position(1)), np.array(m.bond_state),
                    np.array(m.max_elongation), m.dissipated_energy()))
    a, b = out
    assert a[4] > 0, "the bar must soften somewhere for the test to mean anything"
    for u, v in zip(a[:4], b[:4]):
        assert np.array_equal(u, v)
    assert a[4] == b[4]


def bar3d(d, side=0.048, length=0.006):
    """A 3D bar (simple cubic + face diagonals, nu = 1/4) with the softening law."""
    return {"name": "bar3d", "geometry": {"model": "3d", "length": length, "width": side, "thickness": side,
                                          "spacing": d},
            "material": {"E": E, "nu": 0.25, "density": 1936.0, "formulation": "3d", "tensile_strength": SIGMA_T,
                         "failure_law": "softening", "fracture_energy": G_F},
            "restraint": {}, "solver": {"steps": 1, "damping_ratio": 0.5}, "output": {"samples": 1, "frames": 1}}


@pytest.mark.parametrize("d", [0.001, 0.00075, 0.0005])
def test_one_crack_in_3d_dissipates_the_fracture_energy_times_its_section(d):
    """The same forced crack through a 3D bar: G_f x section within 2 %, and exactly 1 - 8 / (9 n)
    of it with n particles across: a crack normal to x cuts per particle the axial bond (l0^2 =
    d^2) and four face diagonals (2 d^2 each), 9 d^2 in all; a particle on each of the four free
    faces along the crack has one diagonal fewer."""
    sim = build(bar3d(d), threads=2)
    m = sim.model
    ref = [np.asarray(m.reference_position(k)).copy() for k in range(3)]
    bi, bj = np.asarray(m.bond_i), np.asarray(m.bond_j)
    xc = 0.5 * sim.lattice.extent[0]
    across = np.flatnonzero((np.minimum(ref[0][bi], ref[0][bj]) < xc) & (np.maximum(ref[0][bi], ref[0][bj]) > xc))
    right = ref[0] > xc
    gap_end = 2.6 * m.parameters.softening_strain * d
    pos = [m.position(k) for k in range(3)]
    vel = [m.velocity(k) for k in range(3)]
    steps = 200
    for s in range(steps + 10):
        pos[0][:] = ref[0] + right * gap_end * min(s + 1, steps) / steps
        pos[1][:], pos[2][:] = ref[1], ref[2]
        for v in vel:
            v[:] = 0.0
        m.advance(1)
    broken = np.flatnonzero((np.asarray(m.bond_state) & 1) == 0)
    assert set(broken) == set(across), "the crack is the forced section, nothing else"
    ext = sim.lattice.extent
    ratio = m.dissipated_energy() / (G_F * ext[1] * ext[2])
    n = sim.lattice.shape[1]
    assert ratio == pytest.approx(1.0 - 8.0 / (9.0 * n), rel=1e-9)
    assert ratio == pytest.approx(1.0, abs=0.02)
