"""The report's list of verdicts changed since the committed claims table."""
import subprocess

import json

from dlsm.analysis.present.claims_history import changelog_since_report, committed_claims, verdict_changes


def _row(claim, holds, registered="2026-12-24", test="t", null="n"):
    return {"claim": claim, "holds": holds, "registered": registered, "test": test, "null": null, "kind": "claim",
            "effect_text": "share: 0.5 [0.4, 0.6]", "n": 6}


def test_each_changed_verdict_is_listed_with_why():
    before = [_row("C1", "holds"), _row("C2", "does not hold"), _row("C3", "holds", registered="2026-12-17")]
    now = [_row("C1", "holds"), _row("C2", "undecided"), _row("C3", "undecided"), _row("C4", "holds")]
    lines = verdict_changes(before, now, lambda r: r["holds"])
    assert len(lines) == 3 and not any(line.startswith("- C1") for line in lines)
    assert lines[0].startswith("- C2: does not hold -> undecided: the same rule on other numbers")
    assert lines[1].startswith("- C3: holds -> undecided: its rule changed (registered;")
    assert lines[2] == "- C4: new, holds."
    assert verdict_changes(before[:1], now[:1], lambda r: r["holds"]) == ["No verdict changed."]
    assert verdict_changes(None, now, lambda r: r["holds"])[0].startswith("No committed claims table")


def test_the_committed_table_is_read_from_head(tmp_path):
    git = ["git", "-C", str(tmp_path), "-c", "user.name=t", "-c", "user.email=t@t"]
    subprocess.run(git[:3] + ["init", "-q"], check=True)
    (tmp_path / "paper").mkdir()
    (tmp_path / "paper" / "claims.csv").write_text("claim,holds\nC1,holds\n")
    subprocess.run(git + ["add", "."], check=True)
    subprocess.run(git + ["commit", "-qm", "x"], check=True)
    (tmp_path / "paper" / "claims.csv").write_text("claim,holds\nC1,does not hold\n")  # not committed
    assert committed_claims(tmp_path) == [{"claim": "C1", "holds": "holds"}]
    assert committed_claims(tmp_path, "paper/other.csv") is None
    assert committed_claims(tmp_path / "nowhere") is None


def test_a_changed_verdict_quotes_the_changelog_entries_that_name_it():
    before = [_row("C1", "holds"), _row("C10", "holds")]
    now = [_row("C1", "undecided"), _row("C10", "does not hold")]
    entries = ["C10's initial stage now starts at the body's mean water content.", "The walls' area is shared."]
    c1, c10 = verdict_changes(before, now, lambda r: r["holds"], entries)
    assert c1.endswith("no CHANGELOG entry since the committed report names this claim.")  # C1 is not C10
    assert "CHANGELOG since the committed report: \"C10's initial stage" in c10 and "walls" not in c10


def test_the_changelog_entries_are_those_added_since_the_committed_report(tmp_path):
    git = ["git", "-C", str(tmp_path), "-c", "user.name=t", "-c", "user.email=t@t"]
    subprocess.run(git[:3] + ["init", "-q"], check=True)
    (tmp_path / "CHANGELOG.md").write_text("# Changelog\n\n- C2 as it was.\n- C5 old,\n  first.\n")
    subprocess.run(git + ["add", "."], check=True)
    subprocess.run(git + ["commit", "-qm", "report made here"], check=True)
    made_at = subprocess.run(git + ["rev-parse", "HEAD"], capture_output=True, text=True, check=True).stdout.strip()
    assert changelog_since_report(tmp_path) is None  # no provenance committed yet: nothing compared
    (tmp_path / "paper").mkdir()
    (tmp_path / "paper" / "provenance.json").write_text(json.dumps({"commit": made_at}))
    (tmp_path / "CHANGELOG.md").write_text("# Changelog\n\n- C2 counts every spring,\n  the whole body.\n"
                                           "- C7 excludes the twins.\n- C2 as it was.\n- C5 old,\n  second.\n")
    subprocess.run(git + ["add", "."], check=True)
    subprocess.run(git + ["commit", "-qm", "later"], check=True)
    # the edited continuation of an old entry is neither an entry nor glued onto the new one above
    assert changelog_since_report(tmp_path) == ["C2 counts every spring, the whole body.", "C7 excludes the twins."]
