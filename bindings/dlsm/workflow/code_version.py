"""Which code each kind of output depends on, so that a change reruns what it moves and no more.

A simulation (a run file, a probe, an air-entry run) depends on the engine and the package that
builds and runs a scene (:data:`SIMULATION_PATHS`), not on the crack analysis, the figures or how
the workflow plans its studies (a changed study reaches its runs through the simulate rule's
params, which Snakemake tracks). Everything after the simulations depends on all of
:data:`RESULT_PATHS`. Two uses:

- every rule after the simulations carries ``code=RESULTS_CODE`` (:func:`code_version` of
  RESULT_PATHS) as a param, so Snakemake's params trigger reruns all analysis when any of that
  code changes (Snakemake's own code trigger sees only a rule's text, not the modules it runs);
  the rules that measure runs (analyze_<study>, study_stages) carry ``code=MEASURE_CODE`` instead
  (:data:`MEASURE_PATHS`), so a change to the claims, figures or report does not remeasure the
  runs;
- a run file records the commit that made it (``git_commit``), and is reused when that commit
  equals HEAD in SIMULATION_PATHS (``paper_status``: foreign runs; ``make paper`` removes the
  others before it starts, :func:`dlsm.workflow.paper_status.remove_stale_runs`).

``tests/test_code_version.py`` checks that a simulation job imports no module outside
SIMULATION_PATHS.
"""
from __future__ import annotations

import hashlib
from pathlib import Path

#: What the results depend on (paths in the repository).
RESULT_PATHS = ("core", "bindings", "analysis", "workflow", "config", "CMakeLists.txt", "pyproject.toml")
#: Files and folders under RESULT_PATHS that no result depends on: the tools that read the
#: results' provenance and timing, how the workflow is launched (the resumable wrapper, the
#: executor profiles), the command line and the benchmarks it runs (`dlsm bench`), which no
#: workflow job runs; a change to them must not make paper/ stale.
NOT_RESULTS = ("bindings/dlsm/workflow/paper_status.py", "bindings/dlsm/workflow/profile.py",
               "workflow/run_resumable.sh", "workflow/profiles", "bindings/dlsm/cli.py",
               "bindings/dlsm/studies/bench.py", "bindings/dlsm/studies/lammps_bench.py",
               "analysis/measure/crack_network_bench.py")
#: What a simulation depends on: the engine, the package that builds and runs a scene, the base
#: scenes, and the simulate and calibrate steps.
SIMULATION_PATHS = ("core", "bindings", "CMakeLists.txt", "pyproject.toml", "config/scenes",
                    "workflow/rules/simulate.smk", "workflow/rules/calibrate.smk",
                    "workflow/scripts/simulate.py", "workflow/scripts/calibrate.py")
#: Files under SIMULATION_PATHS that a simulation does not run: how the workflow reads its config,
#: plans and lists studies (their effect on a run is its overrides, a tracked param), and this file.
NOT_SIMULATION = (*NOT_RESULTS, "bindings/dlsm/workflow/config.py", "bindings/dlsm/workflow/cases.py",
                  "bindings/dlsm/workflow/listing.py", "bindings/dlsm/workflow/study.py",
                  "bindings/dlsm/workflow/code_version.py",
                  # the demo scene no study runs, and the simplifications study's own module (its
                  # rule carries RESULTS_CODE)
                  "config/scenes/demo.yaml", "bindings/dlsm/studies/simplifications.py")

#: What measuring a run depends on (its crack metrics, its study's dataset, its crack network at
#: every frame: rules analyze_<study> and study_stages): the simulation's code, which reads the
#: run files, and the measuring layer of the analysis with the one study module it uses (a study's
#: runs as one dataset); not the statistics, claims, figures or report, so a change to those reruns only what comes after the
#: study datasets and stage tables (MEASURE_CODE; tests/test_code_version.py checks the imports).
MEASURE_PATHS = (*SIMULATION_PATHS, "analysis/__init__.py", "analysis/measure", "analysis/study/__init__.py",
                 "analysis/study/aggregate.py", "workflow/scripts/analyze_study.py", "workflow/scripts/drying_stages.py")
NOT_MEASURE = NOT_SIMULATION

_SKIP_DIRS = {"__pycache__", ".pytest_cache"}


def pathspec(paths, exclude) -> tuple[str, ...]:
    """``paths`` less ``exclude`` as git pathspecs."""
    return (*paths, *(f":(exclude){p}" for p in exclude))


def code_files(root: Path, paths, exclude) -> list[Path]:
    """The files under ``paths`` (relative to ``root``) less ``exclude``, sorted; caches skipped."""
    root = Path(root)
    out = []
    for rel in paths:
        top = root / rel
        candidates = [top] if top.is_file() else (p for p in top.rglob("*") if p.is_file())
        for p in candidates:
            r = p.relative_to(root).as_posix()
            excluded = any(r == e or r.startswith(e.rstrip("/") + "/") for e in exclude)
            if _SKIP_DIRS.isdisjoint(p.relative_to(root).parts) and not r.endswith(".pyc") and not excluded:
                out.append(p)
    return sorted(set(out))


def code_version(root: Path, paths, exclude=()) -> str:
    """A fingerprint (16 hex digits) of the names and contents of :func:`code_files`: it changes
    when any of those files changes, is added or removed, committed or not."""
    h = hashlib.sha256()
    for p in code_files(root, paths, exclude):
        h.update(p.relative_to(root).as_posix().encode() + b"\0")
        h.update(hashlib.sha256(p.read_bytes()).digest())
    return h.hexdigest()[:16]


def results_code(root: Path) -> str:
    """:func:`code_version` of what the results depend on (RESULT_PATHS less NOT_RESULTS)."""
    return code_version(root, RESULT_PATHS, NOT_RESULTS)


def measure_code(root: Path) -> str:
    """:func:`code_version` of what measuring a run depends on (MEASURE_PATHS less NOT_MEASURE)."""
    return code_version(root, MEASURE_PATHS, NOT_MEASURE)


def simulation_code(root: Path) -> str:
    """:func:`code_version` of what a simulation depends on (SIMULATION_PATHS less NOT_SIMULATION)."""
    return code_version(root, SIMULATION_PATHS, NOT_SIMULATION)
