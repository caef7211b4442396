"""The crack-direction study's statistics on datasets whose answer is known."""
import numpy as np
import pytest
import xarray as xr

from dlsm.analysis.study.orientation import orientation_lines, orientation_study, write_orientation_table

SCENE_2D = {"geometry": {"model": "2d"}, "packing": {"kind": "regular"}}
SCENE_3D = {"geometry": {"model": "3d"}, "packing": {}}


def dataset(amplitudes: dict, null=0.2, k=6):
    """A packing-study dataset: dim case (coords kind, jitter) x seed; harmonic k has the given
    amplitudes, every other harmonic 0, every null 97.5 % = null."""
    kinds = list(amplitudes)
    amp = np.array([amplitudes[kd] for kd in kinds], float)
    vars_ = {f"orient_hist_{10 * b:03d}": (("case", "seed"), np.full(amp.shape, 1 / 18)) for b in range(18)}
    for h in (4, 6, 8, 12):
        vars_[f"orient_anisotropy_{h}"] = (("case", "seed"), amp if h == k else np.zeros(amp.shape))
        vars_[f"orient_anisotropy_{h}_null975"] = (("case", "seed"), np.full(amp.shape, null))
    vars_["net_n_cells"] = (("case", "seed"), np.array([[20.0 + s for s in range(amp.shape[1])] if kd == "regular"
                                                         else [40.0 + s for s in range(amp.shape[1])] for kd in kinds]))
    return xr.Dataset(vars_, coords={"case": np.arange(len(kinds)), "kind": ("case", kinds),
                                     "jitter": ("case", [0.05] * len(kinds)),
                                     "seed": np.arange(1, amp.shape[1] + 1)})


def test_regular_above_null_irregular_below_and_compared():
    ds = dataset({"regular": [0.5, 0.45, 0.6, 0.55, 0.5], "irregular": [0.05, 0.1, 0.08, 0.12, 0.06]})
    res = orientation_study({"packing": ds}, {"packing": SCENE_2D}, ["packing"], "packing")
    reg, irr = res["comparison"]["regular"], res["comparison"]["irregular"]
    assert reg.packing == "hexagonal" and irr.packing == "irregular" and reg.harmonics == (6, 12)
    assert reg.label == "kind=regular, jitter=0.05"
    assert reg.summary["n_above"] == 5 and irr.summary["n_above"] == 0
    assert reg.summary["binomial"]["p"] < 1e-5 and irr.summary["binomial"]["p"] == pytest.approx(1.0)
    assert res["comparison"]["test"]["p"] < 0.01  # Mann-Whitney, 5 + 5, complete separation
    a = reg.summary["amplitude"][6]
    assert a["ci_low"] < 0.52 < a["ci_high"]
    text = "\n".join(orientation_lines(res))
    assert "regular packing prefer the lattice directions" in text
    assert "show no preferred direction that the test detects" in text and "n = 5 + 5" in text
    # The packings' crack statistics side by side (here: more cells on the irregular packing).
    cells = res["comparison"]["metrics"]["net_n_cells"]
    assert cells["test"]["p"] < 0.05 and float(cells["irregular"]["mean"]) > float(cells["regular"]["mean"])
    assert "- net_n_cells: regular 22 [20, 24], irregular 42 [40, 44]; p = 0.0079 (n = 5 + 5)" in text


def test_the_twelve_fold_harmonic_alone_marks_a_lattice_locked_pattern():
    """Cracks along both bonds and facets cancel in k = 6; the 12-fold harmonic catches them."""
    ds = dataset({"regular": [0.5, 0.6, 0.55], "irregular": [0.05, 0.06, 0.04]}, k=12)
    res = orientation_study({"packing": ds}, {"packing": SCENE_2D}, ["packing"], "packing")
    assert res["comparison"]["regular"].summary["n_above"] == 3


def test_no_difference_is_not_reported_as_one():
    ds = dataset({"regular": [0.1, 0.12, 0.08, 0.1, 0.11], "irregular": [0.1, 0.09, 0.12, 0.1, 0.08]})
    res = orientation_study({"packing": ds}, {"packing": SCENE_2D}, ["packing"], "packing")
    assert res["comparison"]["test"]["p"] > 0.2
    assert "show no preference that the test detects" in "\n".join(orientation_lines(res))


def test_one_run_cannot_be_judged():
    ds = dataset({"regular": [0.9], "irregular": [0.01]})
    res = orientation_study({"packing": ds}, {"packing": SCENE_2D}, ["packing"], "packing")
    assert "cannot be judged (fewer than 2 runs)" in "\n".join(orientation_lines(res))


def test_3d_plates_use_the_cubic_harmonics_and_the_table(tmp_path):
    ds = dataset({"regular": [0.3, 0.35]}, k=8).isel(case=[0]).drop_vars(["kind", "jitter"])
    res = orientation_study({"plate": ds}, {"plate": SCENE_3D}, ["plate"], None)
    (g,) = res["groups"]
    assert g.packing == "cubic" and g.harmonics == (4, 8) and g.summary["n_above"] == 2
    write_orientation_table(res, tmp_path / "o.csv")
    text = (tmp_path / "o.csv").read_text()
    assert "plate,,cubic,4,2,0," in text and "plate,,cubic,8,2,0.325" in text
    assert "no irregular control" in "\n".join(orientation_lines(res))


def test_a_study_without_orientation_metrics_or_packings_is_named():
    ds = dataset({"regular": [0.3]}).drop_vars(["orient_anisotropy_12_null975"])
    with pytest.raises(ValueError, match="'sizes' has no crack-orientation metrics"):
        orientation_study({"sizes": ds}, {"sizes": SCENE_2D}, ["sizes"], None)
    with pytest.raises(ValueError, match="must have a regular and an irregular packing"):
        orientation_study({"sizes": dataset({"regular": [0.3]})}, {"sizes": SCENE_2D}, ["sizes"], "sizes")


def test_an_amplitudes_interval_stays_within_zero_and_one():
    """Small amplitudes of a few runs: a t interval would reach below zero, the bootstrap's does not."""
    ds = dataset({"regular": [0.01, 0.2, 0.02, 0.01, 0.03], "irregular": [0.05, 0.1, 0.08, 0.12, 0.06]})
    res = orientation_study({"packing": ds}, {"packing": SCENE_2D}, ["packing"], "packing")
    a = res["comparison"]["regular"].summary["amplitude"][6]
    assert 0.0 <= a["ci_low"] < a["mean"] < a["ci_high"] <= 1.0 and a["n"] == 5
