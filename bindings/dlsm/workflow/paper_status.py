"""Whether ``paper/`` is the code's: the provenance ``make paper`` records, and what changed since.

``record`` writes ``paper/provenance.json`` after a ``make paper``: the commit, whether the tree
was clean in what results depend on (:data:`RESULT_PATHS`), the config's hash, the engine build,
date, machine, wall time and each study's simulation seconds. ``status`` (``make paper-status``)
reads it back and lists the commits since that changed what the results depend on, with the
outputs each feeds (:func:`feeds`).

    python -m dlsm.workflow.paper_status            # is paper/ current?
    python -m dlsm.workflow.paper_status --record --wall-seconds 3456
"""
from __future__ import annotations

import argparse
import datetime
import hashlib
import json
import os
import platform
import subprocess
import sys
from pathlib import Path

from .code_version import (MEASURE_PATHS, NOT_MEASURE, NOT_RESULTS, NOT_SIMULATION, RESULT_PATHS, SIMULATION_PATHS,
                           pathspec)

_PATHSPEC = pathspec(RESULT_PATHS, NOT_RESULTS)
_SIMULATION_PATHSPEC = pathspec(SIMULATION_PATHS, NOT_SIMULATION)
#: The modules that turn the config into runs and their settings (a change reaches a run through
#: the simulate rule's params, so it reruns the runs whose settings it changes).
PLANNING = ("bindings/dlsm/workflow/config.py", "bindings/dlsm/workflow/cases.py",
            "bindings/dlsm/workflow/study.py", "workflow/Snakefile", "workflow/rules/common.smk")
#: What a change feeds: under SIMULATION_PATHS (less NOT_SIMULATION) every simulation; in the
#: config or the modules that turn it into runs (PLANNING), the runs whose settings change; under
#: the rest of MEASURE_PATHS, every run's measurement; elsewhere the claims, report and figures
#: only (code_version: RESULTS_CODE and MEASURE_CODE).
FEEDS = ("every simulation and everything after it",
         "the runs whose settings change, their measurement, and the claims, report and figures",
         "every run's measurement (metrics, datasets, stage tables) and everything after it (no simulation reruns)",
         "the claims, report and figures (runs and their measurement kept)")
PROVENANCE = "provenance.json"


def _git(*args: str, cwd: Path) -> str:
    return subprocess.run(["git", *args], cwd=cwd, capture_output=True, text=True, check=True).stdout.strip()


def tree_state(root: Path) -> tuple[str, bool]:
    """(HEAD commit, clean): clean when no tracked file under RESULT_PATHS differs from HEAD."""
    head = _git("rev-parse", "HEAD", cwd=root)
    dirty = _git("status", "--porcelain", "--untracked-files=no", "--", *_PATHSPEC, cwd=root)
    return head, not dirty


def config_hash(root: Path) -> str:
    h = hashlib.sha256()
    for rel in ("config/config.yaml", "config/schemas/config.schema.yaml"):
        h.update((root / rel).read_bytes())
    return h.hexdigest()[:16]


def _run_attrs(run: Path) -> dict:
    """A run file's attributes only (its arrays are not read)."""
    import xarray as xr

    with xr.open_dataset(run) as ds:
        return dict(ds.attrs)


def run_records(results: Path) -> tuple[dict, dict]:
    """From every run file under results/runs: each study's summed simulation wall time [s]
    (wall_time_s) and how many runs each code version made ({git_commit: runs})."""
    seconds, commits = {}, {}
    for study in sorted(p for p in (results / "runs").glob("*") if p.is_dir()):
        total = 0.0
        for run in study.glob("*.nc"):
            attrs = _run_attrs(run)
            total += float(attrs.get("wall_time_s", 0.0))
            commit = str(attrs.get("git_commit", "unknown"))
            commits[commit] = commits.get(commit, 0) + 1
        seconds[study.name] = round(total, 1)
    return seconds, commits


def run_commit_reusable(root: Path, commit: str, head: str) -> bool:
    """Whether a run file made by ``commit`` is what HEAD would make: a commit of this history,
    without uncommitted changes, equal to HEAD in what a simulation depends on
    (code_version.SIMULATION_PATHS; the analysis reruns whenever any result path changes)."""
    if commit.endswith("-dirty") or commit == "unknown":
        return False
    try:
        return not changed_between(root, commit, head, _SIMULATION_PATHSPEC)
    except subprocess.CalledProcessError:  # not a commit of this history
        return False


def foreign_runs(root: Path, commits: dict, head: str) -> list[str]:
    """The run files' code versions that HEAD would not reuse (:func:`run_commit_reusable`):
    Snakemake reuses an existing run whatever code made it, so the record must check."""
    return [c for c in sorted(commits) if not run_commit_reusable(root, c, head)]


def calibration_is_heads(root: Path, results: Path) -> bool:
    """Whether results/calibration.yaml is what HEAD's calibrate step would write from the
    project's config (compared as text: the file records no commit, and every run is built on it)."""
    import tempfile

    import yaml

    from .steps import write_calibration

    path = results / "calibration.yaml"
    if not path.exists():
        return True  # the workflow writes it
    anchors = yaml.safe_load((root / "config" / "config.yaml").read_text())["calibration"]
    with tempfile.TemporaryDirectory() as tmp:  # the calibrate step itself, into a scratch file
        expected = Path(tmp) / "calibration.yaml"
        write_calibration(anchors, expected)
        return path.read_text() == expected.read_text()


def remove_stale_runs(root: Path, results: Path, lock_file: Path = Path(".snakemake/dlsm-run.flock")) -> list[Path]:
    """Remove the run files under results/runs that HEAD would not reuse, so the workflow makes
    them again; if results/calibration.yaml is not HEAD's, remove it and every run (all were
    built on it). ``make paper`` calls this first, holding the lock that workflow/run_resumable.sh
    takes (``lock_file``, relative to the workflow's directory), so it never removes the files of a
    run in progress. Returns the removed files."""
    import fcntl

    lock_file.parent.mkdir(parents=True, exist_ok=True)
    with open(lock_file, "a") as lock:
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise SystemExit(f"make paper: another workflow run holds {lock_file}; nothing removed, wait for it "
                             "to finish") from None
        head = _git("rev-parse", "HEAD", cwd=root)
        runs = sorted((results / "runs").glob("*/*.nc"))
        removed = []
        if not calibration_is_heads(root, results):
            (results / "calibration.yaml").unlink()
            removed.append(results / "calibration.yaml")
            stale = runs
        else:
            verdict, stale = {}, []
            for run in runs:
                commit = str(_run_attrs(run).get("git_commit", "unknown"))
                if commit not in verdict:
                    verdict[commit] = run_commit_reusable(root, commit, head)
                if not verdict[commit]:
                    stale.append(run)
        for run in stale:
            run.unlink()
        return removed + stale


def changed_between(root: Path, since: str, head: str, spec=_PATHSPEC) -> list[str]:
    """The files under ``spec`` (default: RESULT_PATHS less NOT_RESULTS) that differ between two commits."""
    return _git("diff", "--name-only", since, head, "--", *spec, cwd=root).split()


def record(root: Path, paper: Path, results: Path, wall_seconds: float | None, since: str | None = None,
           dirty_start: bool = False) -> dict:
    """Write paper/provenance.json (atomically) and return it. ``since``: the commit the run
    started at; ``dirty_start``: the tree had uncommitted changes then. The record is clean only
    if the tree was clean at both ends, nothing results depend on changed since ``since``, and
    every run file was made by code equal to HEAD's in what a simulation depends on."""
    from dlsm import _core
    from dlsm.atomic import write_text_atomic

    head, clean = tree_state(root)
    if since is not None and changed_between(root, since, head):
        clean = False  # commits during the run changed what its results depend on
    seconds, commits = run_records(results)
    foreign = foreign_runs(root, commits, head)
    clean = clean and not dirty_start and not foreign
    prov = {
        "commit": head, "clean": clean, "config_hash": config_hash(root),
        "engine_build": str(_core.build_target),
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "machine": f"{platform.node()} ({platform.machine()}, {os.cpu_count()} cores)",
        "wall_seconds": wall_seconds,
        "simulation_seconds": seconds,
        "run_commits": commits,  # {git commit of the code that made the runs: runs}
        "foreign_run_commits": foreign,
    }
    write_text_atomic(paper / PROVENANCE, json.dumps(prov, indent=1, sort_keys=True) + "\n")
    return prov


def feeds(path: str) -> str:
    def under(paths):
        return any(path == p or path.startswith(p.rstrip("/") + "/") for p in paths)

    if under(SIMULATION_PATHS) and not under(NOT_SIMULATION):
        return FEEDS[0]
    if under(("config", *PLANNING)):
        return FEEDS[1]
    return FEEDS[2] if under(MEASURE_PATHS) and not under(NOT_MEASURE) else FEEDS[3]


def status(root: Path, paper: Path) -> tuple[bool, list[str]]:
    """(current, lines): current when paper/ was made at HEAD from a clean tree, and the tree is
    clean now in what the results depend on; else the lines say why."""
    f = paper / PROVENANCE
    if not f.exists():
        return False, [f"stale: {f} is missing (paper/ was written before provenance was recorded, or by "
                       "hand); run make paper"]
    prov = json.loads(f.read_text())
    head, clean = tree_state(root)
    lines = []
    if not prov.get("clean", False):
        foreign = ", ".join(c[:16] for c in prov.get("foreign_run_commits") or [])
        lines.append(f"paper/ is not one clean make paper of {prov['commit'][:10]}: uncommitted changes, commits "
                     "during the run, or runs made by other code" + (f" ({foreign})" if foreign else ""))
    try:
        log = _git("log", "--format=%h %s", f"{prov['commit']}..HEAD", "--", *_PATHSPEC, cwd=root)
    except subprocess.CalledProcessError:
        return False, [f"stale: commit {prov['commit'][:10]} of {f} is not in this history"]
    for entry in filter(None, log.splitlines()):
        sha = entry.split()[0]
        paths = _git("diff-tree", "--no-commit-id", "--name-only", "-r", sha, "--", *_PATHSPEC, cwd=root).splitlines()
        fed = sorted({feeds(p) for p in paths})
        lines.append(f"changed since: {entry[:100]}  -> {'; '.join(fed)}")
    if not clean:
        lines.append("uncommitted changes under " + ", ".join(RESULT_PATHS))
    current = not lines
    return current, ([f"current: paper/ is make paper of {str(prov['commit'])[:10]} ({prov['date']}); nothing that results "
                      f"depend on has changed up to {head[:10]}"] if current else ["stale:"] + lines)


def planned_runs(root: Path) -> dict[str, list[str]]:
    """{study: its runs' file names} that the workflow's config (config/config.yaml, the studies
    with their twins on fresh seeds) plans for ``make paper``."""
    import yaml

    from .config import resolved_config
    from .study import expand_study

    cfg = yaml.safe_load((root / "config" / "config.yaml").read_text())
    cfg.update(resolved_config(cfg))
    return {name: [f"{c.id}.nc" for c in expand_study(name, spec)] for name, spec in cfg["studies"].items()}


def run_progress(root: Path, results: Path, planned: dict[str, list[str]],
                 committed_seconds: dict | None = None) -> dict:
    """How far the simulations of ``make paper`` are: of the ``planned`` runs, how many are on
    disk made by code HEAD reuses (:func:`run_commit_reusable`), and their summed wall time [s]
    (one core each); a long run that was stopped resumes from these. With ``committed_seconds``
    (the committed paper's ``simulation_seconds`` per study), ``left`` estimates the rest: each
    missing run at its study's committed seconds per planned run, and ``left_unknown`` counts the
    missing runs of studies without a committed time."""
    head = _git("rev-parse", "HEAD", cwd=root)
    reusable: dict[str, bool] = {}
    done, seconds, left, unknown = 0, 0.0, 0.0, 0
    for study, files in planned.items():
        missing = 0
        for name in files:
            run = results / "runs" / study / name
            attrs = _run_attrs(run) if run.exists() else {}
            commit = str(attrs.get("git_commit", "unknown"))
            if attrs and commit not in reusable:
                reusable[commit] = run_commit_reusable(root, commit, head)
            if attrs and reusable[commit]:
                done += 1
                seconds += float(attrs.get("wall_time_s", 0.0))
            else:
                missing += 1
        if committed_seconds is not None and missing:
            if study in committed_seconds:
                left += missing * float(committed_seconds[study]) / len(files)
            else:
                unknown += missing
    out = {"done": done, "planned": sum(len(f) for f in planned.values()), "seconds": seconds}
    if committed_seconds is not None:
        out.update(left=left, left_unknown=unknown)
    return out


def missing_outputs(paper: Path, claim_ids, section_titles) -> list[str]:
    """What paper/ lacks against the code: claims the code defines that paper/claims.csv has no
    row for, and sections the config lists that paper/report.md has no heading for."""
    import csv

    rows = []
    if (paper / "claims.csv").exists():
        with (paper / "claims.csv").open() as f:
            rows = list(csv.DictReader(f))
    have = {r.get("claim") or r.get("id") for r in rows}
    report = (paper / "report.md").read_text() if (paper / "report.md").exists() else ""
    out = [f"claims.csv has no row for {c}" for c in claim_ids if c not in have]
    out += [f"report.md has no section '{t}'" for t in section_titles if f"## {t}" not in report]
    return out


def code_claims_and_sections(root: Path) -> tuple[list[str], list[str]]:
    """The claim ids the code defines and the titles of the sections the workflow config lists."""
    import yaml

    from dlsm.analysis.present.sections import SECTIONS
    from dlsm.analysis.study.claims import CLAIMS

    config = yaml.safe_load((root / "config/config.yaml").read_text())
    return [c.id for c in CLAIMS], [SECTIONS[s].title for s in config.get("report_sections") or [] if s in SECTIONS]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m dlsm.workflow.paper_status", description=__doc__.split("\n")[0])
    ap.add_argument("--paper", default="paper")
    ap.add_argument("--results", default="results")
    ap.add_argument("--record", action="store_true", help="write paper/provenance.json")
    ap.add_argument("--wall-seconds", type=float, default=None)
    ap.add_argument("--since", default=None, help="with --record: the commit the run started at")
    ap.add_argument("--dirty-start", action="store_true", help="with --record: the tree was not clean at the start")
    ap.add_argument("--remove-stale-runs", action="store_true",
                    help="remove the run files HEAD's simulation code would not reuse (make paper's start)")
    ap.add_argument("--check-clean", action="store_true",
                    help="exit 1 when files the results depend on have uncommitted changes (make paper's start)")
    a = ap.parse_args(argv)
    root = Path(_git("rev-parse", "--show-toplevel", cwd=Path.cwd()))
    if a.check_clean:
        from dlsm.provenance import WORKFLOW_OUTPUTS, commit_of

        head, clean = tree_state(root)
        # Any other tracked change stamps every run file "-dirty" (dlsm.provenance.commit_of),
        # which no later make paper reuses: refused as well, so a docs edit cannot cost the runs.
        stamped_dirty = (commit_of(root) or "").endswith("-dirty")
        if not clean or stamped_dirty:
            where = ", ".join(RESULT_PATHS) if not clean else f"tracked files outside {', '.join(WORKFLOW_OUTPUTS)}/"
            print(f"make paper: uncommitted changes under {where} at {head[:10]}; commit them "
                  "(paper/ is one make paper of one commit; a run made from a changed tree is marked -dirty "
                  "and never reused), or run with ALLOW_DIRTY=1 to make a paper/ that provenance.json and "
                  "make paper-status mark as not clean", file=sys.stderr)
            return 1
        print(head)
        return 0
    if a.remove_stale_runs:
        removed = remove_stale_runs(root, Path(a.results))
        print(f"make paper: removed {len(removed)} files made by other simulation code (run files, calibration)"
              + (f", e.g. {removed[0]}" if removed else ""))
        return 0
    if a.record:
        prov = record(root, Path(a.paper), Path(a.results), a.wall_seconds, a.since, a.dirty_start)
        print(f"recorded {Path(a.paper) / PROVENANCE}: {prov['commit'][:10]} clean={prov['clean']}")
        return 0
    current, lines = status(root, Path(a.paper))
    lacking = missing_outputs(Path(a.paper), *code_claims_and_sections(root))
    if lacking:
        current = False
        lines += ["paper/ lacks what the code defines:"] + [f"  {m}" for m in lacking]
    if not current:
        prov_path = Path(a.paper) / PROVENANCE
        committed = json.loads(prov_path.read_text()).get("simulation_seconds") if prov_path.exists() else None
        runs = run_progress(root, Path(a.results), planned_runs(root), committed)
        lines.append(f"runs for make paper at HEAD: {runs['done']} of {runs['planned']} on disk under {a.results}/runs "
                     f"({runs['seconds']:,.0f} core-seconds of simulation; make paper resumes from them)")
        if committed is not None:
            unknown = f", and {runs['left_unknown']} runs of studies it has no time for" if runs["left_unknown"] else ""
            lines.append(f"  the rest: about {runs['left']:,.0f} core-seconds of simulation at the committed paper's "
                         f"seconds per run of each study{unknown} (its runs were made two jobs at a time, some "
                         "beside other work; the drying-process studies' stage tables add about as much again as their runs)")
    print("\n".join(lines))
    return 0 if current else 1


if __name__ == "__main__":
    sys.exit(main())
