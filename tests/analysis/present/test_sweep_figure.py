"""The trend figure of a sweep draws every seed and the mean of each statistic against the swept value."""
import numpy as np
from matplotlib.container import ErrorbarContainer

from dlsm.analysis.present.sweep_figure import PANELS, draw_sweep_figure, sweep_figure
from dlsm.dataset import write_atomic

from ..runs import crafted


def _sweep(tmp_path):
    ds = crafted("kappa", [0.6, 0.7, 0.8], 3,
                 net_n_segments=[[3, 4, 5], [2, 3, 3], [1, 1, 2]],
                 net_density_per_m=[[60, 70, 80], [40, 50, 45], [20, 25, 30]],
                 graph_n_cracks=[[30, 40, 50], [20, 30, 30], [10, 10, 20]],  # damage fragments: not drawn
                 graph_n_broken_bonds=[[30, 40, 50], [20, 30, 30], [10, 10, 20]],
                 first_crack_w=[[0.26, 0.25, 0.26], [0.25, 0.25, 0.24], [0.24, 0.23, 0.24]])
    ds.attrs.update(study="kappa", swept="heterogeneity.kappa")
    return ds, write_atomic(ds, tmp_path / "kappa.nc")


def test_each_panel_draws_the_seeds_and_their_mean(tmp_path):
    ds, path = _sweep(tmp_path)
    fig = draw_sweep_figure(path)
    assert len(fig.axes) == len(PANELS)
    for ax, (var, label) in zip(fig.axes, PANELS):
        seeds = next(ln for ln in ax.get_lines() if ln.get_label() == "seeds")
        np.testing.assert_allclose(seeds.get_xdata(), ds.kappa.values.repeat(3))
        np.testing.assert_allclose(seeds.get_ydata(), ds[var].values.ravel())
        mean = next(ln for ln in ax.get_lines() if ln.get_label() == "mean")
        np.testing.assert_allclose(mean.get_ydata(), ds[var].mean("seed").values)
        # bootstrap intervals: within the runs' range, so a count's never goes below zero
        (bars,) = [c for c in ax.containers if isinstance(c, ErrorbarContainer)]
        low_high = bars.lines[2][0].get_segments()
        for (lo, hi), row in zip(([seg[0][1], seg[1][1]] for seg in low_high), ds[var].values):
            assert row.min() - 1e-12 <= lo <= hi <= row.max() + 1e-12
        # 3 values x 3 seeds = 9 runs: enough for the trend; the swept key with its unit
        assert ax.get_title().startswith(f"{label}\nPage p = ")  # seeds as blocks
        assert ax.get_xlabel() == "heterogeneity.kappa [1]"  # kappa is dimensionless
    assert fig.texts[0].get_text() == "Sweep 'kappa': heterogeneity.kappa"
    # The crack count and density are the crack network's, not the damage fragments'.
    assert [v for v, _ in PANELS][:2] == ["net_n_segments", "net_density_per_m"]
    assert "graph_n_cracks" not in [v for v, _ in PANELS]
    seeds = next(ln for ln in fig.axes[0].get_lines() if ln.get_label() == "seeds")
    np.testing.assert_allclose(seeds.get_ydata(), ds.net_n_segments.values.ravel())


def test_too_few_runs_give_no_trend_and_no_interval(tmp_path):
    """Two values x two seeds: the panel says 'too few runs' instead of a p-value, and draws no
    interval (fewer than 3 seeds); a swept key with a unit shows it."""
    ds = crafted("tensile_strength", [3000.0, 4500.0], 2, net_n_segments=[[9, 9], [5, 7]],
                 net_density_per_m=[[30, 36], [31, 32]], graph_n_broken_bonds=[[140, 146], [90, 97]],
                 first_crack_w=[[0.243, 0.244], [0.231, 0.234]])
    ds.attrs.update(study="tstrength", swept="material.tensile_strength")
    fig = draw_sweep_figure(write_atomic(ds, tmp_path / "t.nc"))
    for ax in fig.axes:
        assert "too few runs (4 runs, 2 values)" in ax.get_title() and "Spearman" not in ax.get_title()
        assert not [c for c in ax.containers if isinstance(c, ErrorbarContainer)]
        assert ax.get_xlabel() == "material.tensile_strength [Pa]"


def test_sweep_figure_writes_pdf_and_png(tmp_path):
    _, path = _sweep(tmp_path)
    pdf, png = sweep_figure(path, tmp_path / "figs" / "sweep_kappa")
    assert pdf.read_bytes()[:5] == b"%PDF-" and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not list(pdf.parent.glob(".*tmp*"))
