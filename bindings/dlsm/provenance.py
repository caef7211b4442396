"""Provenance stored with every result: code version, git commit, engine build, host, time."""
from __future__ import annotations

import datetime
import platform
import subprocess
from pathlib import Path

from . import _core


# Tracked files the workflow itself rewrites (the paper's figures and report): changes there do
# not make the code differ from its commit, so they do not mark a run "-dirty".
WORKFLOW_OUTPUTS = ("paper",)


def commit_of(cwd: Path) -> str | None:
    """HEAD of the checkout at cwd, with "-dirty" if a tracked file outside WORKFLOW_OUTPUTS
    differs from it; None outside a checkout."""
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=cwd, capture_output=True,
                             text=True, timeout=5)
        if out.returncode != 0:
            return None
        top = subprocess.run(["git", "rev-parse", "--show-toplevel"], cwd=cwd,
                             capture_output=True, text=True, timeout=5).stdout.strip()
        exclude = [f":(exclude){d}" for d in WORKFLOW_OUTPUTS]
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", ".",
                                *exclude], cwd=top or cwd, capture_output=True, text=True,
                               timeout=5).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() + ("-dirty" if dirty else "")


def git_commit() -> str:
    """Commit of the source tree this package was built from ('unknown' outside a checkout)."""
    here = Path(__file__).resolve()
    for cwd in (here.parent, Path.cwd()):
        commit = commit_of(cwd)
        if commit is not None:
            return commit
    return "unknown"


def provenance() -> dict:
    return {
        "dlsm_version": _core.__version__,
        "git_commit": git_commit(),
        "openmp": int(_core.openmp),
        # the results do not depend on it (README, Reproducibility); kept to show where they ran
        "engine_build": _core.build_target,
        "host": platform.node(),
        "python": platform.python_version(),
        "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
    }
