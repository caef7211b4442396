"""What a claim is: one object per claim (its statement with the rule, the settings of the
workflow config's ``claims:`` it reads, its decider), the inputs every decider draws from, and the
builder of a claim's row (the columns of claims.csv)."""
from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from dlsm.analysis.study.claims.data import effect_text, g

KINDS = ("claim", "consistency check", "not testable here")


@dataclass(frozen=True)
class Setting:
    """A setting of the workflow config's ``claims:``: its default, and what is allowed: a number
    in the open interval (lo, hi), or a metric name (``metric``), from ``choices`` when given."""

    default: object
    lo: float | None = None
    hi: float | None = None
    metric: bool = False
    choices: tuple | None = None
    integer: bool = False  # a whole number (a count)


#: The significance level every test of every claim uses.
ALPHA = {"alpha": Setting(0.05, 0.0, 1.0)}


@dataclass
class ClaimInputs:
    """Everything the claims are decided on; each decider reads what it needs (None: missing).

    free, bar, plate, sizes: study datasets of Fig 3 (the free bar), Fig 9 (the constrained bar
    swept in random_ratio), Fig 10 (the plate) and Fig 11 (the plate swept in spacing);
    free_runs: free-drying run files (C1; default the free dataset's run_path); all_datasets:
    further datasets checked for C7; controls: {"fig10": dataset, "fig11": dataset}, the plates'
    r = 0 control studies; convergence, convergence_tolerance: the convergence study (C8,
    dlsm.analysis.study.convergence); thickness_series: (thickness [m], study dataset, spacing [m],
    control dataset or None) of the plates of one thickness series (C9; a control joins C2);
    scene_controls: (scene name, study dataset, control dataset) of further crack scenes (C2);
    stages_table: paper/drying_stages.csv as a DataFrame (C10, C11); stages, stages_control: the
    stages study's dataset and the junction control study's (C12); t_nulls: {"plate": ...,
    "stages": ..., "stages_straight_pair": ...}, what the crack-network pipeline measures for
    stars of random branch directions on the Fig 10 plate's and the stages study's lattices, and
    for straight-pair stars on the latter (dlsm.analysis.study.pipeline_null.study_t_null; the T
    shares for C5 and C12, the aged stems' shares for C14's bounds; missing: the exact nulls).
    """

    free: object = None
    bar: object = None
    plate: object = None
    sizes: object = None
    free_runs: tuple = ()
    all_datasets: tuple = ()
    controls: dict = field(default_factory=dict)
    convergence: dict | None = None
    convergence_tolerance: float | None = None
    thickness_series: tuple = ()
    scene_controls: tuple = ()
    stages_table: object = None
    stages: object = None
    stages_control: object = None
    t_nulls: dict = field(default_factory=dict)


@dataclass(frozen=True)
class Claim:
    """One claim: ``id`` (C1 ...), the ``figure`` it belongs to ('' for none), its ``kind``
    (KINDS), the ``settings`` it reads (besides ALPHA), ``statement(settings)`` (the claim and its
    decision rule) and ``decide(rows, inputs)`` (its row, built with ``rows``). Pre-registration:
    ``registered`` is the date its rule was fixed and ``rule_sha`` the :func:`rule_hash` of that
    rule; a test fails when the rule changes without both being renewed and a CHANGELOG line."""

    id: str
    figure: str
    kind: str
    settings: dict
    statement: Callable[[dict], str]
    decide: Callable[["Rows", ClaimInputs], dict]
    registered: str = ""
    rule_sha: str = ""


def rule_hash(claim: Claim) -> str:
    """The fingerprint of a claim's rule: its statement (which states the metric, test, null and
    threshold) at the defaults of the settings it reads, and its kind; 12 hex digits."""
    defaults = {**{k: v.default for k, v in ALPHA.items()}, **{k: v.default for k, v in claim.settings.items()}}
    text = f"{claim.id}|{claim.kind}|{claim.statement(defaults)}"
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def deciding_part(parts: list[dict]) -> dict:
    """Of the parts of a compound rule (each a dict with ``verdict`` and the columns it would show:
    effect, estimate, ci, p), the one that decides the whole: the first that fails, else the first
    undecided, else (all hold) the one with the largest p; so that a row's effect and p are those
    of the test behind its verdict."""
    for want in (False, None):
        for part in parts:
            if part["verdict"] is want:
                return part
    return max(parts, key=lambda part: part["p"] if np.isfinite(part["p"]) else -1.0)


class Rows:
    """Builds the rows of one evaluation, for settings ``s`` (every setting filled in)."""

    def __init__(self, settings: dict, claims):
        self.s = settings
        self.claims = {c.id: c for c in claims}

    def row(self, claim: str, holds, measured: str, n_runs: int, *, kind: str | None = None, test: str = "",
            null: str = "", n=None, effect: str = "", estimate=np.nan, ci=(np.nan, np.nan), p=np.nan,
            statement: str | None = None, **numbers) -> dict:
        c = self.claims[claim]
        clean = {k: (v if isinstance(v, (int, np.integer)) else float(v)) for k, v in numbers.items()}
        return {"claim": claim, "kind": kind or c.kind, "statement": statement or c.statement(self.s),
                "figure": c.figure, "holds": None if holds is None else bool(holds), "test": test, "null": null,
                "n": int(n_runs if n is None else n), "effect": effect, "estimate": float(estimate),
                "ci_low": float(ci[0]), "ci_high": float(ci[1]), "p_value": float(p),
                "effect_text": effect_text(effect, estimate, ci), "p_text": g(p, 2) if np.isfinite(p) else "",
                "measured": measured, "n_runs": int(n_runs), "registered": c.registered, "replication": "", **clean}

    def no_data(self, claim: str, why: str, **kw) -> dict:
        return self.row(claim, None, f"no data: {why}", 0, **kw)
