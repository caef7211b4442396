"""Whether ``paper/`` is the code's: the provenance ``make paper`` records, and what changed since.

``record`` writes ``paper/provenance.json`` after a ``make paper``: the commit, whether the tree
was clean in what results depend on (:data:`RESULT_PATHS`), the config's hash, the engine build,
date, machine, wall time and each study's simulation seconds. ``status`` (``make paper-status``)
reads it back and lists the commits since that changed what the results depend on, with the
outputs each feeds (:data:`FEEDS`).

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

#: What the results depend on (paths in the repository).
RESULT_PATHS = ("core", "bindings", "analysis", "workflow", "config", "CMakeLists.txt", "pyproject.toml")
#: Files under RESULT_PATHS that no result depends on: the tools that read the results' provenance
#: and timing (a change to them must not make paper/ stale).
NOT_RESULTS = ("bindings/dlsm/workflow/paper_status.py", "bindings/dlsm/workflow/profile.py")
#: RESULT_PATHS less NOT_RESULTS, as git pathspecs.
_PATHSPEC = (*RESULT_PATHS, *(f":(exclude){p}" for p in NOT_RESULTS))
#: Which outputs of paper/ a change under each path feeds (first match wins).
FEEDS = (
    ("analysis/present", "report and figures (no simulation reruns)"),
    ("analysis", "metrics, claims, report and figures"),
    ("config", "the runs of the studies whose settings changed, and everything after them"),
    ("", "every simulation and everything after it"),
)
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


def run_records(results: Path) -> tuple[dict, dict]:
    """From every run file under results/runs: each study's summed simulation wall time [s]
    (wall_time_s) and how many runs each code version made ({git_commit: runs})."""
    import xarray as xr

    seconds, commits = {}, {}
    for study in sorted(p for p in (results / "runs").glob("*") if p.is_dir()):
        total = 0.0
        for run in study.glob("*.nc"):
            with xr.open_dataset(run) as ds:
                total += float(ds.attrs.get("wall_time_s", 0.0))
                commit = str(ds.attrs.get("git_commit", "unknown"))
            commits[commit] = commits.get(commit, 0) + 1
        seconds[study.name] = round(total, 1)
    return seconds, commits


def foreign_runs(root: Path, commits: dict, head: str) -> list[str]:
    """The run files' code versions that are not HEAD's in what results depend on: a commit
    with uncommitted changes ("-dirty"), an unknown one, or one whose result paths differ from
    HEAD's (Snakemake reuses an existing run whatever code made it)."""
    out = []
    for commit in sorted(commits):
        try:
            same = not commit.endswith("-dirty") and commit != "unknown" and not changed_between(root, commit, head)
        except subprocess.CalledProcessError:  # not a commit of this history
            same = False
        if not same:
            out.append(commit)
    return out


def changed_between(root: Path, since: str, head: str) -> list[str]:
    """The files under RESULT_PATHS that differ between two commits."""
    return _git("diff", "--name-only", since, head, "--", *_PATHSPEC, cwd=root).split()


def record(root: Path, paper: Path, results: Path, wall_seconds: float | None, since: str | None = None,
           dirty_start: bool = False) -> dict:
    """Write paper/provenance.json (atomically) and return it. ``since``: the commit the run
    started at; ``dirty_start``: the tree had uncommitted changes then. The record is clean only
    if the tree was clean at both ends, nothing results depend on changed since ``since``, and
    every run file was made by code equal to HEAD's in those paths."""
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
    return next(text for prefix, text in FEEDS if path.startswith(prefix))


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

    from dlsm.analysis.present.sections import TITLES
    from dlsm.analysis.study.claims import CLAIMS

    config = yaml.safe_load((root / "config/config.yaml").read_text())
    return [c.id for c in CLAIMS], [TITLES[s] for s in config.get("report_sections") or [] if s in TITLES]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m dlsm.workflow.paper_status", description=__doc__.split("\n")[0])
    ap.add_argument("--paper", default="paper")
    ap.add_argument("--results", default="results")
    ap.add_argument("--record", action="store_true", help="write paper/provenance.json")
    ap.add_argument("--wall-seconds", type=float, default=None)
    ap.add_argument("--since", default=None, help="with --record: the commit the run started at")
    ap.add_argument("--dirty-start", action="store_true", help="with --record: the tree was not clean at the start")
    ap.add_argument("--check-clean", action="store_true",
                    help="exit 1 when files the results depend on have uncommitted changes (make paper's start)")
    a = ap.parse_args(argv)
    root = Path(_git("rev-parse", "--show-toplevel", cwd=Path.cwd()))
    if a.check_clean:
        head, clean = tree_state(root)
        if not clean:
            print(f"make paper: uncommitted changes under {', '.join(RESULT_PATHS)} at {head[:10]}; commit them "
                  "(paper/ is one make paper of one commit), or run with ALLOW_DIRTY=1 to make a paper/ "
                  "that provenance.json and make paper-status mark as not clean", file=sys.stderr)
            return 1
        print(head)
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
    print("\n".join(lines))
    return 0 if current else 1


if __name__ == "__main__":
    sys.exit(main())
