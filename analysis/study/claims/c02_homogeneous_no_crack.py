"""C2: a homogeneous soil (random ratio r = 0) does not crack, in every crack scene."""
from __future__ import annotations

import numpy as np

from dlsm.analysis.study.claims.claim import Claim, Setting
from dlsm.analysis.study.claims.data import ci_text, flat, g, param_flat, ran
from dlsm.analysis.study.statistics import mean_confidence_interval

SETTINGS = {"c2_control_ratio": Setting(0.10, 0.0, 1.0)}  # the r > 0 level each r = 0 control is set beside


def statement(s: dict) -> str:
    return ("A homogeneous soil (random ratio r = 0) does not crack. Rule: in every crack scene (the "
            "bar, each 2D plate spacing, the 3D plate) every r = 0 run has no broken spring "
            "(n_broken_final == 0: every spring of the body, below a 3D plate's top layer too); one "
            "cracking run refutes it.")


def _scenes(inp, ratio: float) -> list[tuple[str, np.ndarray, dict]]:
    """(scene name, broken springs of its r = 0 runs, {metric: (r = 0 values, r = ratio values)}) of
    every crack scene with a control: the bar's r = 0 point, the plate's and each plate spacing's
    control study, the thickness series' controls and the further scene controls."""
    bar, plate, sizes = inp.bar, inp.plate, inp.sizes
    controls = {k: v for k, v in (inp.controls or {}).items() if v is not None}
    known = {id(ds) for ds in controls.values()}
    extra = [(f"3D plate h = {h * 1e3:g} mm, d = {d * 1e3:g} mm", ds, ctrl)
             for h, ds, d, ctrl in inp.thickness_series if ds is not None and ctrl is not None and id(ctrl) not in known]
    extra += [(name, ds, ctrl) for name, ds, ctrl in inp.scene_controls if ctrl is not None and id(ctrl) not in known]
    out = []
    compare = ("net_n_segments", "net_density_per_m")

    def broken(ds, mask):
        """The r = 0 runs' broken springs, the whole body's (n_broken_final; the bond graph's
        graph_n_broken_bonds counts a 3D plate's top layer only); runs without it are left out."""
        nb = flat(ds, "n_broken_final")[mask]
        return nb[np.isfinite(nb)]

    def pair(ds0, mask0, ds1, mask1):
        return {m: (flat(ds0, m)[mask0], flat(ds1, m)[mask1]) for m in compare}

    if bar is not None:
        r, ok = param_flat(bar), ran(bar)
        if (ok & (r == 0)).any():
            out.append(("bar", broken(bar, ok & (r == 0)),
                        pair(bar, ok & (r == 0), bar, ok & np.isclose(r, ratio))))

    def plate_scene(name, study, ctrl):
        c_ok = ran(ctrl)
        return (name, broken(ctrl, c_ok),
                pair(ctrl, c_ok, study, ran(study)) if study is not None else {})

    if controls.get("fig10") is not None:
        out.append(plate_scene("3D plate", plate, controls["fig10"]))
    ctrl = controls.get("fig11")
    if ctrl is not None:
        d0, ok0 = param_flat(ctrl), ran(ctrl)
        d1 = param_flat(sizes) if sizes is not None else None
        for d in np.unique(d0[ok0]):
            m0 = ok0 & (d0 == d)
            cmp = pair(ctrl, m0, sizes, ran(sizes) & np.isclose(d1, d)) if sizes is not None else {}
            out.append((f"2D plate d = {d * 1e3:g} mm", broken(ctrl, m0), cmp))
    out += [plate_scene(name, study, ctrl) for name, study, ctrl in extra]
    return out


def decide(rows, inp) -> dict:
    """Per crack scene: no r = 0 run breaks a spring; each control is set beside its r > 0 runs."""
    ratio = rows.s["c2_control_ratio"]
    scenes = _scenes(inp, ratio)
    if not scenes:
        return rows.no_data("C2", "no run at random ratio 0")
    parts, total, cracked, worst, scenes_cracked = [], 0, 0, 0.0, 0
    scenes = [sc for sc in scenes if sc[1].size]  # a control study none of whose runs ran says nothing
    if not scenes:
        return rows.no_data("C2", "no r = 0 run finished")
    for name, nb0, cmp in scenes:
        total += nb0.size
        cracked += int((nb0 > 0).sum())
        scenes_cracked += int((nb0 > 0).any())
        worst = max(worst, float(nb0.max()) if nb0.size else 0.0)
        text = (f"{name}: r = 0 runs with a broken spring {int((nb0 > 0).sum())} of {nb0.size}, broken springs "
                f"per run {ci_text(mean_confidence_interval(nb0))}")
        seg0, seg1 = (v[np.isfinite(v)] for v in cmp.get("net_n_segments", (np.zeros(0), np.zeros(0))))
        if seg1.size:
            text += (f"; crack segments at r = 0 {g(seg0.mean()) if seg0.size else 'n/a'} against "
                     f"{g(seg1.mean())} at r = {ratio * 100:g} % (means, n = {seg0.size} and {seg1.size})")
        parts.append(text)
    return rows.row("C2", cracked == 0, "; ".join(parts), total,
                    test="every r = 0 run of every scene: no broken spring",
                    null="none (a rule on every run; one cracking run refutes)",
                    n=len(scenes), effect="share of scenes whose r = 0 runs break a spring (the scene is the "
                    "unit: the bar's seeds and the plates' single controls are not pooled)",
                    estimate=scenes_cracked / len(scenes), n_broken_max=worst, n_control_runs_cracked=cracked,
                    n_scenes=len(scenes), n_scenes_cracked=scenes_cracked)


CLAIM = Claim("C2", "fig09", "claim", SETTINGS, statement, decide, registered="2026-12-25", rule_sha="ee6f0fbe1531")
