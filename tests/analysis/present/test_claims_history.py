"""The report's list of verdicts changed since the committed claims table."""
import subprocess

from dlsm.analysis.present.claims_history import committed_claims, verdict_changes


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
