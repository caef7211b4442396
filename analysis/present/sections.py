"""The report's sections after its figures: one per study or numerical question, each written once.

A section is a Markdown file, ``results/sections/<name>.md``, written by the workflow rule that
computes its numbers: a study that also draws a figure writes its section beside the figure from
the same result (convergence, particle_size, boundary_conditions, orientation, speed_error,
simplifications); the others are written by the generic rule ``report_section`` from the datasets
of the studies their config block names (:data:`SECTIONS`). The report joins the sections the
workflow config's ``report_sections`` lists, in that order (docs/workflow.md, "Adding a sweep").

Adding a section is one config entry (its name in ``report_sections``, and its block naming the
studies it reads) and one function here, registered with :func:`generic_section` with its block's
JSON schema: the workflow config's check, its pruning to the active studies and the rule
report_section take all they need from the registration.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
import yaml

from dlsm.analysis.study.convergence import MODE_LABELS, no_crack
from dlsm.atomic import write_text_atomic

@dataclass(frozen=True)
class SectionInputs:
    """What a generic section reads: its config ``block`` (None when absent), the ``datasets``
    of the studies it names ({study: Dataset}; every study's for ``cost``), further input
    ``files``, the studies' ``scenes`` ({study: scene}) and the workflow config's ``claims``
    settings (a section that decides claims uses them, as the claims table does)."""

    block: object = None
    datasets: dict = field(default_factory=dict)
    files: tuple = ()
    scenes: dict = field(default_factory=dict)
    claims: dict = field(default_factory=dict)


#: A study's name inside a section block's JSON schema: the workflow checks that it names a defined
#: study, and drops it when that study is not among the active ones (dlsm.workflow.config).
STUDY = {"type": "string", "x-study": True}


@dataclass(frozen=True)
class Section:
    """One section of the report: its ``title``, the config ``block`` whose presence puts it in the
    report (its own name unless stated), and for a section the rule report_section writes, its
    function ``write`` (SectionInputs -> lines), the JSON ``schema`` of its block when the section
    owns the block, the workflow products it ``reads`` besides datasets (names of
    workflow/rules/common.smk's SECTION_PRODUCTS) and whose datasets it reads (``studies``: "block",
    the studies its block names; "all"; "none"). A section without ``write`` is written by its
    study's own rule beside its figure."""

    title: str
    block: str
    write: Callable[[SectionInputs], list[str]] | None = None
    schema: dict | None = None
    reads: tuple[str, ...] = ()
    studies: str = "block"


#: Every section, by name (the name config ``report_sections`` lists).
SECTIONS: dict[str, Section] = {name: Section(title, block) for name, title, block in (
    ("speed_error", "Speed against error: the defaults", "speed_error"),
    ("convergence", "Convergence: the coarsest spacing each statistic allows", "convergence"),
    ("particle_size", "Particle size: resolution or physics?", "particle_size"),
    ("boundary_conditions", "Boundary conditions the paper does not give", "boundary_conditions"),
    ("orientation", "Crack directions and the packing", "orientation"),
    ("simplifications", "Model only what a scene needs", "speed_error"),
)}


def generic_section(name: str, title: str, schema: dict | None = None, reads: tuple[str, ...] = (),
                    studies: str = "block", block: str | None = None):
    """Register a section the rule report_section writes (decorator); see :class:`Section`.
    Adding a section is this function, its name in config ``report_sections`` and its block."""
    if studies not in ("block", "all", "none"):
        raise ValueError(f"section {name}: studies = {studies!r} is invalid: allowed block, all or none")
    owner = next((n for n, s in SECTIONS.items() if s.schema is not None and s.block == (block or name)), None)
    if schema is not None and owner not in (None, name):
        raise ValueError(f"section {name}: its block {block or name!r} is owned by section {owner!r} already")

    def register(fn):
        SECTIONS[name] = Section(title, block or name, fn, schema, reads, studies)
        return fn
    return register


def owned_block_schemas() -> dict[str, dict]:
    """{config key: JSON schema} of the config blocks the sections own."""
    return {s.block: s.schema for s in SECTIONS.values() if s.schema is not None}


def write_section(path, name: str, lines: list[str]) -> Path:
    """A section file: its title as a level-2 heading, then its lines, atomically."""
    return write_text_atomic(path, "\n".join([f"## {SECTIONS[name].title}", "", *lines, ""]) + "\n")


def write_generic_section(path, name: str, inputs: SectionInputs) -> Path:
    """Write the section `name`, one the rule report_section writes (:data:`SECTIONS`)."""
    return write_section(path, name, SECTIONS[name].write(inputs))


def _files(inputs: SectionInputs, suffix: str) -> list[Path]:
    return [Path(p) for p in inputs.files if str(p).endswith(suffix)]


@generic_section("quasi_static", "Is the drying quasi-static?", reads=("speed_error_table",), schema={
    "type": "object", "additionalProperties": False, "required": ["study", "tolerance", "metrics"],
    "description": "the damping check at the slowest drying (a study swept in solver.damping_ratio)",
    "properties": {"study": STUDY, "tolerance": {"type": "number", "exclusiveMinimum": 0},
                   "metrics": {"type": "array", "items": {"type": "string"}, "minItems": 1},
                   "usable_max": {"type": "number", "exclusiveMinimum": 0}}})
def quasi_static(inputs: SectionInputs) -> list[str]:
    """How long tau must be and what the drying hold buys (from the speed-error table, when the
    workflow has one), and the damping's effect at the slowest drying (the block's study)."""
    from dlsm.analysis.present.numerics_report import quasi_static_section
    from dlsm.analysis.study.quasi_static import damping_dependence, damping_dependence_text

    lines = []
    for table in _files(inputs, ".csv"):
        lines += quasi_static_section(table)
    block = inputs.block or {}
    if block.get("study") in inputs.datasets:
        solver = inputs.scenes[block["study"]].get("solver", {})
        setting = (f"the slowest drying (study {block['study']}: tau = {solver.get('tau_periods', 'n/a')} T1, "
                   f"hold {solver.get('hold_periods', 'n/a')} T1)")
        ds = inputs.datasets[block["study"]]
        result = damping_dependence(ds, block["metrics"], block["tolerance"])
        lines += ["", damping_dependence_text(result, block["tolerance"], setting)]
        if block.get("usable_max") is not None:
            from dlsm import scene_schema
            from dlsm.analysis.study.quasi_static import usable_range, usable_range_text

            usable = damping_dependence(usable_range(ds, block["usable_max"]), block["metrics"], block["tolerance"])
            default = scene_schema.lookup("solver.damping_ratio").default
            lines += ["", usable_range_text(usable, block["tolerance"], block["usable_max"], default)]
    return lines


@generic_section("drying_process", "Drying as a process: which ingredient breaks the avalanche",
                 reads=("stage_tables", "claims_rows"), schema={
    "type": "object", "additionalProperties": False, "required": ["variants", "metrics", "goal"],
    "description": "each ingredient's study (labels paper, paper_r0, field, distribution, "
                   "distribution_white, both, both_softening, suction, full), the metrics it tabulates and the goal for the full model's avalanche share, "
                   "fixed before the runs",
    "properties": {"variants": {"type": "object", "minProperties": 1, "additionalProperties": STUDY},
                   "metrics": {"type": "array", "items": {"type": "string"}, "minItems": 1},
                   "goal": {"type": "number", "exclusiveMinimum": 0, "maximum": 1},
                   "thickness": {"type": "object", "additionalProperties": STUDY}}})
def drying_process(inputs: SectionInputs) -> list[str]:
    """The avalanche share and crack counts of each ingredient (drying_process_section)."""
    from dlsm.analysis.present.drying_process_section import drying_process_lines

    from dlsm.analysis.study.claims.c14_sequential_division import bounds_from_row

    tables = {p.stem: p for p in _files(inputs, ".csv")}  # results/stages/<study>.csv
    rows = [r for p in _files(inputs, ".json") for r in json.loads(p.read_text())]  # results/claims.json
    c14 = next((r for r in rows if r.get("claim") == "C14"), None)
    return drying_process_lines(inputs.block, inputs.datasets, inputs.scenes, tables, inputs.claims,
                                bounds_from_row(c14))


@generic_section("cost", "Cost against the number of particles", studies="all", block="speed_error")
def cost(inputs: SectionInputs) -> list[str]:
    """The cost exponent of every study swept in size (numerics_report.cost_section)."""
    from dlsm.analysis.present.numerics_report import cost_section

    return cost_section(inputs.datasets)


@generic_section("air_entry_margin", "Air-entry margin of each crack scene (C2)", studies="none",
                 reads=("air_entry_records", "calibration"), schema={
    "type": "array", "items": STUDY,
    "description": "studies whose r = 0 sweep points get the air-entry margin (claim C2's diagnostic)"})
def air_entry_margin(inputs: SectionInputs) -> list[str]:
    """The air-entry margin of each crack scene at r = 0 (the JSON records of
    dlsm.workflow.steps.air_entry_case), after the calibrated margin (the calibration file)."""
    from dlsm.soil_calibration import calibrate_soil

    records = [json.loads(p.read_text()) for p in _files(inputs, ".json")]
    nominal = None
    for cal in _files(inputs, ".yaml"):
        nominal = calibrate_soil(yaml.safe_load(cal.read_text())["_anchors"])["_air_entry"]
    return air_entry_lines(records, nominal)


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


def convergence_lines(result: dict, tolerance: float) -> list[str]:
    """Per scene and law of the convergence study, the coarsest spacing whose mean of each metric
    (and every finer one's) is within the tolerance of the finest spacing's (figure convergence;
    paper/convergence.csv has the intervals)."""
    lines = [f"The coarsest particle spacing whose seed mean is within {100 * tolerance:g} % of the finest "
             "spacing's (with every finer spacing), per scene, law and statistic; 'none' where even the second "
             "finest is outside, 'n/a' where the finest has nothing to compare with. A statistic that allows a "
             "coarser spacing can be studied at it for less cost; the workflow's crack studies keep the paper's "
             "spacings (d = 2 mm) in paper mode.", ""]
    rows = []
    for scene, laws in result.items():
        for law, per in laws.items():
            if no_crack(per):
                runs = int(np.sum(next(iter(per.values()))["n"]))
                rows.append(f"- {scene}, {MODE_LABELS[law]}: no crack at any spacing ({runs} runs)")
                continue
            cells = []
            for metric, r in per.items():
                d = r["coarsest_within"]
                finest = r["spacing"][0] if len(r["spacing"]) else float("nan")
                if not math.isfinite(r["change_finest"]):  # nothing at the finest spacing (e.g. no energy)
                    cells.append(f"{metric}: n/a")
                    continue
                cells.append(f"{metric}: " + ("none" if not math.isfinite(d) or d <= finest
                                              else f"{d * 1e3:g} mm"))
            rows.append(f"- {scene}, {MODE_LABELS[law]}: " + "; ".join(cells))
    return lines + rows


def speed_error_lines(table, crack: dict, curve: dict, paper: dict) -> list[str]:
    """The defaults against the speed-error front: the crack studies' numerical settings
    (``crack``: {knob: default}) and the drying curve's (``curve``), and what each default costs."""
    from dlsm.analysis.present.numerics_report import defaults_section, speed_error_caption
    from dlsm.analysis.study.speed_error import PURPOSES

    return ([speed_error_caption(table, crack), ""]
            + defaults_section(table, crack, PURPOSES["crack"],
                               f"Crack studies ({paper['fig09']}, {paper['fig10']}, {paper['fig11']} and the extra "
                               "sweeps share these numerical settings). ")
            + [""] + defaults_section(table, curve, PURPOSES["drying curve"],
                                      f"Drying curve ({paper['fig03']}: Figs 3 and 8; only tau is measured "
                                      "with plain drying, the other knob studies use the crack studies' "
                                      "scheme). ", knobs=("solver.tau_periods",)))


def simplifications_lines(table) -> list[str]:
    from dlsm.analysis.present.numerics_report import simplifications_section

    return ["Cost saved and error paid by each simplification the workflow uses (wall times in s on one "
            "thread; differences in m for displacements, relative for float32 frames; for the plan view, "
            "means over the runs of the fig10 and fig11 studies at the same spacing, which also differ in "
            "jitter and nu as the scenes say).", ""] + simplifications_section(table)
