"""The workflow's last step: claims C1-C7, claims.csv and the Markdown report from workflow outputs."""
from __future__ import annotations

import math
from pathlib import Path

import xarray as xr
import yaml

from .claims import evaluate_claims, write_claims_csv
from .report import build_report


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
    "Particle size (C6): crack count and density grow as d shrinks, but in this model crack spacing "
    "scales with the lattice spacing (density about 1/d), so the trend measures the model's resolution "
    "dependence as much as the physics the paper invokes (finer pores); no pore-size law is modelled.",
    "Plates (C5): the first crack is not at a corner in our runs and junction angles cluster below 90 "
    "degrees (T and Y mixed); 3D plates use 0.2 d jitter because 0.05 d leaves cracks along the cubic "
    "lattice's face diagonals.",
    "Packings are jittered by 0.05 d only: with 0.1 d or more, the disorder of the packing alone "
    "stretches some bonds past air entry before the end of drying, so r = 0 would crack.",
]


def scene_values(studies: dict, key: str) -> str:
    """The values a dotted scene key takes in the studies' scenes (after each study's `set`)."""
    from ..workflow.steps import scene_for_case

    found = []
    for spec in studies.values():
        scene = scene_for_case(spec["scene"], None, spec.get("set") or {})
        node = scene
        for k in key.split("."):
            node = node.get(k) if isinstance(node, dict) else None
        swept = (spec.get("sweep") or {}).get(key)
        for v in (swept if swept else [node]):
            if v is not None and v not in found:
                found.append(v)
    return ", ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in found) or "see scenes"


def parameter_rows(calibration: dict, sources_path: Path, studies: dict | None = None) -> list[dict]:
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
            dotted = " " not in key and studies is not None
            value = scene_values(studies, key) if dotted else "see config/scenes"
            rows.append({"name": key, "value": value, "unit": "", "source": src})
    for key, value in calibration.get("_anchors", {}).items():
        rows.append({"name": f"anchor: {key}", "value": f"{value:g}", "unit": "", "source": "config/config.yaml"})
    return rows


def speed_error_caption(table_path, defaults: dict) -> str:
    """What the figure shows and, per knob, the default's cost and errors."""
    import csv

    rows = list(csv.DictReader(Path(table_path).open()))
    parts = []
    for knob in sorted({r["knob"] for r in rows}):
        default = defaults.get(knob)
        at = [r for r in rows if r["knob"] == knob and default is not None
              and math.isclose(float(r["value"]), float(default))]
        if not at:
            continue
        ref = at[0]["reference"]
        errs = ", ".join(f"{r['metric']} {float(r['error']):.3g}" for r in at)
        parts.append(f"{knob} = {default:g} ({float(at[0]['wall_time_s']):.1f} s per run; against {ref}): {errs}")
    return ("Wall time against error, one point per setting: crack statistics against each knob's reference "
            "(relative; first-crack w and position absolute), accuracy probes against analytic values. "
            + "; ".join(parts) + ".")


def make_report(inputs, outputs, params) -> None:
    datasets = {Path(p).stem: xr.open_dataset(p).load() for p in inputs.datasets}
    paper = params.paper
    runs = lambda study: [str(p) for p in datasets[study].run_path.values.ravel() if str(p)]  # noqa: E731
    claims = evaluate_claims(
        datasets.get(paper["fig03"]), datasets.get(paper["fig09"]), datasets.get(paper["fig10"]),
        datasets.get(paper["fig11"]), free_runs=[Path(p) for p in runs(paper["fig03"])],
        all_datasets=list(datasets.values()))
    write_claims_csv(claims, outputs.claims)
    calibration = yaml.safe_load(Path(inputs.calibration).read_text())
    sources = Path("config/parameter_sources.yaml")
    figures = {}
    for png in inputs.figures:
        stem = Path(png).with_suffix("")
        figures[stem.name] = [Path(f"{stem}.png"), Path(f"{stem}.pdf")]
    notes = {"differences": differences(calibration), "captions": {}}
    if params.speed_error:
        from ..workflow.steps import scene_for_case
        from .numerics_report import KNOBS, PURPOSES, cost_section, defaults_section, quasi_static_section

        def defaults_of(study):
            spec = params.studies[paper[study]]
            scene = scene_for_case(spec["scene"], None, spec.get("set") or {})
            return {k: _get(scene, k) for k in KNOBS}

        crack, curve = defaults_of("fig09"), defaults_of("fig03")
        table = inputs.speed_error[0]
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
    if getattr(inputs, "simplifications", None):
        from .numerics_report import simplifications_section

        notes.setdefault("sections", []).append(
            ("Model only what a scene needs", [
                "Cost saved and error paid by each simplification the workflow uses (wall times in s "
                "on one thread; differences in m for displacements, relative for float32 frames; for "
                "the plan view, means over the runs of the fig10 and fig11 studies at the same spacing, "
                "which also differ in jitter and nu as the scenes say)."] + [""]
             + simplifications_section(inputs.simplifications[0])))
    build_report(Path(outputs.report), figures, claims, parameter_rows(calibration, sources, params.studies), datasets, notes)


def _get(scene: dict, dotted: str):
    node = scene
    for k in dotted.split("."):
        node = node[k]
    return node
