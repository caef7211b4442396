"""A workflow killed outright (SIGKILL: a batch time limit, the OOM killer, a power loss) resumes
with the README's command (workflow/run_resumable.sh, what `make paper` runs): the stale Snakemake
lock is cleared under the run's flock, the killed job's temporary file is removed, and the resumed
runs equal those of an uninterrupted run bit for bit."""
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import xarray as xr

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "workflow" / "run_resumable.sh"
RUNS = ["random_ratio=0.5_seed=1", "random_ratio=0.3_seed=1", "random_ratio=0.1_seed=1",
        "random_ratio=0.05_seed=1"]


def _env():
    return dict(os.environ, MPLBACKEND="Agg", HDF5_USE_FILE_LOCKING="FALSE",
                PATH=f"{Path(sys.executable).parent}:{os.environ['PATH']}")


def _args(out: Path):
    # Only simulations (and the calibration) as targets: a few seconds each, no analysis.
    return ["--cores", "1", "--configfile", "config/ci.yaml", "--config", f"results={out}",
            f"figures={out}/figures", f"report={out}/report.md", "--",
            *[str(out / "runs" / "bar" / f"{r}.nc") for r in RUNS]]


def _start(out: Path):
    return subprocess.Popen([str(SCRIPT), *_args(out)], cwd=ROOT, env=_env(), start_new_session=True,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def _temporaries(out: Path):
    return [p for p in (out / "runs").rglob(".*") if ".tmp" in p.name] if (out / "runs").exists() else []


def test_killed_workflow_resumes_with_the_same_command(tmp_path):
    killed, clean = tmp_path / "killed", tmp_path / "clean"
    proc = _start(killed)
    deadline = time.time() + 300
    # Kill while a simulation is writing, after at least one run has finished.
    while time.time() < deadline and proc.poll() is None:
        done = list((killed / "runs" / "bar").glob("*.nc")) if (killed / "runs" / "bar").exists() else []
        if done and _temporaries(killed):
            break
        time.sleep(0.05)
    assert proc.poll() is None, "the workflow ended before it could be killed: " + proc.stdout.read()[-2000:]
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    proc.stdout.close()  # the pipe of the killed run (an unclosed pipe is a ResourceWarning)
    left = _temporaries(killed)
    assert left, "the kill left no temporary file: the test did not interrupt a job"
    assert any((ROOT / ".snakemake" / "locks").iterdir()), "the kill left no Snakemake lock"

    # Plain snakemake refuses to start: the lock is stale but it cannot know.
    plain = subprocess.run([sys.executable, "-m", "snakemake", "-s", "workflow/Snakefile", *_args(killed)],
                           cwd=ROOT, env=_env(), capture_output=True, text=True, timeout=300)
    assert plain.returncode != 0 and "LockException" in plain.stdout + plain.stderr

    # The same command again: resumes and finishes.
    res = subprocess.run([str(SCRIPT), *_args(killed)], cwd=ROOT, env=_env(), capture_output=True,
                         text=True, timeout=600)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    assert "clearing the stale Snakemake lock" in res.stderr
    assert not _temporaries(killed), _temporaries(killed)
    assert not any(p.exists() for p in left)

    ref = subprocess.run([str(SCRIPT), *_args(clean)], cwd=ROOT, env=_env(), capture_output=True,
                         text=True, timeout=600)
    assert ref.returncode == 0, ref.stderr[-3000:]
    for r in RUNS:
        with xr.open_dataset(killed / "runs" / "bar" / f"{r}.nc") as a, \
                xr.open_dataset(clean / "runs" / "bar" / f"{r}.nc") as b:
            assert set(a.data_vars) == set(b.data_vars)
            for v in a.data_vars:
                assert a[v].equals(b[v]), (r, v)


def test_a_second_run_is_refused_while_one_holds_the_flock(tmp_path):
    """The flock is what makes clearing the lock safe: while one run holds it, another does not
    start (and so never clears a live run's lock)."""
    (ROOT / ".snakemake").mkdir(exist_ok=True)
    holder = subprocess.Popen(["flock", str(ROOT / ".snakemake" / "dlsm-run.flock"), "sleep", "30"],
                              start_new_session=True)
    try:
        time.sleep(0.5)
        res = subprocess.run([str(SCRIPT), *_args(tmp_path)], cwd=ROOT, env=_env(), capture_output=True,
                             text=True, timeout=120)
    finally:
        os.killpg(holder.pid, signal.SIGKILL)
        holder.wait()
    assert res.returncode == 75
    assert "another workflow run holds" in res.stderr
    assert not (tmp_path / "runs").exists()
