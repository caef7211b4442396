"""The Markdown reproduction report: figures, parameters, claims C1-C14, differences, run statistics.

Every number in the report comes from its inputs: the claims rows (their ``measured`` text is
copied verbatim), the parameter rows, the notes, and counts and sums over the study datasets.
"""

from __future__ import annotations

import os
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
import xarray as xr

from dlsm.analysis.study.aggregate import listed_runs
from dlsm.analysis.study.claims import verdict_text
from dlsm.atomic import write_text_atomic
from dlsm.dataset import load_run

CAPTIONS = {
    "fig03": "Shrinkage strains of the free bar against water content, with the saturation line and the "
             "calibration point.",
    "fig08": "The free bar at its first and last saved frame (displacement magnification stated on the figure).",
    "fig09": "Crack maps of the constrained bar for each random ratio with the crack network (blue; junctions "
             "by type), and the crack count (crack segments, net_n_segments) against the random ratio over seeds "
             "(mean and confidence interval).",
    "fig10": "Crack maps of the plate with the crack network and the first crack marked (cells, crack segments, "
             "T/Y/X junctions and crack density of each run in its title), the junction angles of the crack "
             "networks pooled over runs, and the T, Y and X junctions per run.",
    "fig11": "Crack maps of the plate for each particle size with the crack network, and crack segments, crack "
             "density, cells and junction types (net_*) against the particle size over seeds.",
    "convergence": "Crack statistics of the convergence study against the particle spacing d (log axis), the "
                   "fracture-energy law (softening springs, weak bonds from a random field with a length in "
                   "metres) beside paper mode (brittle springs, bond-scale white noise); mean and 95 % CI over "
                   "seeds; each panel's title gives each law's change between the two finest spacings (claim C8).",
    "speed_error": "Wall time against error, one point per setting: crack statistics against each knob's "
                   "reference (relative; first-crack w and position absolute), accuracy probes against analytic "
                   "values; the section 'Speed against error: the defaults' gives each default's cost and errors.",
    "experiments": "The model against drying experiments: (a) the crack intensity factor over the drying of each "
                   "run of the stages study, normalised by its final value, with the mean stage bounds (C10, "
                   "Tang et al. 2011); (b) junction count and network length, normalised, against the drying "
                   "clock (C11); (c) mean cell area against layer thickness at one particle spacing, log-log, with "
                   "the fitted and the published exponents (C9); (d) per-run T share of the degree-3 junctions "
                   "(C12, Goehring et al. 2010), with the regular and irregular packings beside, and C12's null: the "
                   "T share the pipeline reports for junctions of random branch directions on the study's lattice, "
                   "with its 95 % interval.",
}


def crack_metrics_note() -> str:
    """The paragraph on where the report's crack numbers come from (numbers from the analysis
    defaults, dlsm.analysis.measure.crack_network.DEFAULTS)."""
    from dlsm.analysis.measure.crack_network import DEFAULTS

    mm = 1e3
    return ("Crack metrics: crack counts, lengths, densities, cells, junction types and angles come from "
            "`dlsm.analysis.crack_network` (the per-run `net_*` metrics): cracks are the broken bonds that "
            f"opened (at least {DEFAULTS['opening_min_m'] * mm:g} mm), drawn in the deformed body at a physical "
            f"pixel size of {DEFAULTS['pixel_m'] * mm:g} mm, gaps under {DEFAULTS['close_m'] * mm:g} mm closed and "
            f"crack tips joined to a crack they point at within {DEFAULTS['bridge_m'] * mm:g} mm, "
            "skeletonised and measured with skan; a crack is a segment between nodes (the CIAS count), "
            f"a degree-3 junction is a T when one of its angles lies within {180 - DEFAULTS['t_angle_deg']:g} degrees of "
            "straight (a near-straight pair of branches), else a Y. "
            "The `graph_*` counts (e.g. `graph_n_cracks`, every cluster of broken bonds, and "
            "`graph_crack_length_m`, broken bonds times a fixed length) count broken springs and their fragments "
            "whether they opened or not: they are damage measures, not cracks, and the report uses them only as "
            "such (broken springs, C2, C7, the numerical tolerances). At d = 6 mm a crack is a chain of single "
            "broken bonds between intact bridges, which the analysis does not join: its cells and junctions are "
            "under-counted (docs/crack-metrics.md, 'On real runs').")


def _cell(value) -> str:
    """Text of a Markdown table cell (pipes escaped, one line)."""
    return str(value).replace("|", "\\|").replace("\n", " ")


def markdown_table(header: list[str], rows: list[list]) -> list[str]:
    """Lines of a Markdown table."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return lines + ["| " + " | ".join(_cell(v) for v in row) + " |" for row in rows]


def _commits(datasets: dict[str, xr.Dataset]) -> list[str]:
    """git commits named by the datasets' attributes, else by the first readable run of each
    (paper/provenance.json's run_commits counts every run's)."""
    found = []
    for ds in datasets.values():
        commit = ds.attrs.get("git_commit")
        if commit is None:
            path = next((p for p in listed_runs(ds) if Path(p).is_file()), None)
            commit = load_run(path).attrs.get("git_commit") if path else None
        if commit and str(commit) not in found:
            found.append(str(commit))
    return found


def _run_statistics(datasets: dict[str, xr.Dataset]) -> list[str]:
    """Table of runs and wall time per dataset, with the total."""
    rows, n_total, t_total = [], 0, 0.0
    for key, ds in datasets.items():
        wall = np.asarray(ds["wall_time_s"].values, dtype=np.float64).ravel() if "wall_time_s" in ds else np.zeros(0)
        paths = listed_runs(ds)
        n = len(paths) if paths else int(np.isfinite(wall).sum())
        t = float(wall[np.isfinite(wall)].sum())
        n_seeds = ds.sizes.get("seed", 0)
        rows.append([key, ds.attrs.get("study", key), ds.attrs.get("swept", "") or "(none)", n, n_seeds, f"{t:.1f}"])
        n_total += n
        t_total += t
    rows.append(["all", "", "", n_total, "", f"{t_total:.1f}"])
    return markdown_table(["dataset", "study", "swept parameter", "runs", "seeds", "total wall time (s)"], rows)


def _test_text(c: dict) -> str:
    test, null = c.get("test", ""), c.get("null", "")
    return f"{test} (null: {null})" if test and null else test


def _figure_section(fid: str, paths: list[Path], out_dir: Path, claims: list[dict], captions: dict) -> list[str]:
    png = next((Path(p) for p in paths if Path(p).suffix == ".png"), None)
    pdf = next((Path(p) for p in paths if Path(p).suffix == ".pdf"), None)
    number = fid[3:].lstrip("0") if fid.startswith("fig") else fid
    caption = captions.get(fid, CAPTIONS.get(fid, ""))
    lines = [f"### Figure {number} ({fid})", ""]
    if png is not None:
        lines += [f"![{fid}]({Path(os.path.relpath(png, out_dir)).as_posix()})", ""]
    link = f" ([PDF]({Path(os.path.relpath(pdf, out_dir)).as_posix()}))" if pdf is not None else ""
    label = f"Paper Figure {number}." if fid.startswith("fig") else "Extra figure."
    lines += [f"*{label}* {caption}{link}", ""]
    checked = [c for c in claims if c.get("figure") == fid]
    summary = "; ".join(f"{c['claim']} ({verdict_text(c)}): {c['measured']}" for c in checked)
    lines += [f"Numbers: {summary or 'no claim is checked on this figure.'}", ""]
    return lines


def build_report(out_md: Path, figures: dict[str, list[Path]], claims: list[dict], parameters: list[dict],
                 datasets: dict[str, xr.Dataset], notes: dict) -> Path:
    """Write the reproduction report as Markdown, atomically.

    Parameters
    ----------
    out_md : Path
        Report file; figure links are relative to its folder.
    figures : dict of str -> list of Path
        Files of each figure (e.g. ``{"fig09": [pdf, png]}``), in report order.
    claims : list of dict
        Rows of :func:`dlsm.analysis.study.claims.evaluate_claims` (or as read back from JSON).
    parameters : list of dict
        Rows with ``name``, ``value``, ``unit``, ``source``.
    datasets : dict of str -> xarray.Dataset
        The study datasets (run counts, wall time, git commit).
    notes : dict
        ``differences`` (list of str, required), optional ``captions`` (dict figure id ->
        caption), ``date``, ``crack_metrics`` (a paragraph on the crack metrics, e.g.
        :func:`crack_metrics_note`, placed before the figures), ``sections`` (list of sections,
        each the Markdown lines of one, its heading first; placed after the figures).

    Returns
    -------
    Path
        ``out_md``.
    """
    out_md = Path(out_md)
    out_dir = out_md.parent
    commits = _commits(datasets)
    date = notes.get("date") or datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    lines = ["# Reproduction report: desiccation cracking with the DLSM", ""]
    lines += ["## How this report was made", ""]
    studies = ", ".join(f"{key} (study {ds.attrs.get('study', key)})" for key, ds in datasets.items())
    from dlsm.provenance import git_commit

    # The analysis reruns at every change to the code results depend on; a run is reused while
    # the code a simulation depends on is unchanged (dlsm.workflow.code_version).
    lines += [f"- analysis, figures and this report: git commit {git_commit()}",
              f"- simulations: git commit {', '.join(commits) if commits else 'unknown'} (the commits that made the "
              "first run of each study; paper/provenance.json counts every run's commit, and says clean only if each "
              "equals the report's in what a simulation depends on)", f"- date: {date}",
              f"- datasets: {studies or '(none)'}", ""]
    if notes.get("crack_metrics"):
        lines += [str(notes["crack_metrics"]), ""]
    lines += ["## Figures", ""]
    for fid, paths in figures.items():
        lines += _figure_section(fid, paths, out_dir, claims, notes.get("captions", {}))
    for section in notes.get("sections", []):  # each begins with its own heading
        lines += list(section) + [""]
    lines += ["## Parameters", ""]
    lines += markdown_table(["name", "value", "unit", "source"],
                    [[p["name"], p["value"], p.get("unit", ""), p.get("source", "")] for p in parameters]) + [""]
    lines += ["## Claims", ""]
    lines += ["Each row: the claim and its rule, the test with its null hypothesis, n (in the test's own unit), "
              "the effect with its 95 % CI and the p-value, then the numbers. A consistency check cannot fail "
              "unless the code is wrong; a claim not testable here says why.", ""]
    fresh = any(c.get("replication") for c in claims)
    lines += markdown_table(
        ["claim", "kind", "statement", "test (null)", "n", "effect: estimate [95 % CI]", "p", "measured", "holds",
         "figure", "rule registered"] + (["on fresh seeds"] if fresh else []),
        [[c["claim"], c.get("kind", "claim"), c["statement"], _test_text(c), c.get("n", c.get("n_runs", "")),
          c.get("effect_text", ""), c.get("p_text", ""), c["measured"], verdict_text(c),
          c.get("figure") or "(none)", c.get("registered", "")] + ([c.get("replication") or "(not replicated)"]
                                                                  if fresh else [])
         for c in claims]) + [""]
    if fresh:
        lines += ["'On fresh seeds': the same rule decided on the twin studies whose seeds are new (config "
                  "`replication:`), with its estimate; 'replicates' when the two verdicts agree."] + [""]
    lines += ["The rules that changed after their data, with their earlier form and verdicts, are listed in "
              "docs/claims.md ('Rules changed after their data')."] + [""]
    if "verdict_changes" in notes:
        lines += ["### Verdicts since the committed report", "",
                  "Against the paper/claims.csv committed at the commit this report was made from (the report "
                  "before this one):", ""] + list(notes["verdict_changes"]) + [""]
    lines += ["## Where this reproduction differs from the paper", ""]
    lines += [f"- {d}" for d in notes.get("differences", [])] + [""]
    lines += ["## Run statistics", ""] + _run_statistics(datasets) + [""]
    return write_text_atomic(out_md, "\n".join(lines))
