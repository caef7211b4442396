"""Python API and CLI: datasets, NetCDF files, zero-copy views, the GIL, the benchmark."""
import json
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
import xarray as xr

import dlsm
from dlsm.dataset import write_atomic
from scenes import drying, elastic_2d

ROOT = Path(__file__).resolve().parents[1]
DEMO = ROOT / "config" / "scenes" / "demo.yaml"


def test_engine_arrays_are_views_not_copies():
    m = dlsm.build(elastic_2d()).model
    x = m.position(0)
    assert not x.flags.owndata and x.base is not None
    x[3] += 1e-4  # writes go to the engine: the force changes
    assert np.abs(m.compute_forces()).max() > 0
    assert m.position(0)[3] == x[3]
    assert np.shares_memory(m.position(0), x)
    assert not m.reference_position(0).flags.writeable


def test_gil_is_released_while_stepping():
    """A Python thread keeps counting while the engine steps on one thread. Held GIL: the counter
    could only run in the few switch slices around the call (about 5 ms each)."""
    sim = dlsm.build(drying(elastic_2d(nx=60, ny=60), random_ratio=0.1, steps=10**6), threads=1)
    counter = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counter[0] += 1

    t = threading.Thread(target=count)
    t.start()
    try:
        c0, t0 = counter[0], time.perf_counter()
        time.sleep(0.2)
        rate = (counter[0] - c0) / (time.perf_counter() - t0)
        steps = 500
        while True:
            c0, t0 = counter[0], time.perf_counter()
            sim.model.advance(steps)
            during, elapsed = counter[0] - c0, time.perf_counter() - t0
            if elapsed > 0.3:
                break
            steps *= 2
    finally:
        stop.set()
        t.join()
    assert during > 0.2 * rate * elapsed  # counted through most of the call
    assert during > rate * 0.03  # far more than a few switch slices


def test_run_scene_dataset_has_design_section_6_content():
    ds = dlsm.run_scene(DEMO)
    for var in ("x0", "displacement", "frame_displacement", "bond_i", "bond_j", "bond_broken",
                "spring_fail_step", "water_fail_step", "t", "w", "eps_s", "strain_length",
                "kinetic_energy", "elastic_energy", "n_broken", "event_step", "event_w", "event_bond",
                "event_kind"):
        assert var in ds, var
    for attr in ("scene_json", "seed", "git_commit", "dlsm_version", "threads", "wall_time_s",
                 "scene.material.E", "k_n", "alpha", "dt", "laws", "engine_build"):
        assert attr in ds.attrs or f"scene.{attr}" in ds.attrs, attr
    # the engine's compiler and instruction set (provenance; the bits do not depend on them)
    compiler, _, isa = ds.attrs["engine_build"].partition(";")
    assert compiler.split()[0] in ("gcc", "clang") and isa.strip()
    assert ds.x0.attrs["units"] == "m"
    scene = yaml.safe_load(DEMO.read_text()) if hasattr(DEMO, "read_text") else yaml.safe_load(open(DEMO))
    assert ds.w.values[0] == pytest.approx(scene["drying"]["w0"]) and ds.w.values[-1] == pytest.approx(0.22)
    # Event log and per-bond failure steps agree.
    sf = ds.spring_fail_step.values
    assert (sf >= 0).sum() == (ds.event_kind.values == 2).sum() == ds.bond_broken.values.sum()


def test_cli_run_writes_one_complete_netcdf(tmp_path):
    out = tmp_path / "demo.nc"
    res = subprocess.run([sys.executable, "-m", "dlsm.cli", "run", str(DEMO), "-o", str(out),
                          "--set", "solver.steps=1500", "--threads", "1"],
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["demo.nc"]
    with xr.open_dataset(out) as ds:
        assert ds.attrs["scene.solver.steps"] == 1500 and ds.attrs["threads"] == 1
        assert ds.attrs["total_steps"] == 2000  # 1500 drying + 500 relaxation


def test_interrupted_write_leaves_nothing(tmp_path):
    ds = xr.Dataset({"a": ("x", np.arange(3))}, attrs={"bad": {"not": "serialisable"}})
    with pytest.raises(Exception):
        write_atomic(ds, tmp_path / "out.nc")
    assert list(tmp_path.iterdir()) == []


def test_bench_json_has_the_figures():
    res = subprocess.run([sys.executable, "-m", "dlsm.cli", "bench", "--json", "--size", "10",
                          "--steps", "5", "--repeats", "1"], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout)
    for key in ("n_particles", "n_bonds", "threads", "bond_updates_per_s_central",
                "bond_updates_per_s_dlsm", "bytes_per_bond", "peak_rss_mb"):
        assert key in out and out[key] > 0
    assert out["n_particles"] == 1000
    assert out["n_bonds"] == 3 * 10 * 10 * 9 + 6 * 10 * 9 * 9  # 3 axes + 6 face diagonals
    assert out["laws_central"] == "normal"
    # the 2D drying step of the paper's DLSM scenes, on about as many particles
    assert out["laws_dlsm_2d"] == out["laws_dlsm"] == "normal+shear+water+failure"
    assert out["bond_updates_per_s_dlsm_2d"] > 0 and 0.8 < out["n_particles_2d"] / 1000 < 1.25
    # the drying-process ingredients timed apart: drawn air entry, then the moisture field on top
    assert out["laws_dlsm_2d_field"] == "normal+shear+water+failure+moisture+air_entry_draw"
    assert out["bond_updates_per_s_dlsm_2d_draw"] > 0 and out["bond_updates_per_s_dlsm_2d_field"] > 0
    # the same plate (one bond count): the field's share is the ratio of the two throughputs less 1
    assert out["field_over_mechanics"] == pytest.approx(
        out["bond_updates_per_s_dlsm_2d_draw"] / out["bond_updates_per_s_dlsm_2d_field"] - 1.0, rel=1e-9)
    # and the retention curve's suction on top of the field, on the same plate
    assert out["bond_updates_per_s_dlsm_2d_suction"] > 0
    assert out["suction_over_field"] == pytest.approx(
        out["bond_updates_per_s_dlsm_2d_field"] / out["bond_updates_per_s_dlsm_2d_suction"] - 1.0, rel=1e-9)


def test_analysis_bench_reports_its_figures():
    """`dlsm bench --analysis` (the 100,000-particle figure is for the bench, not for a test):
    a small plate, every key present, the pattern's cells found."""
    from dlsm.analysis.measure.crack_network_bench import run_analysis_bench, synthetic_cracked_plate

    x0, bonds, broken, u, dom = synthetic_cracked_plate(8000)
    res = run_analysis_bench(n_particles=8000, repeats=1)
    assert res["analysis_n_particles"] == len(x0) and res["analysis_s"] > 0
    assert res["analysis_n_cells"] >= 2 and broken.any()


def test_dlsm_run_ends_with_one_line_on_the_run(tmp_path):
    """`dlsm run` says what came out: broken springs, the crack network's segments and cells, its
    CIF and the wall time, on one thread unless asked for more."""
    out = tmp_path / "demo.nc"
    res = subprocess.run([sys.executable, "-m", "dlsm.cli", "run", "config/scenes/demo.yaml", "-o", str(out),
                          "--quiet"], capture_output=True, text=True, timeout=300,
                         cwd=Path(__file__).resolve().parents[1])
    assert res.returncode == 0, res.stderr
    line = res.stderr.strip().splitlines()[-1]
    assert line.startswith(f"wrote {out}: ") and "broken springs" in line and "on 1 thread" in line
    import xarray as xr

    with xr.open_dataset(out) as ds:
        broken = int(ds.bond_broken.values.sum())
        assert f"{broken:,} broken springs" in line
        assert ds.attrs["threads"] == 1
    if broken:
        assert "crack segments" in line and "cells" in line and "CIF" in line


def test_dlsm_plot_and_summary_answer_one_run_and_one_study(tmp_path):
    """`dlsm plot RUN.nc` draws the crack map and the drying series with the figures' code (PNG and
    PDF); `dlsm summary STUDY.nc` gives mean, interval and n per point, and a CSV of the same rows."""
    from dlsm.analysis.measure.run_metrics import analyze_run, write_metrics
    from dlsm.analysis.study.aggregate import aggregate_study
    from dlsm.dataset import write_atomic

    root = Path(__file__).resolve().parents[1]
    runs, metrics = [], []
    for seed in (1, 2, 3):
        run = tmp_path / f"seed={seed}.nc"
        r = subprocess.run([sys.executable, "-m", "dlsm.cli", "run", "config/scenes/demo.yaml", "-o", str(run),
                            "--quiet", "--set", f"seed={seed}"], cwd=root, capture_output=True, text=True,
                           timeout=300)
        assert r.returncode == 0, r.stderr
        m = tmp_path / f"seed={seed}.json"
        write_metrics(m, analyze_run(run), {"heterogeneity.random_ratio": 0.3, "seed": seed})
        runs.append(run)
        metrics.append(m)
    plot = subprocess.run([sys.executable, "-m", "dlsm.cli", "plot", str(runs[0]), "-o", str(tmp_path / "map")],
                          capture_output=True, text=True, timeout=300)
    assert plot.returncode == 0, plot.stderr
    assert (tmp_path / "map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and (tmp_path / "map.pdf").exists()
    dataset = tmp_path / "demo_study.nc"
    write_atomic(aggregate_study("demo", metrics, runs, ["heterogeneity.random_ratio"]), dataset)
    res = subprocess.run([sys.executable, "-m", "dlsm.cli", "summary", str(dataset), "--metric", "net_n_segments",
                          "--csv", str(tmp_path / "summary.csv")], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    row = next(line for line in res.stdout.splitlines() if line.startswith("| 0.3 |"))
    assert "net_n_segments [1]" in row and row.rstrip().endswith("| 3 |")
    assert (tmp_path / "summary.csv").read_text().startswith("random_ratio,metric,units,mean,ci_low,ci_high,n")
    bad = subprocess.run([sys.executable, "-m", "dlsm.cli", "summary", str(dataset), "--metric", "nope"],
                         capture_output=True, text=True, timeout=300)
    assert bad.returncode != 0 and "nope: not a variable" in bad.stderr and "Traceback" not in bad.stderr


def test_dlsm_check_warns_when_a_scene_breaks_a_calibration_tie():
    """The calibrated scenes keep kappa x air-entry stress = tensile strength; changing the strength
    alone is warned about (and still printed: a warning, not an error)."""
    root = Path(__file__).resolve().parents[1]
    ok = subprocess.run([sys.executable, "-m", "dlsm.cli", "check", "config/scenes/restrained_bar.yaml"], cwd=root,
                        capture_output=True, text=True, timeout=120)
    assert ok.returncode == 0 and "warning" not in ok.stderr
    broken = subprocess.run([sys.executable, "-m", "dlsm.cli", "check", "config/scenes/restrained_bar.yaml",
                             "--set", "material.tensile_strength=5000"], cwd=root, capture_output=True, text=True,
                            timeout=120)
    assert broken.returncode == 0 and "tensile_strength: 5000" in broken.stdout
    assert "dlsm: warning: heterogeneity.kappa x material.air_entry_stress = 3700 Pa differs from " \
           "material.tensile_strength = 5000 Pa" in broken.stderr
