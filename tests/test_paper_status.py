"""make paper-status: the provenance make paper records, the commits since it that change what
results depend on, and what paper/ lacks against the code (claims and sections)."""
import json
import subprocess
from pathlib import Path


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


# paper/ as committed holds a row for every claim and a section for every study the code defines.
def test_the_committed_paper_has_every_claim_and_section_the_code_defines():
    assert ps.missing_outputs(ROOT / "paper", *ps.code_claims_and_sections(ROOT)) == []


def _run_file(path, commit, wall=2.0):
    import xarray as xr

    path.parent.mkdir(parents=True, exist_ok=True)
    xr.Dataset(attrs={"git_commit": commit, "wall_time_s": wall}).to_netcdf(path)


def test_runs_made_by_other_code_make_the_record_not_clean(tmp_path):
    """Snakemake reuses a run file whatever code made it: a run of a commit whose result paths
    differ from HEAD's, or of a dirty tree, makes the record not clean, and names it."""
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True,
                          check=True).stdout.strip()
    old = subprocess.run(["git", "log", "--format=%H", "-n", "1", "--", "core/src/moisture.cpp"], cwd=ROOT,
                         capture_output=True, text=True, check=True).stdout.strip()
    results = tmp_path / "results"
    _run_file(results / "runs" / "bar" / "a.nc", head)
    _run_file(results / "runs" / "bar" / "b.nc", head, wall=3.0)
    seconds, commits = ps.run_records(results)
    assert seconds == {"bar": 5.0} and commits == {head: 2}
    assert ps.foreign_runs(ROOT, commits, head) == []
    _run_file(results / "runs" / "plate" / "c.nc", old + "^")
    _run_file(results / "runs" / "plate" / "d.nc", head + "-dirty")
    _, commits = ps.run_records(results)
    assert ps.foreign_runs(ROOT, commits, head) == sorted([old + "^", head + "-dirty"])
    (tmp_path / "paper").mkdir()
    prov = ps.record(ROOT, tmp_path / "paper", results, 1.0, since=head)
    assert prov["clean"] is False and prov["run_commits"][head] == 2
    current, lines = ps.status(ROOT, tmp_path / "paper")
    assert not current and any("runs made by other code" in line for line in lines)


def test_a_dirty_start_is_recorded_as_not_clean(tmp_path):
    (tmp_path / "paper").mkdir()
    assert ps.record(ROOT, tmp_path / "paper", tmp_path / "results", 1.0, dirty_start=True)["clean"] is False


def test_the_provenance_tools_are_not_what_results_depend_on():
    # a change to the status or profile tool alone does not make paper/ stale
    assert "bindings/dlsm/workflow/paper_status.py" in ps.NOT_RESULTS
    commit = subprocess.run(["git", "log", "--format=%H", "-n", "1", "--", "bindings/dlsm/workflow/profile.py"],
                            cwd=ROOT, capture_output=True, text=True, check=True).stdout.strip()
    touched = subprocess.run(["git", "diff-tree", "--no-commit-id", "--name-only", "-r", commit], cwd=ROOT,
                             capture_output=True, text=True, check=True).stdout.split()
    assert set(ps.changed_between(ROOT, commit + "^", commit)) == {
        p for p in touched if p.split("/")[0] in ps.RESULT_PATHS and p not in ps.NOT_RESULTS}


def _commit_touching(path):
    return subprocess.run(["git", "log", "--format=%H", "-n", "1", "--", path], cwd=ROOT, capture_output=True,
                          text=True, check=True).stdout.strip()


def test_runs_are_reused_across_changes_a_simulation_does_not_depend_on(tmp_path):
    """A commit that changed the analysis only (C7's scope, 7a50427) leaves its parent's runs
    reusable; one that changed the engine (the moisture field) does not; nor does a dirty tree."""
    analysis_only = "7a50427"
    assert ps.run_commit_reusable(ROOT, analysis_only + "^", analysis_only)
    engine = _commit_touching("core/src/moisture.cpp")
    assert not ps.run_commit_reusable(ROOT, engine + "^", engine)
    assert not ps.run_commit_reusable(ROOT, analysis_only + "-dirty", analysis_only)
    assert not ps.run_commit_reusable(ROOT, "unknown", analysis_only)
    assert not ps.run_commit_reusable(ROOT, "0" * 40, analysis_only)  # not in this history


def test_make_paper_removes_only_the_runs_head_would_not_make(tmp_path):
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True,
                          check=True).stdout.strip()
    engine = _commit_touching("core/src/moisture.cpp")
    results = tmp_path / "results"
    keep = results / "runs" / "bar" / "a.nc"
    _run_file(keep, head)
    stale = [results / "runs" / "bar" / "b.nc", results / "runs" / "plate" / "c.nc"]
    _run_file(stale[0], engine + "^")
    _run_file(stale[1], head + "-dirty")
    lock = tmp_path / ".snakemake" / "dlsm-run.flock"
    assert sorted(ps.remove_stale_runs(ROOT, results, lock)) == sorted(stale)
    assert keep.exists() and not any(p.exists() for p in stale)


def test_a_calibration_head_would_not_write_takes_every_run_with_it(tmp_path):
    import yaml

    from dlsm.workflow.steps import write_calibration

    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True,
                          check=True).stdout.strip()
    results, lock = tmp_path / "results", tmp_path / "lock"
    _run_file(results / "runs" / "bar" / "a.nc", head)
    anchors = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["calibration"]
    write_calibration(anchors, results / "calibration.yaml")  # HEAD's: kept, and the run with it
    assert ps.calibration_is_heads(ROOT, results) and ps.remove_stale_runs(ROOT, results, lock) == []
    text = (results / "calibration.yaml").read_text()
    (results / "calibration.yaml").write_text(text.replace("tensile_strength: 3700.0", "tensile_strength: 3600.0"))
    assert not ps.calibration_is_heads(ROOT, results)
    assert ps.remove_stale_runs(ROOT, results, lock) == [results / "calibration.yaml", results / "runs" / "bar" / "a.nc"]


def test_nothing_is_removed_while_a_workflow_run_holds_the_lock(tmp_path):
    import fcntl

    import pytest

    results, lock = tmp_path / "results", tmp_path / "lock"
    _run_file(results / "runs" / "bar" / "a.nc", "unknown")
    with open(lock, "w") as held:
        fcntl.flock(held, fcntl.LOCK_EX)
        with pytest.raises(SystemExit, match="holds"):
            ps.remove_stale_runs(ROOT, results, lock)
    assert (results / "runs" / "bar" / "a.nc").exists()


def test_what_a_change_feeds():
    assert ps.feeds("core/src/moisture.cpp") == ps.feeds("config/scenes/plate_2d.yaml") == ps.FEEDS[0]
    assert ps.feeds("bindings/dlsm/simulation.py") == ps.FEEDS[0]
    assert ps.feeds("config/config.yaml") == ps.FEEDS[1]
    assert ps.feeds("analysis/study/claims/c07_spring_after_water.py") == ps.FEEDS[3]
    assert ps.feeds("bindings/dlsm/workflow/study.py") == ps.feeds("workflow/rules/common.smk") == ps.FEEDS[1]
    assert ps.feeds("workflow/rules/report.smk") == ps.feeds("analysis/present/report.py") == ps.FEEDS[3]
    assert ps.feeds("analysis/measure/crack_network.py") == ps.feeds("workflow/scripts/analyze_study.py") == ps.FEEDS[2]
    assert ps.feeds("analysis/study/statistics.py") == ps.FEEDS[3]  # the claims' statistics: runs kept
    # what no simulation runs: the demo scene (no study uses it), the simplifications study's
    # module (its rule is after the simulations)
    assert ps.feeds("config/scenes/demo.yaml") != ps.FEEDS[0]
    assert ps.feeds("bindings/dlsm/studies/simplifications.py") == ps.FEEDS[3]


def test_run_progress_counts_the_planned_runs_head_reuses(tmp_path):
    """Of the planned runs, those on disk made by HEAD's simulation code count, with their wall
    time; a run of a dirty tree or one the config does not plan does not."""
    head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True,
                          check=True).stdout.strip()
    results = tmp_path / "results"
    _run_file(results / "runs" / "bar" / "a.nc", head, wall=2.0)
    _run_file(results / "runs" / "bar" / "b.nc", head + "-dirty", wall=3.0)
    _run_file(results / "runs" / "bar" / "unplanned.nc", head, wall=5.0)
    planned = {"bar": ["a.nc", "b.nc", "c.nc"], "plate": ["d.nc"]}
    assert ps.run_progress(ROOT, results, planned) == {"done": 1, "planned": 4, "seconds": 2.0}
    # the rest at the committed seconds per planned run: bar 30 s over 3 runs, 2 missing; plate unknown
    assert ps.run_progress(ROOT, results, planned, {"bar": 30.0}) == {
        "done": 1, "planned": 4, "seconds": 2.0, "left": 20.0, "left_unknown": 1}
    # the config's plan: every study with its twins, as many runs as the workflow's simulate jobs
    plan = ps.planned_runs(ROOT)
    assert "bar" in plan and "bar_fresh" in plan and all(f.endswith(".nc") for f in plan["bar"])


def test_make_paper_refuses_a_tree_whose_runs_would_be_stamped_dirty(tmp_path, monkeypatch, capsys):
    """An uncommitted edit outside what the results depend on (here the README) does not make the
    results' code differ, but every run made from that tree is stamped -dirty and never reused:
    make paper's gate refuses it too; a committed tree passes."""
    repo = tmp_path / "repo"
    repo.mkdir()
    git = lambda *a: subprocess.run(["git", *a], cwd=repo, check=True, capture_output=True)  # noqa: E731
    git("init", "-q")
    (repo / "core").mkdir()
    (repo / "core" / "a.cpp").write_text("int a;\n")
    (repo / "README.md").write_text("x\n")
    git("add", ".")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "c")
    monkeypatch.chdir(repo)
    assert ps.main(["--check-clean"]) == 0
    (repo / "README.md").write_text("y\n")
    assert ps.main(["--check-clean"]) == 1
    assert "tracked files outside paper/" in capsys.readouterr().err
