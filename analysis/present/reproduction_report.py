"""The workflow's last step: claims C1-C9, claims.csv and the Markdown report from workflow outputs.

Everything comes in as plain paths and values: the workflow script (workflow/scripts/report.py)
turns Snakemake's objects into them and passes the studies' scenes already resolved, so nothing
here reads a scene file.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import pandas as pd
import yaml

from dlsm import _core
from dlsm.analysis.present.numerics_report import (
    cost_section,
    defaults_section,
    quasi_static_section,
    simplifications_section,
    speed_error_caption,
)
from dlsm.analysis.present.report import CAPTIONS, build_report, crack_metrics_note
from dlsm.analysis.study.claims import evaluate_claims, write_claims_csv
from dlsm.analysis.study.boundary_conditions import boundary_lines, boundary_study
from dlsm.analysis.study.convergence import convergence as convergence_result
from dlsm.analysis.study.orientation import orientation_lines, orientation_study
from dlsm.analysis.study.particle_size import particle_size_lines, particle_size_study
from dlsm.analysis.study.quasi_static import damping_dependence, damping_dependence_text
from dlsm.analysis.study.speed_error import KNOBS, PURPOSES
from dlsm.analysis.study.thickness import thickness_series_points
from dlsm.dataset import load_run
from dlsm.soil_calibration import calibrate_soil


def differences(calibration: dict) -> list[str]:
    """The list of differences, with every number computed from the calibration file."""
    eps_v = calibration["drying.eps_v_final"]
    side = eps_v / 3.0
    a_exact = -math.log1p(-side)
    finite = 1.0 - (1.0 - side) ** 3
    return [
        f"Drying exponent: the paper prints a = {side:.4f}, which is eps_v^f / 3; eq 14 gives "
        f"a = -ln(1 - eps_v^f / 3) = {a_exact:.5f}. This reproduction uses the exact value (drying.a: exact).",
        f"Volumetric strain: with eq 5 per direction, each side shortens by eps_v^f / 3 = {side:.4f} at w_f, "
        f"so the finite volumetric strain is 1 - (1 - {side:.4f})^3 = {finite:.3f}; {eps_v} is the small-strain "
        "sum of the three (Fig 3 shows both the point and the curve).",
    ] + DIFFERENCES


DIFFERENCES = [
    "The paper gives no E, nu, density, sigma_s*, sigma_t*, weak-bond factor kappa, interface "
    "stiffness or strength, notch layout or w0; they are calibrated from published anchors or "
    "assumed, as the parameter table states.",
    "The random ratio selects weak water bonds (air entry at kappa sigma_s*); the paper does not say "
    "how much lower their threshold is.",
    "The 2D plan view stands in for thin layers (Fig 9 bar, Fig 11 plate), as DESIGN section 4 plans.",
    "Particle size (C6): with the paper's brittle rule a spring breaks at a fixed strain, so the energy a "
    "crack dissipates scales with d and the spacing is the lattice resolution; a trend with d then measures "
    "mesh dependence, not the finer pores the paper invokes (no pore-size law is modelled). C6 is reported "
    "as not testable here; the convergence study (figure convergence, claim C8) runs the fracture-energy "
    "law with a heterogeneity length in metres beside paper mode.",
    "Plates (C5): decided on the first crack's position against random initiation and on the crack "
    "network's junction types (T share); 3D plates use 0.2 d jitter because 0.05 d leaves cracks along the "
    "cubic lattice's face diagonals. On these 3D plates cells, junctions and density move by 10-20 % over "
    "the crack network's closing and bridging lengths, but the T share falls from about 0.7 to 0.4 when the "
    "closing length reaches 10 mm (docs/crack-metrics.md, 'On real runs'), so the T-junction part of C5 "
    "depends on that setting.",
    "The bar's packing is jittered by 0.05 d only: with 0.1 d or more, the disorder of the packing alone "
    "stretches some bonds past air entry before the end of drying, so r = 0 would crack. The plates reach "
    "air entry at r = 0 whatever their jitter (section 'Air-entry margin of each crack scene (C2)').",
]


def coarsest_spacing_lines(result: dict, tolerance: float) -> list[str]:
    """Per scene and law of the convergence study, the coarsest spacing whose mean of each metric
    (and every finer one's) is within the tolerance of the finest spacing's (figure convergence;
    paper/convergence.csv has the intervals)."""
    lines = [f"The coarsest particle spacing whose seed mean is within {100 * tolerance:g} % of the finest "
             "spacing's (with every finer spacing), per scene, law and statistic; 'none' where even the second "
             "finest is outside, 'n/a' where the finest has nothing to compare with. A statistic that allows a coarser spacing can be studied at it for less cost; "
             "the workflow's crack studies keep the paper's spacings (d = 2 mm) in paper mode.", ""]
    rows = []
    for scene, laws in result.items():
        for law, per in laws.items():
            cells = []
            for metric, r in per.items():
                d = r["coarsest_within"]
                finest = r["spacing"][0] if len(r["spacing"]) else float("nan")
                if not math.isfinite(r["change_finest"]):  # nothing at the finest spacing (e.g. no energy)
                    cells.append(f"{metric}: n/a")
                    continue
                cells.append(f"{metric}: " + ("none" if not math.isfinite(d) or d <= finest
                                              else f"{d * 1e3:g} mm"))
            rows.append(f"- {scene}, {'fracture-energy law' if law == 'law' else 'paper mode'}: " + "; ".join(cells))
    return lines + rows


def air_entry_lines(records: list[dict], nominal: dict | None = None) -> list[str]:
    """The air-entry margin of each crack scene (dlsm.studies.air_entry) as report lines: a
    homogeneous soil (r = 0) with failure off, its peak effective strain over air entry; with
    ``nominal`` (soil_calibration.calibrate_soil's '_air_entry'), the calibrated margin of a
    fully restrained soil first."""
    lines = ["Each crack scene at r = 0 with failure off (no spring breaks, no water bond fails), dried and "
             "relaxed as in its study: the largest effective strain u_n / l0 + eps_s of its bonds over the "
             "air-entry strain sigma_s* / E (eqs 10-12), read at 60 evenly spaced steps. Below 1, a homogeneous "
             "soil never reaches air entry there and cannot crack by the paper's mechanism; above 1 it can, "
             "whatever the heterogeneity.", ""]
    if nominal:
        lines += [f"The calibration sets the bulk air entry by its margin m = {nominal['margin']:.3f} "
                  f"(calibration anchor air_entry_margin, or air_entry_w = {nominal['w']:.3g}, Hu et al. 2008): a "
                  f"fully restrained homogeneous soil reaches {nominal['margin']:.3f} of the air-entry strain at the "
                  "end of the drying. A scene's own margin below differs from m by its restraint and packing: a "
                  "partly restrained body stays below it; notches, corners and the lattice's jitter raise it.", ""]
    lines += ["| study | point | model | d (mm) | h (mm) | margin | bonds past air entry at the peak | w at the peak |",
             "|---|---|---|---|---|---|---|---|"]
    for r in sorted(records, key=lambda r: (r["study"], r["spacing"])):
        h = f"{r['thickness'] * 1e3:g}" if r.get("thickness") else ""
        lines.append(f"| {r['study']} | {r['point']} | {r['model']} | {r['spacing'] * 1e3:g} | {h} | "
                     f"{r['margin']:.3f} | {100 * r['share_above']:.2g} % | {r['peak_w']:.3f} |")
    above = [r for r in records if r["margin"] >= 1]
    lines += ["", f"{len(above)} of {len(records)} scenes reach air entry with no heterogeneity"
              + (f" ({', '.join(sorted({r['study'] for r in above}))})." if above else ".")]
    return lines


def model_line(scene: dict) -> str:
    """One sentence on the model a scene runs: failure law, packing, Poisson's ratio and what it
    makes of the DLSM shear spring (k_s / k_n from the calibration formulas, eqs 1-2)."""
    geometry, material = scene.get("geometry", {}), scene.get("material", {})
    packing = scene.get("packing", {})
    nu = float(material.get("nu", float("nan")))
    if geometry.get("model") == "3d":
        lattice, formulation = "3D simple cubic lattice", _core.Formulation.three_d
    elif material.get("formulation") == "plane_strain":
        lattice, formulation = "2D hexagonal lattice (plane strain)", _core.Formulation.plane_strain
    else:
        lattice, formulation = "2D hexagonal lattice (plane stress)", _core.Formulation.plane_stress
    k = _core.calibrate(1.0, nu, 1.0, formulation)  # the engine's eqs 1-2: only k_s / k_n is used
    ratio = k.k_s / k.k_n
    jitter = float(packing.get("jitter", 0.0))
    law = material.get("failure_law", "brittle")
    law_text = ("softening springs with fracture energy "
                f"G_f = {material.get('fracture_energy')} J/m^2" if law == "softening"
                else "brittle springs (the paper's rule)")
    shear = ("k_s = 0: a central-force lattice with no DLSM shear spring" if abs(ratio) < 1e-12
             else f"k_s = {ratio:.3g} k_n (DLSM shear springs on)")
    if packing.get("kind") == "irregular":
        return (f" Model: {law_text}; 2D irregular packing (Poisson-disk particles, Delaunay bonds; "
                f"k_n and k_s from the patch test); nu = {nu:g}.")
    return f" Model: {law_text}; {lattice}, jitter {jitter:g} d; nu = {nu:g}, {shear}."


def model_captions(paper: dict, scenes: dict) -> dict:
    """Captions of the paper figures with the model each one runs (model_line of its study's
    scene): every figure states its law, packing and nu."""
    return {fid: CAPTIONS[fid] + model_line(scenes.get(study) or {})
            for fid, study in paper.items() if fid in CAPTIONS}


def scene_values(scenes: dict, sweeps: dict, key: str) -> str:
    """The values a dotted scene key takes over the studies: in each study's scene
    ({study: scene dict}) or, where the study sweeps the key ({study: sweep dict}), its swept values."""
    found = []
    for name, scene in scenes.items():
        node = scene
        for k in key.split("."):
            node = node.get(k) if isinstance(node, dict) else None
        swept = (sweeps.get(name) or {}).get(key)
        for v in (swept if swept else [node]):
            if v is not None and v not in found:
                found.append(v)
    return ", ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in found) or "see scenes"


def parameter_rows(calibration: dict, sources_path: Path, scenes: dict | None = None,
                   sweeps: dict | None = None) -> list[dict]:
    """Rows (name, value, unit, source) of the parameter table: the calibrated values, then the
    keys of the sources file that are not calibrated (their values from `scenes`, see
    :func:`scene_values`), then the calibration anchors."""
    sources = yaml.safe_load(Path(sources_path).read_text()) if Path(sources_path).exists() else {}
    rows = []
    derivation = calibration.get("_derivation", {})
    for key, value in calibration.items():
        if key.startswith("_"):
            continue
        rows.append({"name": key, "value": f"{value:.6g}" if isinstance(value, float) else str(value),
                     "unit": "Pa" if "stress" in key or "strength" in key or key.endswith(".E") else "-",
                     "source": f"{sources.get(key, '')} [{derivation.get(key, 'anchor')}]"})
    for key, src in sources.items():
        if key not in calibration:
            dotted = " " not in key and scenes is not None
            value = scene_values(scenes, sweeps or {}, key) if dotted else "see config/scenes"
            rows.append({"name": key, "value": value, "unit": "", "source": src})
    for key, value in calibration.get("_anchors", {}).items():
        rows.append({"name": f"anchor: {key}", "value": f"{value:g}", "unit": "", "source": "config/config.yaml"})
    return rows


def _scene_label(scene: dict) -> str:
    """A crack scene's name for the claims: '3D plate h = 12 mm, d = 3 mm' and the like."""
    g = scene["geometry"]
    kind = "3D plate" if g.get("model") == "3d" else "2D plate"
    h = f"h = {g['thickness'] * 1e3:g} mm, " if g.get("model") == "3d" and g.get("thickness") else ""
    return f"{kind} {h}d = {g['spacing'] * 1e3:g} mm"


def make_report(report_path, claims_path, dataset_paths, calibration_path, figure_paths, paper: dict,
                scenes: dict, sweeps: dict, parameter_sources_path, speed_error_table=None,
                simplifications_table=None, controls: dict | None = None,
                claim_settings: dict | None = None, quasi_static: dict | None = None,
                convergence: dict | None = None, thickness_series=(), air_entry_paths=(),
                orientation: dict | None = None, particle_size: dict | None = None,
                boundary_conditions=(), scene_controls=(), experiments: dict | None = None,
                drying_stages_table=None) -> Path:
    """Decide the claims, write claims.csv and the report.

    Parameters
    ----------
    report_path, claims_path : path
        The report (Markdown) and the claims table (CSV) to write.
    dataset_paths : sequence of path
        The study datasets, one per study, each named by its study (the file's stem).
    calibration_path : path
        The calibration YAML.
    figure_paths : sequence of path
        The PNG of every figure, in report order (its PDF beside it).
    paper : dict
        Paper figure id (fig03, ...) -> study name.
    scenes : dict
        Study name -> the study's scene (base scene with the study's ``set``, as a dict).
    sweeps : dict
        Study name -> the study's ``sweep`` ({dotted key: values}; {} when none).
    parameter_sources_path : path
        YAML of the parameters' sources.
    speed_error_table, simplifications_table : path, optional
        The speed-error and simplifications CSV tables; their sections are left out when None.
    thickness_series : sequence of dict, optional
        The workflow config's ``thickness_series`` ({study, control}): claim C9, thickness and
        spacing from each study's scene (a study swept in geometry.thickness gives one point per
        thickness).
    scene_controls : sequence of dict, optional
        The workflow config's ``scene_controls`` ({study, control}): further r = 0 controls for C2.
    experiments : dict, optional
        The workflow config's ``experiments`` ({stages, junction_control}): claims C10-C13
        (dlsm.analysis.study.experiment_claims), with ``drying_stages_table`` (paper/drying_stages.csv).
    air_entry_paths : sequence of path, optional
        JSON records of dlsm.workflow.steps.air_entry_case (the section on C2's air-entry margin).
    orientation : dict, optional
        The workflow config's ``orientation`` ({studies, packing_study}): the section on crack
        directions against the packing (dlsm.analysis.study.orientation).
    particle_size : dict, optional
        The workflow config's ``particle_size`` ({paper, law, metrics}): Fig 11 twice
        (dlsm.analysis.study.particle_size).
    boundary_conditions : sequence of dict, optional
        The workflow config's ``boundary_conditions`` ({study, metrics}): the section on restraint
        parameters the paper does not give (dlsm.analysis.study.boundary_conditions).
    """
    datasets = {Path(p).stem: load_run(p) for p in dataset_paths}
    runs = lambda study: [str(p) for p in datasets[study].run_path.values.ravel() if str(p)]  # noqa: E731
    conv = convergence or {}
    conv_result = (convergence_result(datasets, conv["scenes"], conv["metrics"], conv["tolerance"])
                   if conv.get("scenes") else None)
    exp = experiments or {}
    claims = evaluate_claims(
        datasets.get(paper["fig03"]), datasets.get(paper["fig09"]), datasets.get(paper["fig10"]),
        datasets.get(paper["fig11"]), free_runs=[Path(p) for p in runs(paper["fig03"])],
        all_datasets=list(datasets.values()),
        controls={fig: datasets.get(study) for fig, study in (controls or {}).items()},
        settings=claim_settings, convergence=conv_result, convergence_tolerance=conv.get("tolerance"),
        thickness_series=thickness_series_points(thickness_series, datasets, scenes),
        scene_controls=[(_scene_label(scenes[e["study"]]), datasets.get(e["study"]), datasets.get(e["control"]))
                        for e in scene_controls or []],
        stages_table=pd.read_csv(drying_stages_table) if exp and drying_stages_table else None,
        stages=datasets.get(exp.get("stages")), stages_control=datasets.get(exp.get("junction_control")))
    write_claims_csv(claims, claims_path)
    calibration = yaml.safe_load(Path(calibration_path).read_text())
    figures = {}
    for png in figure_paths:
        stem = Path(png).with_suffix("")
        figures[stem.name] = [Path(f"{stem}.png"), Path(f"{stem}.pdf")]
    notes = {"differences": differences(calibration), "captions": model_captions(paper, scenes),
             "crack_metrics": crack_metrics_note()}
    if speed_error_table is not None:
        def defaults_of(study):
            return {k: _get(scenes[paper[study]], k) for k in KNOBS}  # named settings as given

        crack, curve = defaults_of("fig09"), defaults_of("fig03")
        table = speed_error_table
        notes["captions"]["speed_error"] = speed_error_caption(table, crack)
        notes["sections"] = [
            ("Speed against error: the defaults",
             defaults_section(table, crack, PURPOSES["crack"],
                              f"Crack studies ({paper['fig09']}, {paper['fig10']}, {paper['fig11']} and the extra "
                              "sweeps share these numerical settings). ")
             + [""] + defaults_section(table, curve, PURPOSES["drying curve"],
                                       f"Drying curve ({paper['fig03']}: Figs 3 and 8; only tau is measured "
                                       "with plain drying, the other knob studies use the crack studies' "
                                       "scheme). ", knobs=("solver.tau_periods",))),
            ("Is the drying quasi-static?", quasi_static_section(table)),
            ("Cost against the number of particles", cost_section(datasets)),
        ]
    qs = quasi_static or {}
    if qs.get("study") in datasets:
        solver = scenes[qs["study"]].get("solver", {})
        setting = (f"the slowest drying (study {qs['study']}: tau = {solver.get('tau_periods', 'n/a')} T1, "
                   f"hold {solver.get('hold_periods', 'n/a')} T1)")
        text = damping_dependence_text(damping_dependence(datasets[qs["study"]], qs["metrics"], qs["tolerance"]),
                                       qs["tolerance"], setting)
        sections = notes.setdefault("sections", [])
        at = next((k for k, (title, _) in enumerate(sections) if title == "Is the drying quasi-static?"), None)
        if at is None:
            sections.append(("Is the drying quasi-static?", [text]))
        else:
            sections[at] = (sections[at][0], list(sections[at][1]) + ["", text])
    if conv_result:
        notes.setdefault("sections", []).append(("Convergence: the coarsest spacing each statistic allows",
                                                 coarsest_spacing_lines(conv_result, conv["tolerance"])))
    size = particle_size or {}
    if size.get("paper") in datasets and size.get("law") in datasets:
        trends = particle_size_study(datasets[size["paper"]], datasets[size["law"]], list(size["metrics"]))
        notes.setdefault("sections", []).append(("Particle size: resolution or physics?", particle_size_lines(trends)))
    bc = [e for e in boundary_conditions or () if e["study"] in datasets]
    if bc:
        notes.setdefault("sections", []).append(("Boundary conditions the paper does not give",
                                                 boundary_lines(boundary_study(datasets, bc))))
    orient = orientation or {}
    if orient.get("studies") and all(s in datasets for s in orient["studies"]):
        result = orientation_study(datasets, scenes, list(orient["studies"]), orient.get("packing_study"))
        notes.setdefault("sections", []).append(("Crack directions and the packing", orientation_lines(result)))
    if air_entry_paths:
        notes.setdefault("sections", []).append(
            ("Air-entry margin of each crack scene (C2)",
             air_entry_lines([json.loads(Path(p).read_text()) for p in air_entry_paths],
                             calibrate_soil(calibration["_anchors"])["_air_entry"])))
    if simplifications_table is not None:
        notes.setdefault("sections", []).append(
            ("Model only what a scene needs", [
                "Cost saved and error paid by each simplification the workflow uses (wall times in s "
                "on one thread; differences in m for displacements, relative for float32 frames; for "
                "the plan view, means over the runs of the fig10 and fig11 studies at the same spacing, "
                "which also differ in jitter and nu as the scenes say)."] + [""]
             + simplifications_section(simplifications_table)))
    rows = parameter_rows(calibration, parameter_sources_path, scenes, sweeps)
    return build_report(Path(report_path), figures, claims, rows, datasets, notes)


def _get(scene: dict, dotted: str):
    node = scene
    for k in dotted.split("."):
        node = node[k]
    return node
