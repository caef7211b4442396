"""What changed in the claims since the committed report: each claim whose verdict differs from
the ``paper/claims.csv`` of the commit the workflow runs at (git's HEAD), and why, as far as the
two tables tell: a rule registered anew (its date, test or null changed; the earlier form is in
docs/claims.md, "Later changes") or the same rule on other numbers (the runs or their
measurement changed), with the CHANGELOG entries added since the committed report that name the
claim. Without git or a committed table there is nothing to compare."""
from __future__ import annotations

import csv
import io
import json
import re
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


def changelog_since_report(root: Path, provenance_rel: str = "paper/provenance.json",
                           changelog_rel: str = "CHANGELOG.md") -> list[str] | None:
    """The CHANGELOG entries (its "- " items, each joined into one line) added between the commit
    the committed report was made at (``commit`` of ``provenance_rel`` at HEAD) and HEAD (an
    entry whose first line is new; a reworded old one counts as new); None when git, the record,
    that commit or the file is missing (nothing compared)."""
    def git(*args):
        return subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True, check=True).stdout
    try:
        made_at = json.loads(git("show", f"HEAD:{provenance_rel}"))["commit"]
        diff = git("diff", "-U0", made_at, "HEAD", "--", changelog_rel)
    except (OSError, subprocess.CalledProcessError, ValueError, KeyError):
        return None
    entries: list[str] = []
    open_entry = False  # the last added line began an entry, and its continuation follows
    for line in diff.splitlines():
        text = line[1:]
        if not line.startswith("+") or line.startswith("+++"):
            open_entry = False  # a hunk header or a removed line ends the entry
        elif text.startswith("- "):
            entries.append(text[2:].strip())
            open_entry = True
        elif text.startswith("  ") and open_entry:  # a continuation line of the entry above
            entries[-1] += " " + text.strip()
        else:
            open_entry = False
    return entries


def _entries_naming(claim: str, entries: list[str], limit: int = 300) -> list[str]:
    """Of each entry that names ``claim`` (as a word: C1 is not C10), its first sentence that does,
    cut to ``limit`` characters."""
    word = re.compile(rf"\b{re.escape(claim)}\b")
    quotes = []
    for entry in entries:
        sentence = next((s for s in re.split(r"(?<=[.;])\s+", entry) if word.search(s)), None)
        if sentence is not None:
            quotes.append(sentence if len(sentence) <= limit else sentence[:limit].rsplit(" ", 1)[0] + " ...")
    return quotes


def verdict_changes(previous: list[dict] | None, rows: list[dict], verdict,
                    changelog: list[str] | None = None) -> list[str]:
    """The report's lines on the verdicts that changed against ``previous`` (committed_claims);
    ``rows`` are this run's claim rows, ``verdict(row)`` their verdict words, ``changelog`` the
    entries added since the committed report (changelog_since_report), quoted where they name the
    claim."""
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
        named = _entries_naming(row["claim"], changelog or [])
        since = ("; CHANGELOG since the committed report: " + " / ".join(f'"{e}"' for e in named) if named else
                 "; no CHANGELOG entry since the committed report names this claim" if changelog is not None else
                 "; the CHANGELOG was not compared (no git history of the committed report)")
        out.append(f"- {row['claim']}: {old['holds']} -> {now}: {why}; now: {row.get('effect_text') or ''} "
                   f"(n = {row.get('n', '')}){since}.")
    return out or ["No verdict changed."]
