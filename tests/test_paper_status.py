"""make paper-status: the provenance make paper records, the commits since it that change what
results depend on, and what paper/ lacks against the code (claims and sections)."""
import json
import subprocess
from pathlib import Path

import pytest

from dlsm.workflow import paper_status as ps

ROOT = Path(__file__).resolve().parents[1]


def write_paper(tmp_path, commit, clean=True, claims=("C1",), sections=("A",)):
    paper = tmp_path / "paper"
    paper.mkdir()
    (paper / "provenance.json").write_text(json.dumps({"commit": commit, "clean": clean, "date": "d"}))
    (paper / "claims.csv").write_text("claim,kind\n" + "".join(f"{c},x\n" for c in claims))
    (paper / "report.md").write_text("".join(f"## {t}\n\ntext\n" for t in sections))
    return paper


def test_missing_provenance_is_stale(tmp_path):
    current, lines = ps.status(ROOT, tmp_path)
    assert not current and "provenance.json is missing" in lines[0]


def test_commits_since_the_provenance_are_listed_with_what_they_feed(tmp_path):
    # the commit that added the moisture field changed core/: every simulation is fed by it
    old = subprocess.run(["git", "log", "--format=%H", "-n", "1", "--", "core/src/moisture.cpp"], cwd=ROOT,
                         capture_output=True, text=True, check=True).stdout.strip()
    parent = subprocess.run(["git", "rev-parse", old + "^"], cwd=ROOT, capture_output=True, text=True,
                            check=True).stdout.strip()
    current, lines = ps.status(ROOT, write_paper(tmp_path, parent))
    assert not current
    entry = next(line for line in lines if line.startswith(f"changed since: {old[:7]}"))
    assert "every simulation" in entry


def test_paper_at_head_has_no_commits_since(tmp_path):
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True,
                          check=True).stdout.strip()
    _, lines = ps.status(ROOT, write_paper(tmp_path, head))
    assert not any(line.startswith("changed since") for line in lines)


def test_missing_claims_and_sections_are_named(tmp_path):
    paper = write_paper(tmp_path, "x", claims=("C1", "C2"), sections=("Alpha",))
    assert ps.missing_outputs(paper, ["C1", "C2"], ["Alpha"]) == []
    assert ps.missing_outputs(paper, ["C1", "C3"], ["Alpha", "Beta"]) == [
        "claims.csv has no row for C3", "report.md has no section 'Beta'"]


def test_code_defines_the_claims_and_sections_the_check_looks_for():
    claims, sections = ps.code_claims_and_sections(ROOT)
    assert "C1" in claims and "C13" in claims
    assert "Drying as a process: which ingredient breaks the avalanche" in sections


def test_a_record_is_not_clean_when_commits_during_the_run_changed_the_code(tmp_path):
    # a run started before the moisture field's commit and recorded after it: not one commit's paper/
    old = subprocess.run(["git", "log", "--format=%H", "-n", "1", "--", "core/src/moisture.cpp"], cwd=ROOT,
                         capture_output=True, text=True, check=True).stdout.strip()
    assert "core/src/moisture.cpp" in ps.changed_between(ROOT, old + "^", old)
    assert ps.changed_between(ROOT, old, old) == []
    (tmp_path / "paper").mkdir()
    prov = ps.record(ROOT, tmp_path / "paper", tmp_path / "results", 1.0, since=old + "^")
    assert prov["clean"] is False and json.loads((tmp_path / "paper" / "provenance.json").read_text()) == prov


# paper/ as committed: until a make paper records its provenance, paper/ is the reproduction of
# 2026-12-17 (C1-C9, no drying-process section) and this check is expected to fail; once a make
# paper writes paper/provenance.json the marker falls away and the check holds paper/ to the code.
@pytest.mark.xfail(not (ROOT / "paper" / ps.PROVENANCE).exists(), strict=True,
                   reason="paper/ predates make paper's provenance record (written 2026-12-17); regenerate it")
def test_the_committed_paper_has_every_claim_and_section_the_code_defines():
    assert ps.missing_outputs(ROOT / "paper", *ps.code_claims_and_sections(ROOT)) == []
