"""The speed-against-error figure draws the table's rows: one line per knob and statistic."""
import numpy as np
import pytest

from dlsm.analysis.present.speed_error_figure import ERROR_FLOOR, draw_speed_error, plot
from dlsm.analysis.study.speed_error import knob_rows

from ..runs import knob_dataset


def test_one_panel_per_statistic_and_one_point_per_setting():
    rows = knob_rows(knob_dataset(), "max")
    fig = draw_speed_error(rows)
    panels = [ax for ax in fig.axes if ax.axison]
    assert [ax.get_title() for ax in panels] == ["damage fragments", "first-crack w"]
    for ax, metric in zip(panels, ("graph_n_cracks", "first_crack_w")):
        (line,) = ax.get_lines()
        pts = sorted((r for r in rows if r["metric"] == metric and not r["is_reference"]),
                     key=lambda r: r["wall_time_s"])
        np.testing.assert_allclose(line.get_xdata(), [r["wall_time_s"] for r in pts])
        np.testing.assert_allclose(line.get_ydata(), [max(r["error"], ERROR_FLOOR) for r in pts])
        assert line.get_label() == "solver.steps"
        assert ax.get_xscale() == "log" and ax.get_yscale() == "log"
        assert ax.get_xlabel() == "wall time per run (s)" and ax.get_ylabel() == "error"
    assert len(fig.axes) == 4  # one row of four panels, the unused ones switched off


def test_the_seed_noise_line_is_twice_the_reference_standard_error():
    tau = knob_dataset(cracks=np.array([[20.0, 22.0], [28.0, 30.0], [38.0, 42.0]]))
    rows = knob_rows(knob_dataset(), {"study": "tau", "end": "max"}, {"tau": tau})
    ax = draw_speed_error(rows).axes[0]
    (noise,) = [ln for ln in ax.get_lines() if ln.get_linestyle() == ":"]
    sem = next(r["reference_sem"] for r in rows if r["metric"] == "graph_n_cracks")
    assert noise.get_ydata()[0] == pytest.approx(2 * sem)


def test_plot_writes_pdf_and_png(tmp_path):
    pdf, png = plot(knob_rows(knob_dataset(), "max"), tmp_path / "se")
    assert (pdf.name, png.name) == ("se.pdf", "se.png")
    assert pdf.read_bytes()[:5] == b"%PDF-" and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not list(tmp_path.glob(".*tmp*"))
