"""The paper's Figures 3 and 8-11: what each draws (lines, points, bars, panels, labels) equals the
runs and study datasets it is given (crack numbers: the crack network, net_*); the files are real
PDF and PNG of that figure."""
from __future__ import annotations

import struct

import numpy as np
import pytest
from matplotlib.collections import LineCollection, PathCollection
from matplotlib.container import ErrorbarContainer

from dlsm.analysis.measure.first_crack import first_crack
from dlsm.analysis.measure.run_metrics import network_metrics, run_bonds, run_domain, run_events
from dlsm.analysis.present.figure_io import DPI
from dlsm.analysis.present.figures import (
    FIG11_TRENDS,
    draw_fig03,
    draw_fig08,
    draw_fig09,
    draw_fig10,
    draw_fig11,
    fig03,
    junction_types,
    network_title,
    run_network,
)
from dlsm.dataset import load_run

from ..runs import RATIOS, SEEDS, SPACINGS


def _png_size(path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def _strain_lines(ax):
    """The solid lines of Fig 3 (one per strain and run; the saturation line is dashed)."""
    return [ln for ln in ax.get_lines() if ln.get_linestyle() == "-"]


def _broken_segments(ax) -> int:
    (coll,) = [c for c in ax.collections if isinstance(c, LineCollection)]
    return len(coll.get_segments())


def _dataset_value(ds, path, var) -> float:
    """A dataset variable at the run whose run_path is `path`."""
    (i, j) = np.argwhere(ds.run_path.values == str(path))[0]
    return float(ds[var].values[i, j])


def _check_network_map(ax, path, ds):
    """A map draws its run's crack network (the crack drawing, the junctions by type) and its title
    gives the network's numbers, which are the dataset's net_* values of that run."""
    run = load_run(path)
    net = run_network(run)
    (image,) = [im for im in ax.get_images() if im.get_gid() == "crack_network"]
    np.testing.assert_array_equal(~np.ma.getmaskarray(image.get_array()), net.images["crack"])
    types = junction_types(net)
    for kind in "TYX":
        (line,) = [ln for ln in ax.get_lines() if ln.get_gid() == f"junctions:{kind}"]
        np.testing.assert_allclose(np.column_stack([line.get_xdata(), line.get_ydata()]).reshape(-1, 2),
                                   net.junction_positions_m[types == kind] * 1e3)
        assert len(line.get_xdata()) == getattr(net, f"n_{kind}") == _dataset_value(ds, path, f"net_n_{kind}")
    for var in ("n_segments", "n_cells", "density_per_m"):
        assert getattr(net, var) == pytest.approx(_dataset_value(ds, path, f"net_{var}"))
    assert network_title(net) in ax.get_title().replace(",\n", ", ")
    title = ax.get_title().replace(",\n", ", ")
    assert f"{net.n_segments} crack segment{'s' * (net.n_segments != 1)}, {net.n_cells} cell{'s' * (net.n_cells != 1)}," in title
    broken = int(network_metrics(run)["net_n_broken_bonds"])
    assert _broken_segments(ax) == broken and ax.get_title().endswith(f"{broken} broken springs (damage)")
    return net


def _trend(ax):
    """(x, mean) of the errorbar line and the single-seed dot lines of a seed-trend panel."""
    (bars,) = [c for c in ax.containers if isinstance(c, ErrorbarContainer)]
    seeds = [ln for ln in ax.get_lines() if ln.get_marker() == "o" and ln.get_linestyle() == "None"]
    return bars.lines[0].get_xdata(), bars.lines[0].get_ydata(), seeds


@pytest.mark.parametrize("name", ["fig03", "fig08", "fig09", "fig10", "fig11"])
def test_figure_files_are_pdf_and_png(figures, name):
    pdf, png = figures[name]
    assert (pdf.name, png.name) == (f"{name}.pdf", f"{name}.png")
    assert pdf.read_bytes()[:5] == b"%PDF-"
    width, height = _png_size(png)
    assert width > 0 and height > 0
    assert not list(pdf.parent.glob(".*tmp*"))


def test_fig03_png_is_the_figure_at_the_stated_resolution(data, tmp_path):
    fig = draw_fig03(data.free)
    _, png = fig03(data.free, tmp_path / "f3")
    assert _png_size(png) == tuple(round(v * DPI) for v in fig.get_size_inches())


def test_fig03_draws_every_strain_of_every_run(data):
    fig = draw_fig03(data.free)
    (ax,) = fig.axes
    runs = [load_run(p) for p in data.free]
    strains = _strain_lines(ax)
    assert len(strains) == 4 * len(runs)  # 3D: length, width, height, volume per run
    assert [ln.get_label() for ln in strains[:4]] == [f"{k} strain" for k in ("length", "width", "height", "volume")]
    first, last = strains[0], strains[-1]
    np.testing.assert_allclose(first.get_xdata(), runs[0].w.values * 100)
    np.testing.assert_allclose(first.get_ydata(), runs[0].strain_length.values * 100)
    e = [runs[-1][f"strain_{k}"].values for k in ("length", "width", "height")]
    np.testing.assert_allclose(last.get_ydata(), (1 - (1 - e[0]) * (1 - e[1]) * (1 - e[2])) * 100)
    (point,) = [ln for ln in ax.get_lines() if ln.get_marker() == "*"]
    attrs = runs[0].attrs
    assert point.get_xdata()[0] == pytest.approx(attrs["scene.drying.w_final"] * 100)
    assert point.get_ydata()[0] == pytest.approx(attrs["scene.drying.eps_v_final"] * 100)
    (saturation,) = [ln for ln in ax.get_lines() if ln.get_linestyle() == "--"]
    assert saturation.get_label().startswith("saturation line")
    assert ax.xaxis_inverted()
    assert ax.get_xlabel().startswith("water content w (%)")
    assert ax.get_ylabel().startswith("shrinkage strain (%)")


def test_fig03_accepts_2d_runs_and_loaded_datasets(data):
    runs = [load_run(data.bar[0.1, s]) for s in SEEDS]
    (ax,) = draw_fig03(runs).axes
    strains = _strain_lines(ax)
    assert [ln.get_label() for ln in strains[:2]] == ["length strain", "width strain"]
    assert len(strains) == 2 * len(runs)  # 2D: length and width only
    np.testing.assert_allclose(strains[1].get_ydata(), runs[0].strain_width.values * 100)


def test_fig08_draws_the_first_and_last_frame(data):
    ds = load_run(data.free[0])
    fig = draw_fig08(ds, exaggeration=5.0)
    maps = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
    assert len(maps) == 4  # 3D: plan and side view of each frame
    frames = ds.frame_displacement.values.astype(np.float64)  # stored as float32
    for ax, k, cols in ((maps[0], 0, [0, 1]), (maps[1], 0, [0, 2]), (maps[2], -1, [0, 1]), (maps[3], -1, [0, 2])):
        (sc,) = [c for c in ax.collections if isinstance(c, PathCollection)]
        np.testing.assert_allclose(sc.get_offsets(), ((ds.x0.values + 5.0 * frames[k]) * 1e3)[:, cols])
        np.testing.assert_allclose(sc.get_array(), np.linalg.norm(frames[k], axis=1) * 1e3)
    n = frames.shape[0]
    assert f"frame 1 of {n}" in maps[0].get_title() and f"frame {n} of {n}" in maps[2].get_title()
    assert maps[-1].get_xlabel() == "x (mm)" and maps[1].get_ylabel() == "z (mm)"


def test_fig09_maps_each_ratio_and_the_crack_trend(data):
    ds = data.datasets["bar"]
    fig = draw_fig09({r: data.bar[r, 1] for r in RATIOS}, ds)
    *maps, trend = fig.axes
    order = sorted(r for r in RATIOS if r > 0) + [0.0]
    assert len(maps) == len(order)
    for ax, r in zip(maps, order):
        _check_network_map(ax, data.bar[r, 1], ds)  # 2D: every spring is on top
        assert ax.get_title().startswith(f"({'abcde'[order.index(r)]}) r = {r * 100:g} %: ")
    x, mean, seeds = _trend(trend)
    np.testing.assert_allclose(x, ds.random_ratio.values * 100)
    np.testing.assert_allclose(mean, ds.net_n_segments.mean("seed").values)
    assert len(seeds) == len(SEEDS)
    np.testing.assert_allclose(seeds[1].get_ydata(), ds.net_n_segments.values[:, 1])
    assert trend.get_xlabel() == "random ratio r (%)"
    assert trend.get_ylabel() == "crack segments (net_n_segments)"


def test_fig10_maps_four_plates_with_first_cracks_and_pools_junction_angles(data):
    ds = data.datasets["plate"]
    fig = draw_fig10(data.plate, ds)
    *maps, hist, types = fig.axes
    assert len(maps) == 4
    cracked = 0
    nets = []
    for ax, path in zip(maps, data.plate):
        run = load_run(path)
        fc = first_crack(run_events(run), run.x0.values, run_bonds(run), run_domain(run))
        stars = [ln for ln in ax.get_lines() if ln.get_marker() == "*"]
        assert len(stars) == (fc["first_crack_bond"] >= 0)
        cracked += len(stars)
        nets.append(_check_network_map(ax, path, ds))  # 3D: the top layer's network and springs
    assert cracked, "the demo plates are expected to crack"
    # The histogram: the junction angles of the crack networks of the dataset's runs.
    every = np.concatenate([n.junction_angles_deg for n in nets])
    smallest = np.concatenate([n.junction_angle_sets_deg[np.isfinite(n.junction_angle_sets_deg[:, 0]), 0]
                               for n in nets])
    assert every.size == 3 * sum(n.n_T + n.n_Y for n in nets)
    filled = [p for p in hist.patches if p.get_fill()]
    counts, _ = np.histogram(every, bins=np.arange(0, 361, 10))
    np.testing.assert_allclose([p.get_height() for p in filled], counts)
    legend = [t.get_text() for t in hist.get_legend().get_texts()]
    assert legend[:2] == [f"all junction angles ({every.size})", f"smallest angle per junction ({smallest.size})"]
    assert sorted(ln.get_xdata()[0] for ln in hist.get_lines()) == [90, 120, 180]
    assert hist.get_xlabel() == "angle between crack branches (degrees)" and hist.get_ylabel() == "count"
    # The junction types: the dataset's mean net_n_T, net_n_Y, net_n_X per run.
    bars = [p for p in types.patches]
    np.testing.assert_allclose([b.get_height() for b in bars], [float(ds[f"net_n_{k}"].mean()) for k in "TYX"])
    assert f"{float(ds.net_n_cells.mean()):.3g} cells" in types.get_title()
    assert f"{float(ds.net_density_per_m.mean()):.3g} 1/m" in types.get_title()


def test_fig11_maps_each_spacing_and_the_network_trends(data):
    ds = data.datasets["sizes"]
    fig = draw_fig11({sp: data.sizes[sp, 1] for sp in SPACINGS}, ds)
    maps, trends = fig.axes[:len(SPACINGS)], fig.axes[len(SPACINGS):]
    assert len(trends) == len(FIG11_TRENDS) + 1
    for ax, sp in zip(maps, sorted(SPACINGS, reverse=True)):
        _check_network_map(ax, data.sizes[sp, 1], ds)
        assert f"d = {sp * 1e3:g} mm" in ax.get_title()
    for ax, (metric, label) in zip(trends, FIG11_TRENDS):
        x, mean, seeds = _trend(ax)
        np.testing.assert_allclose(x, ds.spacing.values * 1e3)
        np.testing.assert_allclose(mean, ds[metric].mean("seed").values)
        np.testing.assert_allclose(seeds[0].get_ydata(), ds[metric].values[:, 0])
        assert len(seeds) == len(SEEDS) and ax.get_xlabel() == "particle spacing d (mm)"
        assert ax.get_ylabel() == label
    assert [m for m, _ in FIG11_TRENDS] == ["net_n_segments", "net_density_per_m", "net_n_cells"]
    junctions = trends[-1]
    lines = {ln.get_label(): ln for ln in junctions.get_lines()}
    for kind in "TYX":
        line = lines[f"{kind} (net_n_{kind})"]
        np.testing.assert_allclose(line.get_xdata(), ds.spacing.values * 1e3)
        np.testing.assert_allclose(line.get_ydata(), ds[f"net_n_{kind}"].mean("seed").values)


def test_run_network_is_the_per_run_metric(data):
    """The networks the figures draw are the ones the per-run metrics measure (2D and 3D)."""
    for path in (data.bar[0.5, 1], data.plate[0]):
        run = load_run(path)
        metrics = network_metrics(run)
        assert {f"net_{k}": v for k, v in run_network(run).as_dict().items()} == pytest.approx(
            {k: v for k, v in metrics.items() if k.startswith("net_")}, nan_ok=True)
        assert any(k.startswith("orient_anisotropy_") for k in metrics)  # and its crack directions


def test_fig10_and_fig11_draw_the_r0_controls_beside_the_runs(data):
    """The control study's means (here the dataset with its counts halved, so the two differ) are
    what the open bars and markers show."""
    plate = data.datasets["plate"]
    ctrl = plate.copy(data={k: (v.values * 0.5 if k.startswith("net_") else v.values) for k, v in plate.data_vars.items()})
    types = draw_fig10(data.plate, plate, control=ctrl).axes[-1]
    open_bars = [p for p in types.patches if (p.get_gid() or "").startswith("control_junctions:")]
    np.testing.assert_allclose([b.get_height() for b in open_bars], [float(ctrl[f"net_n_{k}"].mean()) for k in "TYX"])
    assert f"r = 0 control (open): {float(ctrl.net_n_cells.mean()):.3g} cells" in types.get_title()
    sizes = data.datasets["sizes"]
    ctrl = sizes.copy(data={k: (v.values * 0.5 if k.startswith("net_") else v.values) for k, v in sizes.data_vars.items()})
    fig = draw_fig11({sp: data.sizes[sp, 1] for sp in SPACINGS}, sizes, control=ctrl)
    for ax, (metric, _) in zip(fig.axes[len(SPACINGS):], FIG11_TRENDS):
        line = next(ln for ln in ax.get_lines() if ln.get_gid() == f"control:{metric}")
        np.testing.assert_allclose(line.get_ydata(), ctrl[metric].mean("seed").values)
        assert any(t.get_text().startswith("r = 0 control") for t in ax.get_legend().get_texts())


def test_experiments_figure_draws_its_four_panels_and_says_where_data_are_missing(tmp_path):
    from dlsm.analysis.present.experiments_figure import draw_experiments_figure, experiments_figure
    from dlsm.analysis.study.thickness import area_exponent

    w = np.linspace(0.32, 0.22, 21)
    cif = 1 / (1 + np.exp((w - 0.26) / 0.005))
    h = {"w": w, "cif": cif, "n_junctions": np.minimum(1, 2 * cif) * 10, "total_length_m": cif,
         "in_drying": np.ones(w.size, bool), "w_first_crack": 0.3}
    thickness = {0.004: [1e-3, 1.1e-3], 0.008: [2.5e-3, 2.6e-3]}
    data = {"histories": {1: (h, np.arange(w.size))}, "runs": [{"w_lo": 0.27, "w_hi": 0.25}],
            "thickness": thickness, "fit": area_exponent(thickness), "t_shares": {"stages study": [0.7, 0.8]}}
    fig = draw_experiments_figure(data)
    a, b, c, d = fig.axes
    assert len(a.lines) == 3 and len(b.lines) == 2  # one run, two stage bounds; junctions and length
    assert c.get_xscale() == "log" and any("fit b =" in t.get_text() for t in c.get_legend().get_texts())
    assert len(d.get_xticklabels()) == 1
    nulled = draw_experiments_figure({**data, "t_null": {"t_null": 0.6, "t_null_low": 0.55, "t_null_high": 0.65}})
    d = nulled.axes[3]
    assert any(list(line.get_ydata()) == [0.6, 0.6] for line in d.lines)  # C12's null, measured ...
    band = d.patches[0]
    assert (band.get_y(), band.get_y() + band.get_height()) == pytest.approx((0.55, 0.65))  # ... with its band
    empty = draw_experiments_figure({})
    assert sum(t.get_text() == "no data" for ax in empty.axes for t in ax.texts) == 4
    paths = experiments_figure(data, tmp_path / "experiments")
    assert {p.suffix for p in paths} == {".png", ".pdf"}
