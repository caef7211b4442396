"""The crack-direction study's statistics on datasets whose answer is known."""
import numpy as np
import pytest
import xarray as xr

from dlsm.analysis.study.orientation import orientation_lines, orientation_study, write_orientation_table

SCENE_2D = {"geometry": {"model": "2d"}, "packing": {"kind": "regular"}}
SCENE_3D = {"geometry": {"model": "3d"}, "packing": {}}


def dataset(amplitudes: dict, null95=0.2, k=6):
    """A packing-study dataset: dim case (coords kind, jitter) x seed, orient_* variables."""
    kinds = list(amplitudes)
    n_seed = len(next(iter(amplitudes.values())))
    amp = np.array([amplitudes[kd] for kd in kinds], float)
    hist = {f"orient_hist_{10 * b:03d}": (("case", "seed"), np.full(amp.shape, 1 / 18)) for b in range(18)}
    other = 4 if k == 6 else 6
    return xr.Dataset({f"orient_anisotropy_{k}": (("case", "seed"), amp),
                       f"orient_anisotropy_{k}_null95": (("case", "seed"), np.full(amp.shape, null95)),
                       f"orient_anisotropy_{other}": (("case", "seed"), np.zeros(amp.shape)),
                       f"orient_anisotropy_{other}_null95": (("case", "seed"), np.full(amp.shape, null95)),
                       **hist},
                      coords={"case": np.arange(len(kinds)), "kind": ("case", kinds),
                              "jitter": ("case", [0.05] * len(kinds)), "seed": np.arange(1, n_seed + 1)})


def test_regular_above_null_irregular_below_and_compared():
    ds = dataset({"regular": [0.5, 0.45, 0.6, 0.55, 0.5], "irregular": [0.05, 0.1, 0.08, 0.12, 0.06]})
    res = orientation_study({"packing": ds}, {"packing": SCENE_2D}, ["packing"], "packing")
    reg, irr = res["comparison"]["regular"], res["comparison"]["irregular"]
    assert reg.packing == "hexagonal" and irr.packing == "irregular" and reg.harmonic == 6
    assert reg.summary["n_significant"] == 5 and irr.summary["n_significant"] == 0
    assert reg.summary["binomial"]["p"] < 1e-5 and irr.summary["binomial"]["p"] == pytest.approx(1.0)
    assert res["comparison"]["test"]["p"] < 0.01  # Mann-Whitney, 5 + 5, complete separation
    assert reg.summary["ci_low"] < 0.52 < reg.summary["ci_high"]
    text = "\n".join(orientation_lines(res))
    assert "regular packing prefer the lattice's directions" in text
    assert "show no preferred direction" in text and "n = 5 + 5" in text


def test_no_difference_is_not_reported_as_one():
    ds = dataset({"regular": [0.1, 0.12, 0.08, 0.1, 0.11], "irregular": [0.1, 0.09, 0.12, 0.1, 0.08]})
    res = orientation_study({"packing": ds}, {"packing": SCENE_2D}, ["packing"], "packing")
    assert res["comparison"]["test"]["p"] > 0.2
    assert "show no preference the test detects" in "\n".join(orientation_lines(res))


def test_3d_plates_use_the_four_fold_harmonic_and_the_table(tmp_path):
    ds = dataset({"regular": [0.3, 0.35]}, k=4).isel(case=[0]).drop_vars(["kind", "jitter"])
    res = orientation_study({"plate": ds}, {"plate": SCENE_3D}, ["plate"], None)
    (g,) = res["groups"]
    assert g.packing == "cubic" and g.harmonic == 4 and g.summary["n_significant"] == 2
    write_orientation_table(res, tmp_path / "o.csv")
    assert "plate,,cubic,4,2" in (tmp_path / "o.csv").read_text()


def test_a_study_without_orientation_metrics_is_named():
    ds = dataset({"regular": [0.3]}).drop_vars(["orient_anisotropy_6"])
    with pytest.raises(ValueError, match="'sizes' has no crack-orientation metrics"):
        orientation_study({"sizes": ds}, {"sizes": SCENE_2D}, ["sizes"], None)
