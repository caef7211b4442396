"""A workflow job's output in the log file Snakemake names for it.

Snakemake's ``script:`` jobs do not redirect their output, so without this every log under
``results/logs/`` stays empty, that of a failed job too. :func:`log_to_file` points the process's
standard output and error (file descriptors 1 and 2: Python's prints, warnings and tracebacks, and
anything the C++ engine writes) at the job's log, so the log Snakemake points to explains a failure.
"""
from __future__ import annotations

import os
import sys


def log_to_file(path) -> None:
    """Send everything this process writes to stdout and stderr to ``path`` (truncated first)."""
    if not path:
        return
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    sys.stdout.flush()
    sys.stderr.flush()
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o666)
    os.dup2(fd, 1)
    os.dup2(fd, 2)
    os.close(fd)


def log_job(snakemake) -> None:
    """log_to_file of a Snakemake script job's first log file (none: nothing changes)."""
    log_to_file(snakemake.log[0] if snakemake.log else None)
