"""The claims table: verdict words and claims.csv."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from dlsm.atomic import write_csv_atomic

CSV_COLUMNS = ("claim", "kind", "holds", "figure", "test", "null", "n", "effect", "estimate", "ci_low", "ci_high",
               "p_value", "measured", "registered", "replication")


def holds_text(holds, kind: str = "claim", undecided: bool = False) -> str:
    """'holds', 'does not hold', 'undecided' (data, but a test that cannot tell), 'no data', or
    'not testable here' for such a claim."""
    if kind == "not testable here":
        return kind
    if holds is None:
        return "undecided" if undecided else "no data"
    return "holds" if holds else "does not hold"


def verdict_text(row: dict) -> str:
    """holds_text of a claim row."""
    return holds_text(row["holds"], row.get("kind", "claim"), bool(row.get("undecided")))


def replication_text(row: dict, fresh: dict | None) -> str:
    """The verdict of a claim decided again on fresh seeds, and whether it replicates the first:
    'replicates: holds (estimate 0.81, n = 10)', 'does not replicate: ...', 'undecided on both:
    ...', or '' without one (no twin, or a claim not testable here: nothing to replicate)."""
    if not fresh or str(fresh.get("measured", "")).startswith("no data") or row.get("kind") == "not testable here":
        return ""  # its studies have no twin on fresh seeds, or there is no verdict to replicate
    if row.get("holds") is None and str(row.get("measured", "")).startswith("no data"):
        return ""  # nothing decided on the first seeds to replicate
    if fresh.get("holds") is None and row.get("holds") is None:
        same = "undecided on both"
    elif row.get("holds") is None:
        same = "first undecided"
    else:
        same = "replicates" if fresh.get("holds") == row.get("holds") else "does not replicate"
    est = fresh.get("estimate")
    est_text = f"estimate {est:.3g}, " if isinstance(est, (int, float)) and np.isfinite(est) else ""
    return f"{same}: {verdict_text(fresh)} ({est_text}n = {fresh.get('n', fresh.get('n_runs', ''))})"


def with_replication(rows: list[dict], fresh_rows: list[dict]) -> list[dict]:
    """Each row with its ``replication`` text and its ``fresh_seeds`` row (by claim id)."""
    fresh = {r["claim"]: r for r in fresh_rows}
    return [{**r, "replication": replication_text(r, fresh.get(r["claim"])), "fresh_seeds": fresh.get(r["claim"])}
            for r in rows]


def write_claims_csv(rows: list[dict], path) -> Path:
    """The claims table (:data:`CSV_COLUMNS`, one row per claim) as CSV, atomically."""
    def cell(row, key):
        if key == "holds":
            return verdict_text(row)
        v = row.get(key, "")
        if isinstance(v, float):
            return "" if not np.isfinite(v) else f"{v:.4g}"
        return v

    return write_csv_atomic(path, CSV_COLUMNS, [[cell(row, k) for k in CSV_COLUMNS] for row in rows])
