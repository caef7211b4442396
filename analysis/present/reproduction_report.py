"""The workflow's last two steps: the claims (claims.csv) and the Markdown report, which joins the
figures, the claims, the sections the studies' rules wrote (dlsm.analysis.present.sections) and
the parameter table.

Everything comes in as plain paths and values: the workflow scripts (workflow/scripts/claims.py,
report.py) turn Snakemake's objects into them and pass the studies' scenes already resolved, so
nothing here reads a scene file.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import pandas as pd
import yaml

from dlsm import _core
from dlsm.analysis.present.claims_history import verdict_changes
from dlsm.analysis.present.report import CAPTIONS, build_report, crack_metrics_note
from dlsm.analysis.present.sweep_figure import CAPTION as SWEEP_CAPTION
from dlsm.analysis.study.claims import check_claim_settings, evaluate_claims, verdict_text, write_claims_csv
from dlsm.analysis.study.pipeline_null import study_t_null
from dlsm.analysis.study.thickness import thickness_series_points
from dlsm.atomic import write_text_atomic
from dlsm.dataset import load_run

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
    "The 2D plan view stands in for thin layers (Fig 9 bar, Fig 11 plate; docs/model.md, \"The paper's scenes\").",
    "Particle size (C6): with the paper's brittle rule a spring breaks at a fixed strain, so the energy a "
    "crack dissipates scales with d and the spacing is the lattice resolution; a trend with d then measures "
    "mesh dependence, not the finer pores the paper invokes (no pore-size law is modelled). C6 is reported "
    "as not testable here; the convergence study (figure convergence, claim C8) runs the fracture-energy "
    "law with a heterogeneity length in metres beside paper mode.",
    "Plates (C5): decided on the first crack's position against random initiation and on the crack "
    "network's junction types (T share); 3D plates use 0.2 d jitter because 0.05 d leaves cracks along the "
    "cubic lattice's face diagonals. On these 3D plates cells, junctions and density move by 10-20 % over "
    "the crack network's closing and bridging lengths, but the T share fell from about 0.7 to 0.4 when the "
    "closing length reached 10 mm (docs/crack-metrics.md, 'On real runs'; measured with the earlier T rule, "
    "which also counted narrow fans), so the T-junction part of C5 depends on that setting.",
    "The bar's packing is jittered by 0.05 d only: with 0.1 d or more, the disorder of the packing alone "
    "stretches some bonds past air entry before the end of drying, so r = 0 would crack. The plates reach "
    "air entry at r = 0 whatever their jitter (section 'Air-entry margin of each crack scene (C2)').",
    "Drying as a process (section 'Drying as a process', beyond the paper): the water bond's force "
    "stays eq 9a (k_n eps_s l0, from each particle's own eps_s); the van Genuchten curve sets the spread "
    "of the air-entry values and, in the retention-curve and full-model rows, the suction that air entry "
    "reads (w_r from the calibrated air entry, not measured for this silt). The diffusivity D = 9e-8 m^2/s "
    "rests on an assumed permeability of 0.06 cm/day, a hundredth of the silt class mean of Carsel and "
    "Parrish (1988), and the evaporation rate is assumed; a crack does not cut the diffusion, and the base's "
    "shear springs do not grow with the thickness.",
]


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


def claim_rows(dataset_paths, paper: dict, scenes: dict, controls: dict | None = None,
               claim_settings: dict | None = None, convergence: dict | None = None,
               convergence_tolerance: float | None = None, thickness_series=(),
               scene_controls=(), experiments: dict | None = None, drying_stages_table=None,
               network_settings: dict | None = None, null_seed: int = 1) -> list[dict]:
    """Every claim's row (dlsm.analysis.study.claims) from the workflow's outputs.

    dataset_paths: the study datasets, each named by its study (the file's stem); paper: figure id
    (fig03, ...) -> study; scenes: study -> its scene; the rest are the workflow config's blocks
    (``controls``, ``claims``, ``thickness_series``, ``scene_controls``, ``experiments``), the
    convergence study's result as the rule ``convergence`` computed it
    (dlsm.analysis.study.convergence.read_convergence_json) with its tolerance, and the
    drying-stages table (C10-C12); network_settings: the config's ``crack_network``, with which
    the T-share null of C5 and C12 and C14's bounds are measured on the plate's and the stages
    study's lattices (dlsm.analysis.study.pipeline_null), its drawings seeded by ``null_seed`` (another for the
    fresh-seed twins, so their null is drawn anew too).
    """
    datasets = {Path(p).stem: load_run(p) for p in dataset_paths}
    exp = experiments or {}
    patterns = int(check_claim_settings(claim_settings or {})["t_null_patterns"])
    stages = datasets.get(exp.get("stages"))
    t_nulls = {key: study_t_null(ds, patterns, network_settings, seed=null_seed, kind=kind) for key, ds, kind in
               (("plate", datasets.get(paper.get("fig10")), "random"), ("stages", stages, "random"),
                ("stages_straight_pair", stages, "straight_pair")) if ds is not None}
    return evaluate_claims(
        datasets.get(paper.get("fig03")), datasets.get(paper.get("fig09")), datasets.get(paper.get("fig10")),
        datasets.get(paper.get("fig11")),
        all_datasets=list(datasets.values()),
        controls={fig: datasets.get(study) for fig, study in (controls or {}).items()},
        settings=claim_settings, convergence=convergence, convergence_tolerance=convergence_tolerance,
        thickness_series=thickness_series_points(thickness_series, datasets, scenes),
        scene_controls=[(_scene_label(scenes[e["study"]]), datasets.get(e["study"]), datasets.get(e["control"]))
                        for e in scene_controls or []],
        stages_table=pd.read_csv(drying_stages_table) if exp and drying_stages_table else None,
        stages=stages, stages_control=datasets.get(exp.get("junction_control")),
        t_nulls=t_nulls)


def write_claims(rows: list[dict], csv_path, rows_path) -> None:
    """claims.csv (the table users read) and every row's fields as JSON (the report's input)."""
    write_claims_csv(rows, csv_path)
    write_text_atomic(rows_path, json.dumps(rows, indent=1, default=lambda v: v.item() if hasattr(v, "item") else str(v)))


#: make_report without a committed claims table to compare with.
NOT_COMPARED = object()


def make_report(report_path, claims_path, dataset_paths, calibration_path, figure_paths, section_paths,
                paper: dict, scenes: dict, sweeps: dict, parameter_sources_path,
                previous_claims=NOT_COMPARED, changelog_since: list[str] | None = None) -> Path:
    """The report: the figures, the claims (``claims_path``: the rows write_claims wrote), the
    sections in the order given (``section_paths``: files of dlsm.analysis.present.sections, each
    with its heading) and the parameter table.

    dataset_paths: the study datasets, each named by its study (run statistics, commits);
    calibration_path: the calibration YAML; figure_paths: the PNG of every figure, in report order
    (its PDF beside it); paper: figure id -> study; scenes: study -> its scene; sweeps: study ->
    its ``sweep`` ({dotted key: values}); parameter_sources_path: YAML of the parameters' sources;
    previous_claims: the committed claims table to list the changed verdicts against
    (claims_history.committed_claims; None: none found), or left out for no comparison;
    changelog_since: the CHANGELOG entries added since that report (claims_history.
    changelog_since_report), quoted beside each changed verdict they name.
    """
    datasets = {Path(p).stem: load_run(p) for p in dataset_paths}
    claims = json.loads(Path(claims_path).read_text())
    calibration = yaml.safe_load(Path(calibration_path).read_text())
    figures = {}
    for png in figure_paths:
        stem = Path(png).with_suffix("")
        figures[stem.name] = [Path(f"{stem}.png"), Path(f"{stem}.pdf")]
    captions = model_captions(paper, scenes)
    captions.update({name: SWEEP_CAPTION for name in figures if name.startswith("sweep_")})
    notes = {"differences": differences(calibration), "captions": captions,
             "crack_metrics": crack_metrics_note(),
             "sections": [Path(p).read_text().rstrip("\n").split("\n") for p in section_paths]}
    if previous_claims is not NOT_COMPARED:
        notes["verdict_changes"] = verdict_changes(previous_claims, claims, verdict_text, changelog_since)
    rows = parameter_rows(calibration, parameter_sources_path, scenes, sweeps)
    return build_report(Path(report_path), figures, claims, rows, datasets, notes)
