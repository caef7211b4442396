"""The claims, one object per claim in a registry (DESIGN.md section 7).

The paper's claims C1-C7, the model's own C8 (mesh objectivity), and C9-C13 against drying
experiments beyond the paper (config/experiments/published_trends.csv). Each claim is one module
``cNN_<name>.py`` here, holding one :class:`Claim` (``CLAIM``): its statement with the decision
rule, the settings of the workflow config's ``claims:`` it reads (with defaults and ranges), and
its decider. The registry below finds every such module, in the order of its number: adding a
claim is adding one file.

Every claim gives one row (:class:`Rows`): ``claim`` (id), ``kind`` ("claim"; "consistency check"
for a check the model passes by construction; "not testable here" with the reason),
``statement``, ``figure``, ``holds`` (True / False, None when undecided or not testable), ``test``
and ``null``, ``n`` (the sample the test used, in its own unit), ``effect``, ``estimate`` with
``ci_low`` / ``ci_high`` (95 %), ``p_value``, ``measured`` (the numbers as one readable line),
``n_runs`` and the numbers the decision used.

The rules' metrics and thresholds are :data:`DEFAULTS`, overridden by the workflow config's
``claims:``, fixed before the data were seen (their history: docs/claims.md and CHANGELOG.md).
Crack counts, lengths and densities are the crack network's (``net_*``); the broken springs
(``graph_n_broken_bonds``) are damage and decide only C1, C2 and which runs ran. Sweeps that reuse
the seeds at every level are tested per seed, never as if every run were independent.
"""
from __future__ import annotations

import importlib
import pkgutil
import re

from dlsm.analysis.study.claims.claim import ALPHA, KINDS, Claim, ClaimInputs, Rows, Setting
from dlsm.analysis.study.claims.c05_plate_corners import corner_area_share
from dlsm.analysis.study.claims.table import CSV_COLUMNS, holds_text, verdict_text, write_claims_csv
from dlsm.errors import SceneError, suggestion

#: Every claim, in the order of its number (the modules cNN_*.py of this package).
CLAIMS: tuple[Claim, ...] = tuple(
    importlib.import_module(f"{__name__}.{m.name}").CLAIM
    for m in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name) if re.fullmatch(r"c\d\d_\w+", m.name))

#: Every setting a rule reads: {name: Setting}.
SETTINGS: dict[str, Setting] = {**ALPHA, **{k: v for c in CLAIMS for k, v in c.settings.items()}}
#: The rules' metrics and thresholds (the workflow config's ``claims:`` overrides them).
DEFAULTS = {k: v.default for k, v in SETTINGS.items()}


def check_claim_settings(settings: dict) -> dict:
    """The claim settings with the defaults filled in; unknown keys and values out of range are
    refused (SceneError naming the key, its value and what is allowed)."""
    for key in settings:
        if key not in SETTINGS:
            raise SceneError(f"workflow config claims: unknown key {key!r}{suggestion(key, SETTINGS)}; "
                             f"known: {', '.join(SETTINGS)}")
    out = {**DEFAULTS, **settings}
    for key, value in out.items():
        spec = SETTINGS[key]
        if spec.metric:
            if not isinstance(value, str) or not value:
                raise SceneError(f"workflow config claims: {key} = {value!r} is invalid: allowed a metric name")
            if spec.choices is not None and value not in spec.choices:
                raise SceneError(f"workflow config claims: {key} = {value!r} is invalid: allowed one of "
                                 f"{', '.join(spec.choices)}")
            continue
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not spec.lo < value < spec.hi:
            raise SceneError(f"workflow config claims: {key} = {value!r} is out of range: allowed {spec.lo:g} < "
                             f"{key} < {spec.hi:g}")
        if spec.integer and value != int(value):
            raise SceneError(f"workflow config claims: {key} = {value!r} is invalid: allowed a whole number")
    return out


def evaluate(inputs: ClaimInputs, settings: dict | None = None, claims=CLAIMS) -> list[dict]:
    """Every claim's row, decided on ``inputs`` with ``settings`` (overrides of DEFAULTS)."""
    rows = Rows(check_claim_settings(settings or {}), CLAIMS)
    return [c.decide(rows, inputs) for c in claims]


def evaluate_claims(free=None, bar=None, plate=None, sizes=None, *, settings: dict | None = None,
                    **inputs) -> list[dict]:
    """Every claim's row: the four paper datasets (Figs 3, 9, 10, 11) and any further
    :class:`ClaimInputs` field by name; a claim without its data says 'no data'."""
    if "controls" in inputs:
        inputs["controls"] = {k: v for k, v in (inputs["controls"] or {}).items() if v is not None}
    for key in ("free_runs", "all_datasets", "thickness_series", "scene_controls"):
        if key in inputs:
            inputs[key] = tuple(inputs[key])
    return evaluate(ClaimInputs(free=free, bar=bar, plate=plate, sizes=sizes, **inputs), settings)


__all__ = ["CLAIMS", "CSV_COLUMNS", "DEFAULTS", "KINDS", "SETTINGS", "Claim", "ClaimInputs", "Rows", "Setting",
           "check_claim_settings", "corner_area_share", "evaluate", "evaluate_claims", "holds_text", "verdict_text",
           "write_claims_csv"]
