"""The drying-process section on crafted study datasets: its table, n and the goal's verdict."""
import numpy as np
import xarray as xr

from dlsm.analysis.present.drying_process_section import drying_process_lines

BLOCK = {"variants": {"paper": "p", "distribution": "d", "both": "b"}, "metrics": ["avalanche_share"], "goal": 0.2}


def study(shares):
    n = len(shares)
    return xr.Dataset({"avalanche_share": (("case", "seed"), np.asarray(shares, float)[None, :]),
                       "graph_n_broken_bonds": (("case", "seed"), np.full((1, n), 100.0))},
                      coords={"case": [0], "seed": np.arange(1, n + 1)})


def test_full_model_below_the_goal_meets_it():
    lines = drying_process_lines(BLOCK, {"p": study([0.9, 0.92, 0.95]), "d": study([0.3, 0.25, 0.28]),
                                         "b": study([0.1, 0.15, 0.12])})
    text = "\n".join(lines)
    assert "meets the goal: mean avalanche share 0.123 [" in text and "cannot tell" not in text
    assert "| paper mode (uniform drying, two-valued air entry) | p | 3 |" in text


def test_full_model_above_the_goal_misses_it_and_missing_studies_are_said():
    text = "\n".join(drying_process_lines(BLOCK, {"b": study([0.3, 0.4])}))
    assert "misses the goal: mean avalanche share 0.35" in text
    assert drying_process_lines(BLOCK, {}) == ["The drying-process studies are not part of this configuration."]


def test_thickness_exponent_per_ingredient_from_a_sweep_and_a_table():
    """A ~ h^2 exactly in the swept study and ~ h^(4/3) in the table study (thickness a
    coordinate along case): the exponents come out, each with the published value it brackets,
    and C9's rule decides each series: h^2 excludes 4/3 (does not hold: no plate size caps it
    here), h^(4/3) holds."""
    h = np.array([0.004, 0.008, 0.012, 0.016])
    noise = np.array([[1.0, 1.02, 0.98], [1.01, 0.99, 1.0], [0.97, 1.03, 1.0], [1.0, 1.0, 1.02]])
    swept = xr.Dataset({"net_mean_cell_area_m2": (("thickness", "seed"), (h**2)[:, None] * noise),
                        "graph_n_broken_bonds": (("thickness", "seed"), np.ones((4, 3)))},
                       coords={"thickness": h, "seed": [1, 2, 3]})
    table = xr.Dataset({"net_mean_cell_area_m2": (("case", "seed"), (h ** (4 / 3))[:, None] * noise),
                        "graph_n_broken_bonds": (("case", "seed"), np.ones((4, 3)))},
                       coords={"case": np.arange(4), "thickness": ("case", h), "seed": [1, 2, 3]})
    scene = {"geometry": {"thickness": 0.004, "spacing": 0.002}}
    block = {**BLOCK, "thickness": {"paper": "ts", "both": "tt"}}
    text = "\n".join(drying_process_lines(block, {"p": study([0.9, 0.9]), "ts": swept, "tt": table},
                                          {"ts": scene, "tt": scene}))
    rows = [line for line in text.splitlines() if line.startswith("| paper mode") and "| ts |" in line]
    assert rows and "| 3 | 2 [" in rows[0] and "spacing proportional to thickness" in rows[0]  # n: seeds
    assert rows[0].split(" | ")[5] == "does not hold"
    both = next(line for line in text.splitlines() if "| tt |" in line)
    assert "| 3 | 1.3" in both and "Ma, Lowensohn & Burton 2019" in both and "spacing" not in both
    assert both.split(" | ")[5] == "holds"
    # how far a series misses the published exponents: h^2 noise-free brackets 2, so build one
    # that misses them all (A ~ h^-0.5: its interval ends about 1.5 below the nearest, 1)
    falling = swept.assign(net_mean_cell_area_m2=(("thickness", "seed"), (h**-0.5)[:, None] * noise))
    missed = "\n".join(drying_process_lines({**BLOCK, "thickness": {"paper": "ts"}}, {"p": study([0.9, 0.9]),
                                             "ts": falling}, {"ts": scene}))
    line = next(line for line in missed.splitlines() if line.startswith("- paper mode") and "b's interval" in line)
    gap = float(line.split("ends ")[1].split(" ")[0])
    hi = float(line.split("[")[1].split("]")[0].split(", ")[1])
    assert "below the nearest published exponent (1)" in line and abs(gap - (1 - hi)) < 2e-3 and 1.3 < gap < 1.7
    assert "b's interval" not in text  # the two series above each hold a published exponent
    assert "holds b = 0 too" not in text  # ... and neither interval reaches b = 0
    # a series too noisy to tell h^(4/3) from no trend: per-seed slopes 2.9, -0.3, 1.4 (interval holds 0 and 4/3)
    wide = swept.assign(net_mean_cell_area_m2=(("thickness", "seed"), h[:, None] ** np.array([2.9, -0.3, 1.4])))
    vague = "\n".join(drying_process_lines({**BLOCK, "thickness": {"paper": "ts"}}, {"p": study([0.9, 0.9]),
                                            "ts": wide}, {"ts": scene}))
    assert "holds b = 0 too" in vague and "(ts): b = 1.33 [" in vague and "b's interval" not in vague
    # the ingredient without a series is named, with what a series cost (here none has wall times)
    assert "C9 is not decided for air-entry distribution alone" in text and "core-seconds" not in text
    timed = table.assign(wall_time_s=(("case", "seed"), np.full((4, 3), 10.0)))
    text = "\n".join(drying_process_lines(block, {"p": study([0.9, 0.9]), "ts": swept, "tt": timed},
                                          {"ts": scene, "tt": scene}))
    assert "(one series took 120 core-seconds of simulation here)" in text
    full = {**block, "thickness": {"paper": "ts", "both": "tt", "distribution": "tt"}}
    assert "C9 is not decided" not in "\n".join(drying_process_lines(full, {"tt": timed}, {"tt": scene}))


def test_c10_and_c14_are_decided_per_ingredient():
    """Each variant's study gets its own C14 verdict (and C10's, from its stages table; without
    one, no data), with the registered rules."""
    from dlsm.analysis.present.drying_process_section import claim_verdicts

    def stems(shares):
        n = len(shares)
        ds = xr.Dataset({k: (("case", "seed"), np.asarray(v, float)[None, :]) for k, v in (
            ("seq_stem_youngest_share", shares), ("seq_n_T", [10] * n), ("seq_T_share_early", [0.6] * n),
            ("seq_T_share_late", [0.7] * n), ("graph_n_broken_bonds", [100] * n))},
            coords={"case": [0], "seed": np.arange(1, n + 1)})
        return ds

    lines = claim_verdicts({"p": stems([0.1, 0.15, 0.12, 0.11]), "b": stems([0.7, 0.8, 0.75, 0.72])}, {},
                           {"paper": "p", "both": "b"})
    text = "\n".join(lines)
    assert "paper mode (uniform drying, two-valued air entry) (p), C14: does not hold." in text
    assert "field and distribution (b), C14: holds." in text
    assert "(p), C10: no data: " in text  # nothing decided: the claims table's "no data", not "undecided"
    # the workflow config's claims settings decide here as in the claims table: at a level of
    # 1e-9 four runs cannot reject, so the same shares are undecided
    strict = "\n".join(claim_verdicts({"b": stems([0.7, 0.8, 0.75, 0.72])}, {}, {"both": "b"}, {"alpha": 1e-9}))
    assert "field and distribution (b), C14: undecided." in strict


def test_c14_per_ingredient_uses_the_claims_tables_measured_bounds(tmp_path):
    """The section reads the claims rule's rows (results/claims.json) and decides each
    ingredient's C14 against the bounds its C14 row was measured with: shares of about 0.41 are
    undecided between the exact 1/3 and 1/2, and hold above a measured upper bound of 0.30."""
    import json

    from dlsm.analysis.present.sections import SectionInputs, drying_process

    ds = study([0.01, 0.02, 0.015])
    for k, v in (("seq_stem_youngest_share", [0.40, 0.42, 0.41]), ("seq_n_T", [10] * 3),
                 ("seq_T_share_early", [0.6] * 3), ("seq_T_share_late", [0.7] * 3)):
        ds[k] = (ds["avalanche_share"].dims, np.asarray(v, float).reshape(ds["avalanche_share"].shape))
    block = {"variants": {"paper": "p"}, "metrics": ["avalanche_share"], "goal": 0.2}
    bounds = {f"stem_{side}{k}": v for side, share in (("low", 0.2), ("high", 0.3)) for k, v in (
        ("", share), ("_ci_low", share - 0.01), ("_ci_high", share + 0.01), ("_nodes", 5000), ("_stars", 4000))}
    rows = tmp_path / "claims.json"
    rows.write_text(json.dumps([{"claim": "C14", "stem_bounds_measured": True, **bounds}]))
    exact = "\n".join(drying_process(SectionInputs(block=block, datasets={"p": ds})))
    measured = "\n".join(drying_process(SectionInputs(block=block, datasets={"p": ds}, files=(str(rows),))))
    assert "(p), C14: undecided." in exact and "upper 0.5 (exact branches)" in exact
    assert "(p), C14: holds." in measured and "upper 0.3 [0.29, 0.31] (5000 aged T nodes of 4000 stars)" in measured
    assert "C14's bounds are those the claims table measured" in measured


def test_fourier_numbers_diffusion_length_base_and_the_3d_goal_are_stated():
    """Fo = D T / h^2 per point of a table study (thickness and duration along case), the 2D
    variants' diffusion length sqrt(D T), the base springs, and the 3D series against the goal."""
    h = np.array([0.004, 0.008])
    table = xr.Dataset({"net_mean_cell_area_m2": (("case", "seed"), np.array([[1e-3, 1.1e-3, 0.9e-3], [2e-3, 2.1e-3, 1.9e-3]])),
                        "avalanche_share": (("case", "seed"), np.full((2, 3), 0.1)),
                        "graph_n_broken_bonds": (("case", "seed"), np.ones((2, 3)))},
                       coords={"case": [0, 1], "thickness": ("case", h), "duration": ("case", [1e5, 4e5]),
                               "seed": [1, 2, 3]})
    field = {"diffusivity": 1e-8, "duration": 1e5}
    scene3d = {"geometry": {"thickness": 0.004, "spacing": 0.002, "length": 0.05, "width": 0.05}, "drying": {"field": field},
               "restraint": {"base": {"stiffness": 2e6, "strength": 500.0}}}
    scene2d = {"geometry": {"thickness": 0.004, "length": 0.3, "width": 0.2}, "drying": {"field": field}}
    block = {"variants": {"paper": "p", "both": "b"}, "metrics": ["avalanche_share"], "goal": 0.2,
             "thickness": {"both": "tt"}}
    text = "\n".join(drying_process_lines(block, {"p": study([0.9, 0.9]), "b": study([0.3, 0.3]), "tt": table},
                                          {"b": scene2d, "tt": scene3d}))
    # 1e-8 x 1e5 / 0.004^2 = 62.5; 1e-8 x 4e5 / 0.008^2 = 62.5: one value
    assert "| tt | 3 |" in text and "| 62.5 |" in text.split("| tt |")[1].splitlines()[0]
    assert "| b | 1e-08 | 1e+05 | 62.5 | 31.6 | 300 x 200 |" in text  # sqrt(1e-8 x 1e5) = 31.6 mm
    assert "springs of 2e+06 Pa/m per unit plan area (strength 500 Pa)" in text
    assert "In the 3D thickness series, field and distribution (tt) meets the goal: mean avalanche share 0.1" in text
    assert "short of it by 0.1" in text  # the 2D full model, 0.3 against 0.2
    # shares of 0.15, 0.2 and 0.25: a mean of 0.2, its interval on both sides of the goal
    near = "\n".join(drying_process_lines(BLOCK, {"b": study([0.15, 0.2, 0.25])}))
    assert "its 95 % interval holds the goal: these runs cannot tell the two apart" in near
    # cells of up to 2.1e-3 m^2 on a 50 x 50 mm plate (2.5e-3 m^2): 84 %, about one cell
    assert "Cells as large as the plate: tt (mean cell area up to 84% of the 50 x 50 mm plate)" in text
