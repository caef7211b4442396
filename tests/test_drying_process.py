"""Drying as a process (docs/model.md, "Drying as a process"): the scene keys' refusals, the
air-entry draw against the van Genuchten distribution and the random field's covariance, a
gradient through the depth bending a free strip as a bimetal strip bends, a slowly dried free
sample crack-free at the paper's final strain, and the avalanche statistic on crafted events.
The field's diffusion against the series solution and its water balance are in
tests/cpp/test_moisture.cpp."""
from __future__ import annotations

import copy

import numpy as np
import pytest
from scipy import stats

import dlsm
from dlsm import _core
from dlsm.air_entry import air_entry_strains, uniform_draw, van_genuchten_cdf, van_genuchten_quantile
from dlsm.analysis.measure.avalanche import avalanche_shares
from dlsm.drying_field import moisture_parameters
from dlsm.errors import SceneError
from dlsm.scene import read_scene_file, validate_scene
from dlsm.simulation import build, run
from dlsm.weak_bonds import gaussian_field

FIELD = {"diffusivity": 9e-8, "evaporation_rate": 2.3e-8, "duration": 1.0e5}


def demo(**sections) -> dict:
    scene = read_scene_file("config/scenes/demo.yaml")
    for k, v in sections.items():
        scene.setdefault(k, {}).update(v)
    return scene


@pytest.mark.parametrize("key, value, message", [
    ("diffusivity", -1e-8, "drying.field.diffusivity = -1e-08"),
    ("evaporation_rate", -2e-8, "drying.field.evaporation_rate = -2e-08"),
])
def test_negative_diffusivity_or_flux_is_refused_naming_key_and_range(key, value, message):
    scene = demo()
    scene["drying"]["field"] = {**FIELD, key: value}
    with pytest.raises(SceneError, match=message) as err:
        validate_scene(scene)
    assert "[0," in str(err.value) or "(0," in str(err.value)


def test_retention_curve_outside_its_range_is_refused():
    scene = demo(heterogeneity={"air_entry": "van_genuchten", "van_genuchten_n": 1.0})
    with pytest.raises(SceneError, match=r"heterogeneity.van_genuchten_n = 1.0 is invalid: allowed \(1, 10\)"):
        validate_scene(scene)


def test_field_without_a_drying_surface_is_refused():
    scene = demo()
    scene["drying"]["field"] = {**FIELD, "exposed": "none"}
    refusal = "drying.field.exposed = 'none' is invalid: allowed one of top, sides, top_and_sides"
    with pytest.raises(SceneError, match=refusal):
        validate_scene(scene)
    # crack faces open only after a crack, which a body that never dries does not make
    scene["drying"]["field"]["crack_faces"] = True
    with pytest.raises(SceneError, match=refusal):
        validate_scene(scene)
    scene["drying"]["field"]["exposed"] = "sides"
    validate_scene(scene)


def test_paper_scene_has_neither_field_nor_drawn_air_entry():
    sim = build("config/scenes/demo.yaml")
    assert "+moisture" not in sim.model.laws and "+air_entry_draw" not in sim.model.laws
    assert not sim.model.has_moisture and len(sim.model.air_entry_strains()) == 0


def test_air_entry_draw_has_the_van_genuchten_distribution():
    """White noise at the bond scale: the drawn strains, scaled to a psi, pass a KS test against
    F = 1 - S_e, and their median is sigma_s* / E."""
    scene = validate_scene(demo(heterogeneity={"air_entry": "van_genuchten", "van_genuchten_n": 1.37}))
    lat = _core.hexagonal_lattice(0.2, 0.2, 0.002, 0.004)  # about 30,000 bonds
    strains = air_entry_strains(scene, lat, seed=7)
    mat = scene["material"]
    median = mat["air_entry_stress"] / mat["E"]
    assert np.median(strains) == pytest.approx(median, rel=0.03)
    psi_a = strains / median * van_genuchten_quantile(0.5, 1.37)  # back to a psi
    ks = stats.kstest(psi_a, lambda x: van_genuchten_cdf(x, 1.37))
    assert ks.pvalue > 0.01, ks
    # and a different n is told apart (the test can fail)
    assert stats.kstest(psi_a, lambda x: van_genuchten_cdf(x, 2.0)).pvalue < 1e-6


def test_air_entry_draw_follows_the_random_fields_correlation():
    """With a correlation length, normal scores of the draw at two bonds correlate as the field,
    exp(-s^2 / l^2), and not at all for white noise."""
    lat = _core.hexagonal_lattice(0.2, 0.2, 0.002, 0.004)
    ell = 0.01
    z = stats.norm.ppf(uniform_draw(lat, ell, seed=3))
    bonds = np.asarray(lat.bonds).reshape(-1, 2)
    x0 = np.asarray(lat.x0).reshape(lat.n_particles, -1)[:, :2]
    mid = 0.5 * (x0[bonds[:, 0]] + x0[bonds[:, 1]])
    rng = np.random.default_rng(0)
    a, b = rng.integers(0, len(bonds), (2, 200_000))
    s = np.hypot(*(mid[a] - mid[b]).T)
    for lo, hi in ((0.004, 0.006), (0.009, 0.011), (0.019, 0.021)):
        sel = (s >= lo) & (s < hi)
        rho = np.corrcoef(z[a[sel]], z[b[sel]])[0, 1]
        assert rho == pytest.approx(np.exp(-(0.5 * (lo + hi)) ** 2 / ell**2), abs=0.08), (lo, rho)
    white = stats.norm.ppf(uniform_draw(lat, 0.0, seed=3))
    sel = (s >= 0.004) & (s < 0.006)
    assert abs(np.corrcoef(white[a[sel]], white[b[sel]])[0, 1]) < 0.05


def strip(length=0.08, depth=0.01, d=0.001):
    """A free strip seen side on (x along it, y through its depth) that shrinks without failing."""
    return {
        "name": "strip", "seed": 1,
        "geometry": {"model": "2d", "length": length, "width": depth, "thickness": 0.01, "spacing": d},
        "packing": {"jitter": 0.0},
        "material": {"E": 1.0e5, "nu": 0.3, "density": 1936.0, "formulation": "plane_stress",
                     "air_entry_stress": 1.0e12},
        "drying": {"law": "exponential", "eps_v_final": 0.145, "a": "exact", "w0": 0.3187, "w_final": 0.22},
        "restraint": {},
        "solver": {"tau_periods": 3.0, "relax_periods": 25.0, "dt_safety": 0.5},
        "output": {"samples": 5, "frames": 1},
    }


def test_gradient_through_the_depth_bends_a_free_strip_as_a_bimetal_strip_bends():
    """Water leaves through the top face only, so eps_s varies through the depth. A free strip
    then keeps its total axial strain linear in y (Euler-Bernoulli, Timoshenko's bimetal strip):
    slope kappa = -12 / h^3 int eps_s(y) (y - ybar) dy, i.e. the least-squares slope of -eps_s
    on y. Measured from the axial displacement of the middle half, within 5 %."""
    scene = validate_scene(strip())
    sim = build(scene)
    lat, m = sim.lattice, sim.model
    n = lat.n_particles
    x0 = np.asarray(lat.x0).reshape(n, -1)[:, :2]
    top = x0[:, 1] >= x0[:, 1].max() - 0.25 * lat.spacing
    area = np.where(top, 0.08 * 0.01 / top.sum(), 0.0)
    p = _core.MoistureParameters()
    p.diffusivity, p.evaporation_rate, p.law = 1e-9, 1.45e-8, _core.EvaporationLaw.linear
    p.water_per_solid, p.duration, p.updates, p.crack_faces = 0.68, 2.0e4, 100, False
    m.set_moisture(p, np.full(n, lat.volume / n), area)
    run(sim)
    eps = m.particle_shrinkage()
    y = x0[:, 1] - x0[:, 1].mean()
    assert eps[top].mean() > 1.5 * eps[y < y.min() + 0.5 * lat.spacing].mean()  # a real gradient
    predicted = -np.sum(eps * y) / np.sum(y * y)
    mid = np.abs(x0[:, 0] - 0.04) < 0.02
    ux = sim.displacement[:, 0]
    X = x0[mid, 0] - 0.04
    A = np.stack([np.ones(mid.sum()), y[mid], X, X * y[mid]], axis=1)
    measured = np.linalg.lstsq(A, ux[mid], rcond=None)[0][3]
    assert measured == pytest.approx(predicted, rel=0.05)
    assert abs(predicted) > 0.05 * eps.mean() / 0.01  # the bending is not negligible


def test_slowly_dried_free_sample_stays_crack_free_and_ends_at_the_papers_strain():
    """A free 3D block dried through its top with D T / h^2 >> 1 (nearly uniform) and T eight
    times the drying's time constant: no spring fails and its shrinkage ends at eps_s(w_f)
    (eq 5) within 1 % of it, as the paper's free drying (Fig 3) does."""
    scene = read_scene_file("config/scenes/free_bar.yaml")
    scene["geometry"] = {"model": "3d", "length": 0.02, "width": 0.02, "thickness": 0.008, "spacing": 0.002}
    scene["material"].pop("formulation", None)
    scene["material"]["nu"] = 0.2
    scene["packing"] = {"jitter": 0.0}
    dry = scene["drying"]
    rho_d = scene["material"]["density"] / (1 + dry["w0"])
    tau_e = 0.008 * (dry["w0"] - dry["w_final"]) * rho_d / (1000.0 * 2.3e-8)
    dry["field"] = {"diffusivity": 9e-8, "evaporation_rate": 2.3e-8, "duration": 8 * tau_e}
    scene["solver"] = {"tau_periods": 30.0, "relax_periods": 3.0, "hold_periods": 0.0}
    scene = validate_scene(scene)
    assert dlsm.drying_field.fourier_number(scene) > 50
    sim = build(scene)
    res = run(sim)
    assert sim.model.count_broken_springs() == 0
    expected = -np.expm1(-dlsm.simulation.drying_exponent(scene))  # eps_s at t = tau: w = w_f
    strain = np.nanmean(sim.shrinkage_strains()[:3])
    assert strain == pytest.approx(expected, rel=0.01)
    w_mean = res["series"][-1][2]
    assert w_mean == pytest.approx(dry["w_final"], abs=0.001 * dry["w0"])


def test_avalanche_shares_on_crafted_events():
    w0, wf = 0.32, 0.22
    kind = np.array([2] * 10 + [1] * 5)
    one_burst = np.r_[np.full(9, 0.25), 0.24, np.linspace(0.3, 0.23, 5)]
    shares = avalanche_shares(one_burst, kind, w0, wf)
    assert shares["avalanche_share"] == 0.9 and shares["n_spring_failures"] == 10
    # five pairs of failures 0.0005 apart (within the window of 0.01 x 0.1), pairs 0.02 apart
    pairs = np.repeat(np.linspace(0.31, 0.23, 5), 2) - np.tile([0.0, 0.0005], 5)
    spread = np.r_[pairs, np.full(5, 0.25)]
    shares = avalanche_shares(spread, kind, w0, wf)
    assert shares["avalanche_share"] == 0.1 and shares["avalanche_share_window"] == 0.2
    assert np.isnan(avalanche_shares(spread[10:], kind[10:], w0, wf)["avalanche_share"])


def test_a_3d_layers_in_plane_drying_does_not_depend_on_its_layer_count():
    """Water leaves through the sides of a 3D plate only (base and top sealed): the problem has no
    z dependence, so every column of particles dries alike whatever the number of layers, and the
    layers of one column alike. (With the face diagonals conducting, a plate of two layers had
    1.09 D in plane and one of four 0.89 D.)"""
    from scenes import DRYING, elastic_3d

    def column_water(layers):
        scene = elastic_3d(n=8, d=2e-3, nu=0.25)
        scene["geometry"]["thickness"] = layers * 2e-3
        scene["material"].update(air_entry_stress=1e9, tensile_strength=1e9)
        scene["drying"] = {**DRYING, "field": {**FIELD, "exposed": "sides", "updates": 20}}
        scene["solver"].update(steps=400)
        sim = build(scene)
        sim.model.advance(200)
        x0 = np.asarray(sim.lattice.x0).reshape(-1, 3)
        w = np.asarray(sim.model.water_content())
        key = np.lexsort((x0[:, 1], x0[:, 0]))  # columns in (x, y) order, layers within
        by_column = w[key].reshape(-1, layers)  # equal (x, y) -> one row (no jitter)
        return by_column, x0

    two, _ = column_water(2)
    four, _ = column_water(4)
    assert np.ptp(two) > 1e-4  # the sides have dried ahead of the middle
    np.testing.assert_allclose(two, two[:, :1].repeat(2, axis=1), rtol=1e-12)
    np.testing.assert_allclose(four[:, 0], two[:, 0], rtol=1e-9)


def _torn_apart(scene):
    """The scene's body torn in two at x = L/2 (the far half moved rigidly along x, every step
    until every spring across has failed): (model, reference positions, bonds across)."""
    sim = build(scene)
    m = sim.model
    x0 = np.asarray(sim.lattice.x0).reshape(m.n_particles, -1)
    bi, bj = np.asarray(m.bond_i), np.asarray(m.bond_j)
    xc = 0.5 * sim.lattice.extent[0]
    across = np.flatnonzero((np.minimum(x0[bi, 0], x0[bj, 0]) < xc) & (np.maximum(x0[bi, 0], x0[bj, 0]) > xc))
    far = x0[:, 0] > xc
    before = np.asarray(m.exposed_area()).copy()
    for s in range(60):
        for c in range(m.dim):
            m.position(c)[:] = x0[:, c] + (c == 0) * far * 0.1 * sim.lattice.spacing * min(s + 1, 40) / 40
            m.velocity(c)[:] = 0.0
        m.advance(1)
    assert ((np.asarray(m.bond_state)[across] & 1) == 0).all()
    return m, x0, across, np.asarray(m.exposed_area()) - before


def _tearable(scene):
    scene["material"].update(air_entry_stress=1e9, tensile_strength=50.0)
    scene["drying"] = {**DRYING_LAW, "field": {**FIELD, "crack_faces": True}}
    scene["solver"].update(steps=400)
    return scene


DRYING_LAW = {"law": "exponential", "eps_v_final": 0.145, "a": "exact", "w0": 0.319, "w_final": 0.22}


def test_a_crack_through_a_3d_body_exposes_its_two_faces_once():
    """A plane crack normal to x through a cubic lattice cuts, per column of particles, one axial
    bond and four face diagonals; the cubes of the finite volumes meet across the axial bond
    only, so the crack exposes exactly its two faces, 2 W H (before 2026-12-25: about 3.4 times)."""
    from scenes import elastic_3d

    scene = _tearable(elastic_3d(n=6, d=2e-3, nu=0.25))
    m, x0, across, opened = _torn_apart(scene)
    w, h = 6 * 2e-3, 6 * 2e-3
    assert opened.sum() == pytest.approx(2 * w * h, rel=1e-12)


def test_a_crack_through_the_plan_view_exposes_the_voronoi_facets_it_cuts():
    """On the hexagonal plan view a cut bond opens the Voronoi facet between its particles at each
    end (a crack is the union of those facets, zigzag included): the opened area is twice the
    facets' length (scipy's tessellation of the reference positions) times the layer depth, and
    between once and 4/3 of the straight section's two faces."""
    from scipy.spatial import Voronoi

    from scenes import elastic_2d

    scene = _tearable(elastic_2d(nx=10, ny=10, d=2e-3, nu=0.25, formulation="plane_strain"))
    m, x0, across, opened = _torn_apart(scene)
    vor = Voronoi(x0[:, :2])
    ridges = {tuple(sorted(p)): v for p, v in zip(vor.ridge_points.tolist(), vor.ridge_vertices)}
    bi, bj = np.asarray(m.bond_i), np.asarray(m.bond_j)
    facets, at_edge = 0.0, 0
    for b in across:
        v = ridges[(int(min(bi[b], bj[b])), int(max(bi[b], bj[b])))]
        if -1 in v:  # unbounded at the body's edge: the lattice's own facet, d / sqrt(3)
            at_edge += 1
        else:
            facets += np.linalg.norm(vor.vertices[v[0]] - vor.vertices[v[1]])
    h, d = scene["geometry"]["thickness"], 2e-3
    length = opened.sum() / (2 * h)  # the crack's length through the plan, from its two faces
    assert length == pytest.approx(facets + at_edge * d / np.sqrt(3), rel=1e-9)
    width = np.ptp(x0[:, 1]) + d * np.sqrt(3) / 2  # the rows' span plus half a row at each edge
    assert 1.0 <= length / width <= 4 / 3
