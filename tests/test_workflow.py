"""The reproduction workflow: study expansion, calibration, lint, and the CI workflow run end to
end through the cluster-generic executor (a local submit script), then resumed after a loss."""
import csv
import io
import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import xarray as xr
import yaml

from dlsm import _core
from dlsm.analysis.study.claims import CLAIMS
from dlsm.soil_calibration import GS, calibrate_soil, shrinkage_at
from dlsm.workflow.study import expand_study

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake", "-s", "workflow/Snakefile"]
ANCHORS = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["calibration"]


def test_study_expansion_gives_readable_unique_runs():
    spec = {"scene": "x.yaml", "seeds": 3, "set": {"solver.steps": 100},
            "sweep": {"heterogeneity.random_ratio": [0.0, 0.1], "geometry.spacing": [0.002]}}
    cases = expand_study("bar", spec)
    assert len(cases) == 6
    assert cases[0].id == "random_ratio=0_spacing=0.002_seed=1"
    assert cases[-1].overrides == {"solver.steps": 100, "heterogeneity.random_ratio": 0.1,
                                   "geometry.spacing": 0.002, "seed": 3}
    table = expand_study("t", {"scene": "x", "seeds": [7], "table": [{"a.b": 1, "c": 2}, {"a.b": 3, "c": 4}]})
    assert [c.id for c in table] == ["b=1_c=2_seed=7", "b=3_c=4_seed=7"]


def test_calibration_meets_its_anchors():
    cal = calibrate_soil(ANCHORS)
    a = _core.exponent_from_volumetric_strain(ANCHORS["eps_v_final"])
    w0, wf = cal["drying.w0"], ANCHORS["w_final"]
    # The saturated line of Table 1's soil passes through the calibration point of Fig 3.
    assert 1 - (1 + GS * wf) / (1 + GS * w0) == pytest.approx(0.145, rel=1e-12)
    assert 0.30 < w0 < 0.33  # close to the liquid limit 31.8 %
    # A restrained bar carries E eps_s: 3.7 kPa at w = 24 %.
    assert cal["material.E"] * shrinkage_at(0.24, a, w0, wf) == pytest.approx(3700.0, rel=1e-12)
    # Weak water bonds drain at 24 %, the others at 21 % (after the end of drying at 22 %).
    eps_w = cal["heterogeneity.kappa"] * cal["material.air_entry_stress"] / cal["material.E"]
    assert eps_w == pytest.approx(shrinkage_at(0.24, a, w0, wf), rel=1e-12)
    assert cal["material.air_entry_stress"] / cal["material.E"] > -math.expm1(-a)


def test_the_air_entry_margin_is_an_anchor_of_its_own():
    """Air entry given as a margin m (the share of the air-entry strain a fully restrained r = 0
    soil reaches at the end of drying) gives the calibration that air_entry_w gives when m is the
    margin that water content implies; exactly one of the two anchors is accepted."""
    base = calibrate_soil(ANCHORS)
    m = base["_air_entry"]["margin"]
    a = _core.exponent_from_volumetric_strain(ANCHORS["eps_v_final"])
    eps_end = shrinkage_at(ANCHORS["w_final"], a, base["drying.w0"], ANCHORS["w_final"])
    # the definition: m = eps_s(w_f) / eps_ae, and the air-entry stress is E eps_ae (eq 12)
    assert m == pytest.approx(eps_end * base["material.E"] / base["material.air_entry_stress"], rel=1e-12)
    assert 0.9 < m < 0.92  # air entry at w = 21 % against the end of drying at 22 %
    by_margin = calibrate_soil({**ANCHORS, "air_entry_w": None, "air_entry_margin": m})
    for key in ("material.air_entry_stress", "heterogeneity.kappa", "material.E"):
        assert by_margin[key] == pytest.approx(base[key], rel=1e-12)
    assert by_margin["_air_entry"]["w"] == pytest.approx(ANCHORS["air_entry_w"], rel=1e-12)
    # a larger margin: the bulk soil comes closer to air entry (a lower air-entry stress)
    closer = calibrate_soil({**ANCHORS, "air_entry_w": None, "air_entry_margin": 0.99})
    assert closer["material.air_entry_stress"] < base["material.air_entry_stress"]
    with pytest.raises(ValueError, match="exactly one of air_entry_w and air_entry_margin"):
        calibrate_soil({**ANCHORS, "air_entry_margin": 0.95})
    with pytest.raises(ValueError, match="exactly one"):
        calibrate_soil({**ANCHORS, "air_entry_w": None})
    with pytest.raises(ValueError, match="air_entry_margin = 100 is out of range"):
        calibrate_soil({**ANCHORS, "air_entry_w": None, "air_entry_margin": 100})


def run_snakemake(*args, cwd=ROOT, timeout=900, tmpdir=None):
    env = dict(os.environ, MPLBACKEND="Agg", HDF5_USE_FILE_LOCKING="FALSE",
               PATH=f"{Path(sys.executable).parent}:{os.environ['PATH']}")
    if tmpdir is not None:
        env["TMPDIR"] = str(tmpdir)
    return subprocess.run([*SNAKEMAKE, *args], cwd=cwd, capture_output=True, text=True, env=env,
                          timeout=timeout)


def test_the_claims_read_the_studies_own_datasets_not_their_fresh_twins(tmp_path):
    """The claims are decided on each study's own seeds; its twin on fresh seeds feeds only the
    replication (rule claims_fresh), so no verdict counts a run twice over."""
    out = tmp_path
    res = run_snakemake("-n", "--forceall", str(out / "claims.csv"), "--configfile", "config/ci.yaml", "--config",
                        f"results={out}/results", f"figures={out}/figures", f"report={out}/report.md", timeout=300)
    assert res.returncode == 0, res.stderr[-3000:]
    plan = res.stdout + res.stderr
    block = plan.split("rule claims:")[1].split("\n\n")[0]
    inputs = block.split("input:")[1].split("\n")[0]
    assert "datasets/bar.nc" in inputs and "_fresh.nc" not in inputs


def test_workflow_lints_clean_but_for_software_environments():
    """The only lint left is 'specify a conda environment or container' (README: the rules run in
    the project's virtual environment, installed by `make`)."""
    res = run_snakemake("--lint", "--configfile", "config/ci.yaml")
    kinds = {line.strip() for line in (res.stdout + res.stderr).splitlines() if line.startswith("    * ")}
    assert kinds == {"* Specify a conda environment or container for each rule.:"}, kinds


def ci_overrides(out):
    return ["--config", f"results={out}/results", f"figures={out}/figures", f"report={out}/report.md"]


@pytest.fixture(scope="module")
def ci_run(tmp_path_factory):
    """The CI workflow on 2 local cores (the cluster executor: the next test)."""
    out = tmp_path_factory.mktemp("ci")
    overrides = ci_overrides(out)
    res = run_snakemake("--cores", "2", "--configfile", "config/ci.yaml", *overrides)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-5000:]
    return out, overrides, res


def test_a_study_runs_through_a_cluster_executor(tmp_path):
    """One study of the CI workflow (the kappa sweep: 6 simulations, its calibration, analysis
    and figure), every job submitted through workflow/profiles/local-cluster: one exit-code file
    per submission, all zero; the profile bundles six simulations per submission (a group job),
    the other jobs go one by one. (The whole reduced workflow through a real SLURM: make
    test-slurm.)"""
    (tmp_path / "tmp").mkdir()
    target = tmp_path / "figures" / "sweep_kappa.png"
    res = run_snakemake(str(target), "--profile", "workflow/profiles/local-cluster", "--configfile",
                        "config/ci.yaml", *ci_overrides(tmp_path), tmpdir=tmp_path / "tmp", timeout=600)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-5000:]
    codes = [p.read_text().strip() for p in (tmp_path / "tmp" / "dlsm-local-cluster").glob("*.rc")]
    n_groups = len(re.findall(r"Submitted group job", res.stderr))
    n_single = len(re.findall(r"Submitted job \d+", res.stderr))
    assert n_groups >= 1 and n_single >= 2 and set(codes) == {"0"}
    assert len(codes) == n_groups + n_single
    assert target.stat().st_size > 1000 and len(list((tmp_path / "results" / "runs" / "kappa").glob("*.nc"))) == 6


def test_ci_workflow_makes_every_figure_and_the_report(ci_run):
    out, _, res = ci_run
    n_jobs = int(re.findall(r"(\d+) of (\d+) steps", res.stderr)[-1][1])
    assert n_jobs > 50
    for fig in ("fig03", "fig08", "fig09", "fig10", "fig11", "sweep_kappa", "convergence", "orientation",
                "particle_size", "boundary_conditions", "experiments"):
        for ext in ("pdf", "png"):
            assert (out / "figures" / f"{fig}.{ext}").stat().st_size > 1000, fig
    report = (out / "report.md").read_text()
    for claim in ("C1", "C2", "C3", "C4", "C5", "C6", "C7"):
        assert claim in report
    claims = list(csv.DictReader(io.StringIO((out / "claims.csv").read_text())))
    assert [c["claim"] for c in claims] == [c.id for c in CLAIMS]
    # The claims again on fresh seeds (ci.yaml replicates free_bar and bar): C1 and C3 decided on
    # the twins' runs (seeds 1001 ...), the report's column beside.
    fresh = {c["claim"]: c for c in csv.DictReader(io.StringIO((out / "claims_fresh_seeds.csv").read_text()))}
    assert fresh["C1"]["holds"] in ("holds", "does not hold") and "on fresh seeds" in report
    assert claims[0]["replication"].startswith(("replicates: ", "does not replicate: "))
    assert claims[4]["replication"] == ""  # C5 reads the plates, which ci.yaml does not replicate
    # C2 per crack scene: the bar's r = 0 point and the plates' control studies (config controls:,
    # the thickness series' controls and scene_controls:).
    c2 = claims[1]["measured"]
    assert "bar: r = 0" in c2 and "3D plate: r = 0" in c2 and "2D plate d = 6 mm: r = 0" in c2
    assert "3D plate h = 12 mm, d = 3 mm: r = 0" in c2 and "3D plate h = 4 mm, d = 2 mm: r = 0" in c2
    # C9 over the thickness series at one spacing (seeded runs: the CI plates' cells are reproducible)
    c9 = claims[8]["measured"]
    assert "h = 4 mm (d = 2 mm, 2 layers)" in c9 and "h = 8 mm (d = 2 mm, 4 layers)" in c9, c9
    assert claims[5]["holds"] == "not testable here" and claims[0]["kind"] == "consistency check"
    assert claims[12]["holds"] == "not testable here"  # C13, Peron's counts
    # the stages table: every frame of both runs of the stages study (process_paper, 11 frames each in CI)
    stages = list(csv.DictReader(io.StringIO((out / "drying_stages.csv").read_text())))
    assert len(stages) == 2 * 11 and {r["seed"] for r in stages} == {"1", "2"}
    # Speed against error: hold runs measured against the tau study's slowest drying, probes in.
    se = list(csv.DictReader(io.StringIO((out / "speed_error.csv").read_text())))
    hold = [r for r in se if r["knob"] == "solver.hold_periods" and r["metric"] == "graph_crack_density_per_m"]
    assert len(hold) == 2 and all(r["reference"] == "se_tau solver.tau_periods=12" for r in hold)
    # (no wave-speed probe: the 0.1 m CI bar is shorter than 4 widths, not bar-like)
    assert {"free_shrinkage_error", "modulus_error"} <= {r["metric"] for r in se}
    simp = list(csv.DictReader(io.StringIO((out / "simplifications.csv").read_text())))
    assert {r["simplification"].split(" (")[0] for r in simp} >= {
        "restraint loop over restrained particles only", "sparse output", "2D plan view instead of 3D"}
    for section in ("Speed against error: the defaults", "Is the drying quasi-static?",
                    "Model only what a scene needs", "Air-entry margin of each crack scene (C2)",
                    "Crack directions and the packing", "Particle size: resolution or physics?",
                    "Boundary conditions the paper does not give"):
        assert f"## {section}" in report
    # Each section written once by its own rule, then joined in the order config report_sections gives.
    from dlsm.analysis.present.sections import SECTIONS

    listed = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["report_sections"]
    # The CI config runs process_paper (the stages study) alone of the drying-process variants, so
    # the drying_process section has its paper-mode row only (the section's own test:
    # tests/analysis/present/test_drying_process_section.py).
    assert sorted(p.stem for p in (out / "results" / "sections").glob("*.md")) == sorted(listed)
    at = [report.index(f"## {SECTIONS[name].title}\n") for name in listed]
    assert at == sorted(at)
    # Crack directions: both packings of the packing study, the 2D sizes (6-fold) and the 3D plate
    # (4-fold), one row per sweep point.
    orient = list(csv.DictReader(io.StringIO((out / "orientation.csv").read_text())))
    assert {(r["study"], r["packing"], r["harmonic"]) for r in orient} >= {
        ("packing", "hexagonal", "6"), ("packing", "irregular", "12"), ("plate", "cubic", "8")}
    assert sum(r["study"] == "sizes" for r in orient) == 3 * 2  # 3 spacings x 2 harmonics
    # One seed per level in CI: the trend sections say "not testable", never "no trend".
    assert "bar_friction: not testable here" in report
    with xr.open_dataset(out / "results" / "datasets" / "bar.nc") as ds:
        assert ds.sizes["random_ratio"] == 5 and ds.sizes["seed"] == 2
        assert "graph_n_cracks" in ds and ds.graph_n_cracks.notnull().all()
    assert not list((out / "results").rglob("*.tmp"))  # nothing half-written


def test_rerun_after_an_interruption_redoes_only_what_is_missing(ci_run):
    """An interrupted workflow: one simulation never finished, so neither did anything downstream of
    it. Running again plans exactly that simulation, its study's analysis (one job per study, which
    also writes the study's dataset) and what depends on them."""
    out, overrides, _ = ci_run
    res_dir = out / "results"
    lost = [res_dir / "runs" / "bar" / "random_ratio=0.1_seed=2.nc",
            res_dir / "metrics" / "bar" / "random_ratio=0.1_seed=2.json",
            res_dir / "datasets" / "bar.nc", out / "figures" / "fig09.pdf", out / "figures" / "fig09.png",
            out / "report.md", out / "claims.csv"]
    for p in lost:
        p.unlink()
    dry = run_snakemake("-n", "--cores", "1", "--configfile", "config/ci.yaml", *overrides)
    assert dry.returncode == 0, dry.stderr
    plan = dry.stdout + dry.stderr
    stats = dict(re.findall(r"^(\w+)\s+(\d+)$", plan.split("Job stats")[-1], flags=re.M))
    # downstream of the bar's dataset: the claims, the experiments figure (it draws C12's null as
    # the claims measured it), the section that reads every dataset (cost), the one that reads the
    # claims' rows (drying_process: C14's measured bounds) and the report
    assert stats == {"simulate": "1", "analyze_bar": "1", "fig09": "1", "claims": "1", "experiments_figure": "1",
                     "report_section": "2", "report": "1", "all": "1", "total": "9"}, stats
    res = run_snakemake("--cores", "2", "--configfile", "config/ci.yaml", *overrides)
    assert res.returncode == 0, res.stderr[-3000:]
    assert all(p.exists() for p in lost)
    again = run_snakemake("-n", "--cores", "1", "--configfile", "config/ci.yaml", *overrides)
    assert "Nothing to be done" in again.stdout + again.stderr


def test_interrupted_simulation_leaves_no_output(tmp_path):
    out = tmp_path / "run.nc"
    proc = subprocess.Popen([sys.executable, "-m", "dlsm.cli", "run", str(ROOT / "config/scenes/restrained_bar.yaml"),
                             "-o", str(out), "--quiet", "--threads", "1", "--set", "solver.steps=1000000"])
    try:
        import time
        time.sleep(4)
        proc.terminate()
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode != 0
    assert list(tmp_path.iterdir()) == []


def test_a_dry_run_refuses_an_out_of_range_swept_value_in_one_line(tmp_path):
    """Every run's scene is validated before any job: a swept value outside its range stops even a
    dry run, with the study, the run, the key, the value, the range and the config files, no
    traceback, and nothing written."""
    mine = tmp_path / "mine.yaml"
    ci = yaml.safe_load((ROOT / "config" / "ci.yaml").read_text())
    mine.write_text(yaml.safe_dump({"only_studies": ci["only_studies"],
                                    "studies": {"kappa": {"sweep": {"heterogeneity.kappa": [0.7, 1.3]}}}}))
    res = run_snakemake("-n", "--configfile", "config/ci.yaml", str(mine), "--config",
                        f"results={tmp_path}/results", timeout=300)
    out = res.stdout + res.stderr
    assert res.returncode != 0
    line = next(x for x in out.splitlines() if x.startswith("dlsm: error"))
    assert "study 'kappa', run kappa=1.3_seed=1: heterogeneity.kappa = 1.3 is invalid: allowed (0, 1]" in line
    assert "config/ci.yaml" in line and str(mine) in line
    assert "Traceback" not in out and not (tmp_path / "results").exists()


def test_a_job_writes_its_output_and_its_error_to_its_log(tmp_path):
    """log_job points the process's stdout and stderr (the C++ engine's file descriptors too) at
    the job's log, so the log Snakemake names for a failed job holds its traceback."""
    log = tmp_path / "logs" / "job.log"
    code = ("import os, types; from dlsm.workflow.job_log import log_job; "
            f"log_job(types.SimpleNamespace(log=[{str(log)!r}])); print('progress line'); "
            "os.write(2, b'from a C library\\n'); raise ValueError('the reason the job failed')")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert res.returncode != 0 and res.stdout == res.stderr == ""  # nothing left on the terminal
    text = log.read_text()
    assert "progress line" in text and "from a C library" in text
    assert "Traceback" in text and "ValueError: the reason the job failed" in text


def test_a_researchers_own_study_from_its_own_config_file(tmp_path):
    """The recipe of docs/workflow.md ('A study of one's own'): a new YAML with one study, layered
    over the project's config, runs exactly that study and what it needs (no tracked file touched)
    and gives its figure, its place in the report, a self-describing dataset and logs that hold
    the jobs' output."""
    mine = tmp_path / "mine.yaml"
    mine.write_text(yaml.safe_dump({
        "results": str(tmp_path / "results"), "figures": str(tmp_path / "figures"),
        "report": str(tmp_path / "report.md"), "only_studies": ["tstrength"], "extra": ["tstrength"],
        "studies": {"tstrength": {"scene": "config/scenes/restrained_bar.yaml", "seeds": 2,
                                  "set": {"geometry.length": 0.1, "heterogeneity.random_ratio": 0.1},
                                  "sweep": {"material.tensile_strength": [3000.0, 4500.0]}}}}))
    listing = subprocess.run([sys.executable, "-m", "dlsm.cli", "studies", str(mine)], cwd=ROOT,
                             capture_output=True, text=True, timeout=120)
    assert listing.returncode == 0, listing.stderr
    assert "| tstrength | 4 | 2 | material.tensile_strength |" in listing.stdout and "1 study, 4 runs" in listing.stdout
    # sweeping the tensile strength alone breaks a calibration tie: a warning on stderr, not in the table
    assert "dlsm: warning: study 'tstrength': 4 of 4 runs" in listing.stderr and "warning" not in listing.stdout
    dry = run_snakemake("-n", "--configfile", str(mine), timeout=300)
    stats = dict(re.findall(r"^(\w+)\s+(\d+)$", (dry.stdout + dry.stderr).split("Job stats")[-1], flags=re.M))
    assert stats == {"calibrate": "1", "simulate": "4", "analyze_tstrength": "1", "claims": "1", "sweep_figure": "1",
                     "report": "1", "all": "1", "total": "10"}, stats
    assert "calibration ties them" in dry.stderr  # the tensile-strength sweep breaks a calibration tie
    res = run_snakemake("--cores", "2", "--configfile", str(mine), timeout=600)
    assert res.returncode == 0, res.stderr[-3000:]
    assert (tmp_path / "figures" / "sweep_tstrength.png").stat().st_size > 1000
    report = (tmp_path / "report.md").read_text()
    assert "### Figure sweep_tstrength" in report and "### Figure 9 (fig09)" not in report  # no paper figure
    with xr.open_dataset(tmp_path / "results" / "datasets" / "tstrength.nc") as ds:
        assert ds.tensile_strength.attrs["units"] == "Pa"
        assert all("units" in ds[v].attrs for v in ds.variables)
    logs = list((tmp_path / "results" / "logs" / "simulate" / "tstrength").glob("*.log"))
    assert len(logs) == 4 and all("broken springs" in p.read_text() for p in logs)
