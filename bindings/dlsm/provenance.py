"""Provenance stored with every result: code version, git commit, engine build, host, time."""
from __future__ import annotations

import datetime
import platform
import subprocess
from pathlib import Path

from . import _core


def git_commit() -> str:
    """Commit of the source tree this package was built from ('unknown' outside a checkout)."""
    here = Path(__file__).resolve()
    for cwd in (here.parent, Path.cwd()):
        try:
            out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=cwd, capture_output=True,
                                 text=True, timeout=5)
        except (OSError, subprocess.SubprocessError):
            continue
        if out.returncode == 0:
            dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"],
                                   cwd=cwd, capture_output=True, text=True, timeout=5).stdout.strip()
            return out.stdout.strip() + ("-dirty" if dirty else "")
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
