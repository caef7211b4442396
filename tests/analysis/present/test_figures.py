"""Figures (Figs 3, 8-11), claims C1-C7 and the report, on small real runs and crafted datasets."""
from __future__ import annotations

import csv
import re
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr

import dlsm
from dlsm.analysis import crack_metrics
from dlsm.analysis.claims import evaluate_claims, write_claims_csv
from dlsm.analysis.figures import fig03, fig08, fig09, fig10, fig11, load_run
from dlsm.analysis.report import build_report

DEMO = Path(__file__).resolve().parents[1] / "config" / "scenes" / "demo.yaml"
SHORT = {"solver.steps": 1500}
THREE_D = {"geometry.model": "3d", "geometry.thickness": 0.004, "material.formulation": "3d", "material.nu": 0.25}
MOULD = {"restraint": {"base": {"region": "all", "stiffness": 2.0e6, "strength": 500.0},
                       "walls": {"stiffness": 1.0e9, "strength": 1.0e6}}}
RATIOS = (0.0, 0.05, 0.1, 0.3, 0.5)
SPACINGS = (0.006, 0.004, 0.003)
SEEDS = (1, 2)
CLAIM_KEYS = {"claim", "statement", "figure", "holds", "measured", "n_runs"}


def _run(path: Path, **overrides) -> Path:
    dlsm.run_scene(DEMO, overrides={**SHORT, **overrides}, threads=1, output=path)
    return path


def _metrics(path, water_fail_step=None) -> dict:
    """crack_metrics of a run file (optionally with altered water-bond failure steps) and its wall time."""
    ds = load_run(path)
    m = crack_metrics(
        ds.x0.values, np.stack([ds.bond_i.values, ds.bond_j.values], 1), ds.bond_broken.values.astype(bool),
        float(ds.attrs["spacing"]), (float(ds.attrs["domain_length"]), float(ds.attrs["domain_width"])),
        events={"step": ds.event_step.values, "w": ds.event_w.values, "bond": ds.event_bond.values,
                "kind": ds.event_kind.values},
        spring_fail_step=ds.spring_fail_step.values,
        water_fail_step=ds.water_fail_step.values if water_fail_step is None else water_fail_step)
    m["wall_time_s"] = float(ds.attrs["wall_time_s"])
    return m


def _aggregate(study: str, swept: str, dim: str, runs: dict) -> xr.Dataset:
    """Study dataset like the workflow's: dims (dim, seed), one float64 variable per metric, run_path."""
    params, seeds = sorted({p for p, _ in runs}), sorted({s for _, s in runs})
    metrics = {key: _metrics(path) for key, path in runs.items()}
    names = sorted(next(iter(metrics.values())))
    data = {k: np.full((len(params), len(seeds)), np.nan) for k in names}
    paths = np.full((len(params), len(seeds)), "", dtype=object)
    for (p, s), m in metrics.items():
        i, j = params.index(p), seeds.index(s)
        for k in names:
            data[k][i, j] = m[k]
        paths[i, j] = str(runs[p, s])
    ds = xr.Dataset({k: ((dim, "seed"), v) for k, v in data.items()}, coords={dim: params, "seed": seeds},
                    attrs={"study": study, "swept": swept})
    ds["run_path"] = ((dim, "seed"), paths.astype(str))
    return ds


def _crafted(dim: str, values, n_seeds: int, **metrics) -> xr.Dataset:
    """A study dataset with given metric arrays of shape (len(values), n_seeds)."""
    shape = (len(values), n_seeds)
    data = {"graph_n_broken_bonds": np.full(shape, 10.0)}
    data.update({k: np.asarray(v, dtype=np.float64).reshape(shape) for k, v in metrics.items()})
    return xr.Dataset({k: ((dim, "seed"), v) for k, v in data.items()},
                      coords={dim: list(values), "seed": list(range(1, n_seeds + 1))},
                      attrs={"study": "crafted", "swept": dim})


@pytest.fixture(scope="module")
def data(tmp_path_factory):
    d = tmp_path_factory.mktemp("runs")
    bar = {(r, s): _run(d / f"bar_{r}_{s}.nc", **{"heterogeneity.random_ratio": r, "seed": s})
           for r in RATIOS for s in SEEDS}
    free = [_run(d / f"free_{s}.nc", seed=s, **THREE_D, **{"restraint.base.region": "none", "output.frames": 4})
            for s in SEEDS]
    plate = {(0, s): _run(d / f"plate_{s}.nc", seed=s, **THREE_D, **MOULD,
                          **{"geometry.length": 0.03, "geometry.width": 0.03}) for s in (1, 2, 3, 4)}
    sizes = {(sp, s): _run(d / f"size_{sp}_{s}.nc", seed=s, **MOULD, **{"geometry.length": 0.036,
                           "geometry.width": 0.036, "geometry.spacing": sp}) for sp in SPACINGS for s in SEEDS}
    datasets = {
        "free": _aggregate("free_bar", "", "case", {(0, s): p for s, p in zip(SEEDS, free)}),
        "bar": _aggregate("restrained_bar", "heterogeneity.random_ratio", "random_ratio", bar),
        "plate": _aggregate("plate_3d", "", "case", plate),
        "sizes": _aggregate("plate_2d", "geometry.spacing", "spacing", sizes),
    }
    return SimpleNamespace(dir=d, bar=bar, free=free, plate=list(plate.values()), sizes=sizes, datasets=datasets)


@pytest.fixture(scope="module")
def figures(data):
    out = data.dir / "figures"
    ds = data.datasets
    return {
        "fig03": fig03(data.free, out / "fig03"),
        "fig08": fig08(data.free[0], out / "fig08"),
        "fig09": fig09({r: data.bar[r, 1] for r in RATIOS}, ds["bar"], out / "fig09"),
        "fig10": fig10(data.plate, ds["plate"], out / "fig10"),
        "fig11": fig11({sp: data.sizes[sp, 1] for sp in SPACINGS}, ds["sizes"], out / "fig11"),
    }


@pytest.fixture(scope="module")
def claims(data):
    ds = data.datasets
    return evaluate_claims(ds["free"], ds["bar"], ds["plate"], ds["sizes"], free_runs=data.free)


@pytest.mark.parametrize("name", ["fig03", "fig08", "fig09", "fig10", "fig11"])
def test_figure_writes_pdf_and_png(figures, name):
    pdf, png = figures[name]
    assert (pdf.name, png.name) == (f"{name}.pdf", f"{name}.png")
    assert pdf.read_bytes()[:5] == b"%PDF-" and pdf.stat().st_size > 1000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 1000
    assert not list(pdf.parent.glob(".*tmp*"))


def test_fig03_accepts_2d_runs_and_loaded_datasets(data, tmp_path):
    runs = [load_run(data.bar[0.1, s]) for s in SEEDS]
    paths = fig03(runs, tmp_path / "f3", w0=0.319)
    assert all(p.stat().st_size > 1000 for p in paths)


def test_claim_rows_have_all_claims_and_keys(claims):
    assert [c["claim"] for c in claims] == [f"C{k}" for k in range(1, 8)]
    for c in claims:
        assert CLAIM_KEYS <= set(c)
        assert c["holds"] in (True, False, None)
        assert c["measured"] and c["statement"] and "Rule:" in c["statement"]
        assert c["figure"] in ("", "fig03", "fig09", "fig10", "fig11")


def test_claims_without_data_are_undecided():
    rows = evaluate_claims(None, None, None, None)
    assert [r["holds"] for r in rows] == [None] * 7
    assert all(r["measured"].startswith("no data") for r in rows)


def test_c1_free_runs_hold_restrained_runs_do_not(data, claims):
    assert claims[0]["holds"] is True and claims[0]["n_runs"] == len(SEEDS)
    cracked = [p for p in data.bar.values() if load_run(p).bond_broken.values.any()]
    assert cracked, "the demo bar is expected to crack"
    row = evaluate_claims(None, None, None, None, free_runs=cracked[:1])[0]
    assert row["holds"] is False and row["n_broken_total"] > 0


def test_c2_follows_rule():
    intact = _crafted("random_ratio", [0.0, 0.1], 3, graph_n_broken_bonds=[[0, 0, 0], [5, 6, 7]])
    broken = _crafted("random_ratio", [0.0, 0.1], 3, graph_n_broken_bonds=[[0, 4, 0], [5, 6, 7]])
    assert evaluate_claims(None, intact, None, None)[1]["holds"] is True
    assert evaluate_claims(None, broken, None, None)[1]["holds"] is False
    no_zero = _crafted("random_ratio", [0.1, 0.3], 3, graph_n_broken_bonds=np.zeros(6))
    assert evaluate_claims(None, no_zero, None, None)[1]["holds"] is None


def test_c3_rising_counts_hold_falling_do_not():
    r = [0.0, 0.05, 0.1, 0.3, 0.5]
    rise = np.array([[0, 0, 0], [1, 2, 1], [2, 3, 3], [5, 6, 5], [8, 9, 10]])
    area = 1.0 / (1.0 + rise)
    up = _crafted("random_ratio", r, 3, graph_n_cracks=rise, crack_length_mean_m=area)
    down = _crafted("random_ratio", r, 3, graph_n_cracks=rise[::-1], crack_length_mean_m=area[::-1])
    row_up, row_down = evaluate_claims(None, up, None, None)[2], evaluate_claims(None, down, None, None)[2]
    assert row_up["holds"] is True and row_up["rho_cracks"] > 0 and row_up["p_cracks"] < 0.05
    assert row_up["rho_crack_length"] < 0 and row_up["n_runs"] == 12  # r = 0 excluded
    assert row_down["holds"] is False
    bigger = _crafted("random_ratio", r, 3, graph_n_cracks=rise, crack_length_mean_m=1.0 + rise)
    assert evaluate_claims(None, bigger, None, None)[2]["holds"] is False


def test_c4_follows_rule():
    off_end = _crafted("random_ratio", [0.1, 0.3], 3, first_crack_offset_from_middle=[[0.6, 0.7, np.nan], [0.5, 0.8, 0.65]])
    middle = _crafted("random_ratio", [0.1, 0.3], 3, first_crack_offset_from_middle=[[0.01, 0.05, 0.0], [0.02, 0.3, 0.1]])
    row = evaluate_claims(None, off_end, None, None)[3]
    assert row["holds"] is True and row["n_runs"] == 5 and row["offset_ci_low"] > 0.1
    assert evaluate_claims(None, middle, None, None)[3]["holds"] is False


def test_c5_follows_rule(data):
    near = [[0.05, 0.1, 0.2, 0.6]]
    right = _crafted("case", [0], 4, first_crack_corner_distance=near, raster_junction_min_angle_mean_deg=[[88, 92, 85, 95]],
                     raster_frac_right_angle_junctions=[[0.8, 0.9, 0.7, 1.0]])
    y_shaped = right.copy(data={**{k: v.values for k, v in right.data_vars.items()},
                                "raster_junction_min_angle_mean_deg": np.full((1, 4), 118.0)})
    assert evaluate_claims(None, None, right, None)[4]["holds"] is True
    assert evaluate_claims(None, None, y_shaped, None)[4]["holds"] is False
    far = right.copy(data={**{k: v.values for k, v in right.data_vars.items()},
                           "first_crack_corner_distance": np.array([[0.05, 0.5, 0.6, 0.7]])})
    assert evaluate_claims(None, None, far, None)[4]["holds"] is False


def test_c5_corner_distance_from_run_files(data, claims):
    ds = data.datasets["plate"]
    expected = []
    for p, x, y in zip(ds.run_path.values.ravel(), ds.first_crack_x_m.values.ravel(), ds.first_crack_y_m.values.ravel()):
        lx, ly = (float(load_run(p).attrs[k]) for k in ("domain_length", "domain_width"))
        dist = min(np.hypot(x - cx, y - cy) for cx in (0, lx) for cy in (0, ly)) / (0.5 * np.hypot(lx, ly))
        expected.append(np.isfinite(dist) and dist < 0.25)
    assert claims[4]["corner_share"] == pytest.approx(np.mean(expected))


def test_c6_follows_rule():
    d = [0.006, 0.003, 0.002, 0.001]
    dens = np.array([[1, 2, 1], [3, 4, 3], [6, 5, 6], [9, 10, 9]], dtype=float)
    finer = _crafted("spacing", d, 3, graph_crack_density_per_m=dens, graph_n_cracks=dens)
    coarser = _crafted("spacing", d, 3, graph_crack_density_per_m=dens[::-1], graph_n_cracks=dens[::-1])
    row = evaluate_claims(None, None, None, finer)[5]
    assert row["holds"] is True and row["rho_density"] < 0 and row["p_density"] < 0.05
    assert evaluate_claims(None, None, None, coarser)[5]["holds"] is False


def test_c7_spring_failure_before_air_entry_does_not_hold(data):
    path = next(p for p in data.bar.values() if load_run(p).bond_broken.values.any())
    ds = load_run(path)
    spring = ds.spring_fail_step.values
    ordered = np.where(spring >= 0, spring, ds.water_fail_step.values)  # every air entry at or before its spring
    early = ordered.copy()
    early[np.flatnonzero(spring >= 0)[0]] = spring[spring >= 0][0] + 1  # one spring breaks before air entry
    good = _crafted("case", [0], 1, **{k: [[v]] for k, v in _metrics(path, ordered).items()})
    bad = _crafted("case", [0], 1, **{k: [[v]] for k, v in _metrics(path, early).items()})
    assert evaluate_claims(None, None, None, None, all_datasets=[good])[6]["holds"] is True
    row = evaluate_claims(None, None, None, None, all_datasets=[good, bad])[6]
    assert row["holds"] is False and row["n_runs_violating"] == 1
    assert evaluate_claims(None, None, bad, None)[6]["holds"] is False


def test_write_claims_csv(claims, tmp_path):
    path = write_claims_csv(claims, tmp_path / "sub" / "claims.csv")
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert [r["claim"] for r in rows] == [c["claim"] for c in claims]
    assert list(rows[0]) == ["claim", "holds", "figure", "measured"]
    assert {r["holds"] for r in rows} <= {"holds", "does not hold", "no data"}
    assert [r["measured"] for r in rows] == [c["measured"] for c in claims]


def _numbers(text: str) -> set[str]:
    return set(re.findall(r"\d+(?:\.\d+)?(?:e[-+]?\d+)?", text))


def test_report_links_claims_parameters_and_numbers(data, figures, claims, tmp_path):
    parameters = [{"name": "material.E", "value": 1.0e5, "unit": "Pa", "source": "config/scenes/demo.yaml"},
                  {"name": "drying.a", "value": 0.04954, "unit": "1", "source": "eq 14, -ln(1 - 0.145/3)"}]
    notes = {"differences": ["The paper prints a = 0.0483 (= eps_v/3); we use the exact 0.04954.",
                             "The paper gives no E, nu, sigma_s*, sigma_t* or kappa."],
             "date": "2026-01-02", "how": "pytest run of tests/test_figures_report.py"}
    out = build_report(tmp_path / "paper" / "report.md", figures, claims, parameters, data.datasets, notes)
    text = out.read_text()
    assert not list(out.parent.glob(".*tmp"))
    for name, (pdf, png) in figures.items():
        rel = re.search(rf"!\[{name}\]\(([^)]+)\)", text)
        assert rel and (out.parent / rel.group(1)).resolve() == png.resolve()
    for c in claims:
        assert f"| {c['claim']} |" in text
        assert c["measured"].replace("|", "\\|") in text
    for p in parameters:
        assert f"| {p['name']} | {p['value']} |" in text
    for d in notes["differences"]:
        assert f"- {d}" in text
    assert "## Where this reproduction differs from the paper" in text
    n_runs = sum(int((ds.run_path.values != "").sum()) for ds in data.datasets.values())
    wall = sum(float(ds.wall_time_s.sum()) for ds in data.datasets.values())
    assert f"| all |  |  | {n_runs} |  | {wall:.1f} |" in text
    # No number that is not in the inputs (claims, parameters, notes, paths, datasets).
    commits = {load_run(data.free[0]).attrs["git_commit"]}
    sources = [str(v) for c in claims for v in c.values()] + [str(v) for p in parameters for v in p.values()]
    sources += [*notes["differences"], notes["date"], notes["how"], *commits, *map(str, data.datasets)]
    sources += [str(p) for ps in figures.values() for p in ps] + [str(tmp_path)]
    for ds in data.datasets.values():
        sources += [str(v) for v in ds.attrs.values()] + [str(ds.sizes["seed"]), str(int((ds.run_path.values != "").sum())),
                                                           f"{float(ds.wall_time_s.sum()):.1f}"]
    sources += [str(n_runs), f"{wall:.1f}"]
    corpus = " ".join(sources)
    missing = {n for n in _numbers(text) if n not in corpus}
    assert not missing, f"numbers in the report not found in its inputs: {sorted(missing)}"
