"""The water bond's suction from the retention curve (heterogeneity.suction: retention_curve;
docs/model.md, "Suction from the retention curve"): the engine's curve against the closed form
of van Genuchten (1980), its anchor at the calibrated bulk air entry, the refusals, and the
drained share of a free body's water bonds against the curve itself."""
from __future__ import annotations

import numpy as np
import pytest

from dlsm import _core
from dlsm.errors import SceneError
from dlsm.scene import read_scene_file, validate_scene
from dlsm.simulation import build
from dlsm.suction_curve import bulk_air_entry_water, residual_water, retention_curve


def demo(**het) -> dict:
    scene = read_scene_file("config/scenes/demo.yaml")
    scene["heterogeneity"].update(het)
    return scene


def closed_form_suction(w, w_r, w_s, n, median):
    """s(w) = median psi(S_e) / psi(1/2) with S_e = 1 / (1 + (a psi)^n)^m inverted (numpy)."""
    m = 1.0 - 1.0 / n
    S = (np.asarray(w) - w_r) / (w_s - w_r)
    psi = (S ** (-1.0 / m) - 1.0) ** (1.0 / n)
    return median * psi / ((0.5 ** (-1.0 / m) - 1.0) ** (1.0 / n))


def test_engine_curve_is_van_genuchtens_closed_form():
    c = _core.RetentionCurve()
    c.residual_water, c.saturated_water, c.n, c.median_strain = 0.1, 0.32, 1.37, 0.05
    w = np.linspace(0.105, 0.315, 43)
    got = np.array([c.suction_strain(x) for x in w])
    assert got == pytest.approx(closed_form_suction(w, 0.1, 0.32, 1.37, 0.05), rel=1e-12)
    assert np.all(np.diff(got) < 0)  # drier: more suction
    assert c.suction_strain(0.32) == 0.0 and c.suction_strain(0.33) == 0.0  # saturated
    assert c.suction_strain(0.1) == np.inf  # residual: no water bond holds
    assert c.suction_strain(0.21) == pytest.approx(0.05, rel=1e-14)  # S_e = 1/2: the median


def test_curve_of_the_calibrated_scene_drains_its_median_pore_at_the_calibrated_air_entry():
    """The calibration sets sigma_s* = E eps_s(w = 0.21) (config: air_entry_w); the default w_r
    puts the curve's median pore (S_e = 1/2) at that water content, so the scene's air entry
    stays where the calibration put it."""
    scene = validate_scene(demo(suction="retention_curve"))
    assert bulk_air_entry_water(scene) == pytest.approx(0.21, abs=1e-9)
    c = retention_curve(scene)
    assert c.effective_saturation(0.21) == pytest.approx(0.5, abs=1e-9)
    assert c.saturated_water == scene["drying"]["w0"]
    assert residual_water(scene) == pytest.approx(2 * 0.21 - scene["drying"]["w0"], abs=1e-9)


@pytest.mark.parametrize("het, message", [
    ({"suction": "retention_curve", "residual_water": 0.25},
     r"heterogeneity.residual_water = 0.25 is invalid: allowed \[0, drying.w_final = 0.22\)"),
    ({"suction": "retention_curve", "residual_water": -0.01},
     r"heterogeneity.residual_water = -0.01 is invalid: allowed \[0, 10\) or one of air_entry"),
    ({"suction": "capillary"}, r"heterogeneity.suction = 'capillary' is invalid: allowed one of shrinkage, retention_curve"),
])
def test_curve_outside_its_range_is_refused_naming_key_and_range(het, message):
    with pytest.raises(SceneError, match=message):
        validate_scene(demo(**het))


def test_curve_without_drying_is_refused():
    scene = demo(suction="retention_curve")
    scene.pop("drying")
    with pytest.raises(SceneError, match="heterogeneity.suction = 'retention_curve' is invalid"):
        validate_scene(scene)


def test_paper_scene_reads_its_shrinkage_as_suction():
    sim = build("config/scenes/demo.yaml")
    assert "+suction_curve" not in sim.model.laws and len(sim.model.particle_suction()) == 0


def free_plate(suction: str) -> dict:
    """A free 2D plate whose shrinkage is negligible (eps_v^f = 3e-6) against its air-entry
    strains (sigma_s* / E = 0.05), so its springs carry almost no tension and a water bond drains
    by its suction alone; air entry drawn from the curve (ranks of a correlated field: exactly
    uniform)."""
    return {
        "name": "free_plate", "seed": 3,
        "geometry": {"model": "2d", "length": 0.06, "width": 0.06, "thickness": 0.004, "spacing": 0.002},
        "packing": {"jitter": 0.0},
        "material": {"E": 1.0e5, "nu": 0.3, "density": 1936.0, "formulation": "plane_stress",
                     "air_entry_stress": 5.0e3},
        "drying": {"law": "exponential", "eps_v_final": 3.0e-6, "a": "exact", "w0": 0.32, "w_final": 0.22},
        "heterogeneity": {"air_entry": "van_genuchten", "van_genuchten_n": 1.37, "correlation_length": 0.006,
                          "suction": suction, "residual_water": 0.1},
        "restraint": {},
        "solver": {"tau_periods": 3.0, "relax_periods": 0.0},
        "output": {"samples": 5, "frames": 1},
    }


def test_free_bodys_drained_share_follows_the_retention_curve():
    """The share of water bonds drained at water content w is 1 - S_e(w) = (w0 - w) / (w0 - w_r),
    the retention curve (independent of the engine: the curve's definition), within 0.5 % of the
    bonds at four points of the drying; with the paper's suction (eq 9a: eps_s, here tiny) almost
    none drain, so the test tells the two laws apart."""
    sim = build(validate_scene(free_plate("retention_curve")))
    m, nb = sim.model, sim.model.n_bonds
    assert "+suction_curve" in m.laws
    quarter = sim.drying_steps // 4
    for k in range(1, 5):
        m.advance(quarter - 1)
        w = float(np.mean(m.water_content()))
        m.advance(1)  # a step reads the suction of the water content at its start
        expected = (0.32 - w) / (0.32 - 0.1)
        assert m.count_failed_water_bonds() / nb == pytest.approx(expected, abs=0.005), (k, w)
        assert m.particle_suction() == pytest.approx(closed_form_suction(w, 0.1, 0.32, 1.37, 0.05), rel=1e-12)
    assert expected > 0.4  # the test reached a real share
    paper = build(validate_scene(free_plate("shrinkage")))
    paper.model.advance(4 * quarter)
    assert paper.model.count_failed_water_bonds() / nb < 0.01


def test_with_a_field_each_particle_reads_the_curve_at_its_own_water_content():
    """Consistency check: with the moisture field on, each particle's suction strain at the end
    of the drying is the curve's at its own water content, and the water content varies."""
    scene = free_plate("retention_curve")
    scene["drying"]["field"] = {"diffusivity": 1e-9, "evaporation_rate": 2.3e-8, "duration": 3.0e4,
                                "exposed": "sides", "updates": 20}
    sim = build(validate_scene(scene))
    m = sim.model
    m.advance(sim.drying_steps + 2)
    w = m.water_content()
    assert np.ptp(w) > 0.01
    assert m.particle_suction() == pytest.approx(closed_form_suction(w, 0.1, 0.32, 1.37, 0.05), rel=1e-12)


def test_derived_residual_water_outside_its_range_is_refused_with_how_it_was_derived():
    """An air entry that the drying law reaches only far past tau puts 2 w_ae - w0 below 0."""
    scene = demo(suction="retention_curve")
    scene["material"]["air_entry_stress"] = 5.0 * scene["material"]["E"] * 0.0531
    with pytest.raises(SceneError, match=r"heterogeneity.residual_water = air_entry gives 2 w_ae - w0 = -[0-9.]+ "
                                         r"\(w_ae = -?[0-9.]+, where eps_s reaches material.air_entry_stress / "
                                         r"material.E\) is invalid: allowed \[0, drying.w_final = 0.22\)"):
        validate_scene(scene)


def test_curves_powers_are_accurate_against_mpmath_over_the_whole_curve():
    """The engine's powers are its own (IEEE arithmetic only, the same bits on every machine);
    against 50-digit mpmath they are within 1e-12 relative from nearly saturated (S_e = 1 - 1e-9)
    to nearly dry (S_e = 1e-6), for shapes n from 1.05 to 5 (a power x^y = e^(y ln x) carries the
    rounding of y ln x, about |y ln x| ulp: 1e-13 at n = 1.05, S_e = 1e-6, where psi is 1e114)."""
    mpmath = pytest.importorskip("mpmath")
    mpmath.mp.dps = 50
    rng = np.random.default_rng(11)
    for n in (1.05, 1.37, 2.0, 5.0):
        c = _core.RetentionCurve()
        c.residual_water, c.saturated_water, c.n, c.median_strain = 0.0, 1.0, n, 1.0
        m = 1 - mpmath.mpf(1) / mpmath.mpf(n)
        psi = lambda S: (mpmath.mpf(S) ** (-1 / m) - 1) ** (1 / mpmath.mpf(n))  # noqa: E731
        half = psi(0.5)
        for S in np.concatenate([1 - np.logspace(-9, -1, 40), rng.uniform(1e-6, 1, 200), np.logspace(-6, -1, 40)]):
            exact = psi(float(S)) / half
            assert abs(c.suction_strain(float(S)) / float(exact) - 1) < 1e-12, (n, S)


def test_curve_is_never_nan_where_the_suction_passes_the_doubles():
    """n near 1 on a nearly dry soil: S^(-1/m) passes 1e308 and the suction with it; the curve
    then gives +inf (every water bond drains), never NaN (a NaN suction would keep a bond wet),
    and stays increasing up to there, matching mpmath where it is finite."""
    mpmath = pytest.importorskip("mpmath")
    mpmath.mp.dps = 50
    c = _core.RetentionCurve()
    c.residual_water, c.saturated_water, c.n, c.median_strain = 0.0, 1.0, 1.01, 1.0
    S = np.logspace(-300, -1, 600)
    s = np.array([c.suction_strain(float(x)) for x in S])
    assert not np.isnan(s).any() and np.isinf(s).any()
    assert np.all(s[:-1] >= s[1:])  # wetter: less suction
    m, n = 1 - mpmath.mpf(1) / mpmath.mpf("1.01"), mpmath.mpf("1.01")
    psi = lambda x: (mpmath.mpf(x) ** (-1 / m) - 1) ** (1 / n)  # noqa: E731
    for x, got in zip(S[::25], s[::25]):
        exact = psi(float(x)) / psi(0.5)
        if exact < mpmath.mpf("1e300"):
            assert abs(got / float(exact) - 1) < 1e-11, x
        else:
            assert got > 1e299


def test_between_solves_each_particle_reads_the_curve_interpolated():
    """Mid-way between two solves of the field the suction is interpolated linearly, as eps_s
    is: it lies within 1 % of the curve at the particle's interpolated water content."""
    scene = free_plate("retention_curve")
    scene["drying"]["field"] = {"diffusivity": 1e-9, "evaporation_rate": 2.3e-8, "duration": 3.0e4,
                                "exposed": "sides", "updates": 20}
    sim = build(validate_scene(scene))
    m = sim.model
    per_solve = sim.drying_steps // 20
    m.advance(10 * per_solve + per_solve // 2 - 1)
    w = m.water_content()
    m.advance(1)  # a step reads the suction of the water content at its start
    s = m.particle_suction()
    assert s == pytest.approx(closed_form_suction(w, 0.1, 0.32, 1.37, 0.05), rel=0.01)
    assert not np.allclose(s, closed_form_suction(w, 0.1, 0.32, 1.37, 0.05), rtol=1e-12, atol=0)
