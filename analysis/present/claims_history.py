"""What changed in the claims since the committed report: each claim whose verdict differs from
the ``paper/claims.csv`` of the commit the workflow runs at (git's HEAD), and why, as far as the
two tables tell: a rule registered anew (its date, test or null changed; the earlier form is in
docs/claims.md, "Later changes") or the same rule on other numbers (the runs or their
measurement changed). Without git or a committed table there is nothing to compare."""
from __future__ import annotations

import csv
import io
import subprocess
from pathlib import Path

RULE_COLUMNS = ("registered", "test", "null", "kind")


def committed_claims(root: Path, rel: str = "paper/claims.csv") -> list[dict] | None:
    """The rows of ``rel`` as committed at HEAD of the repository at ``root``; None when git, the
    repository or the file is missing."""
    try:
        text = subprocess.run(["git", "-C", str(root), "show", f"HEAD:{rel}"], capture_output=True, text=True,
                              check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    return list(csv.DictReader(io.StringIO(text)))


def verdict_changes(previous: list[dict] | None, rows: list[dict], verdict) -> list[str]:
    """The report's lines on the verdicts that changed against ``previous`` (committed_claims);
    ``rows`` are this run's claim rows, ``verdict(row)`` their verdict words."""
    if previous is None:
        return ["No committed claims table to compare with (no git repository or no paper/claims.csv at HEAD)."]
    before = {r["claim"]: r for r in previous}
    out = []
    for row in rows:
        now, old = verdict(row), before.get(row["claim"])
        if old is None:
            out.append(f"- {row['claim']}: new, {now}.")
            continue
        if old["holds"] == now:
            continue
        changed = [c for c in RULE_COLUMNS if str(old.get(c, "")) != str(row.get(c, ""))]
        why = (f"its rule changed ({', '.join(changed)}; registered {row.get('registered', '')}, the earlier "
               "form in docs/claims.md, 'Later changes')" if changed else
               "the same rule on other numbers (the runs or their measurement changed)")
        out.append(f"- {row['claim']}: {old['holds']} -> {now}: {why}; now: {row.get('effect_text') or ''} "
                   f"(n = {row.get('n', '')}).")
    return out or ["No verdict changed."]
