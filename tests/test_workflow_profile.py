"""dlsm.workflow.profile on a crafted Snakemake log whose timings are known."""
import pytest

from dlsm.workflow.profile import parse_log, profile

LOG = """
[Thu Dec 17 10:00:00 2026]
localrule simulate:
    output: results/runs/a/x.nc
    jobid: 1
    wildcards: study=a, case=x
[Thu Dec 17 10:00:00 2026]
localrule simulate:
    output: results/runs/a/y.nc, results/other
    jobid: 2
[Thu Dec 17 10:00:10 2026]
Finished jobid: 2 (Rule: simulate)
1 of 3 steps (33%) done
[Thu Dec 17 10:00:30 2026]
Finished jobid: 1 (Rule: simulate)
[Thu Dec 17 10:00:30 2026]
rule report:
    output: paper/report.md
    jobid: 3
    threads: 2
[Thu Dec 17 10:00:40 2026]
Finished jobid: 3 (Rule: report)
[Thu Dec 17 10:00:41 2026]
localrule never_finished:
    jobid: 4
"""


def test_jobs_and_their_times_are_read():
    jobs = {j["jobid"]: j for j in parse_log(LOG)}
    assert sorted(jobs) == [1, 2, 3]  # job 4 never finished
    assert jobs[2]["output"] == "results/runs/a/y.nc" and jobs[3]["threads"] == 2
    assert (jobs[1]["end"] - jobs[1]["start"]).total_seconds() == 30


def test_idle_cores_tail_and_overhead():
    res = profile(parse_log(LOG), cores=2, run_walls={"results/runs/a/x.nc": 26.0, "results/runs/a/y.nc": 9.5})
    assert res["wall_s"] == 40
    assert res["busy_core_s"] == 30 + 10 + 2 * 10  # the report job holds both cores
    assert res["idle_core_s"] == 2 * 40 - 60
    # both cores are busy to the end (the report holds both): no tail
    assert res["tail_s"] == pytest.approx(0) and res["tail_idle_core_s"] == pytest.approx(0)
    assert res["rules"]["simulate"] == {"n": 2, "total_s": 40.0, "median_s": 20.0}
    assert res["simulate_overhead_median_s"] == pytest.approx((4.0 + 0.5) / 2)
    one_core = profile(parse_log(LOG.split("[Thu Dec 17 10:00:30 2026]\nrule report")[0]), cores=2)
    # after job 2 ends at 10 s, job 1 runs alone for 20 s: 20 idle core-seconds at the end
    assert one_core["tail_s"] == pytest.approx(20) and one_core["tail_idle_core_s"] == pytest.approx(20)


def test_an_empty_log_is_refused():
    with pytest.raises(ValueError, match="no finished job"):
        profile(parse_log("nothing here"), cores=2)


def test_per_study_core_seconds():
    res = profile(parse_log(LOG), cores=2)
    # study a: its two simulations (30 s and 10 s); the report job belongs to no study
    assert res["studies"] == {"a": {"jobs": 2, "simulate_s": 40.0, "other_s": 0.0, "total_s": 40.0}}


def test_the_study_of_an_output():
    from dlsm.workflow.profile import study_of

    assert study_of("results/runs/bar_fresh/r=0.1_seed=2.nc") == "bar_fresh"
    assert study_of("results/ci/datasets/plate.nc") == "plate"
    assert study_of("results/stages/process_paper.csv") == "process_paper"
    assert study_of("results/air_entry/bar/p0.json") == "bar"
    assert study_of("results/ci/metrics/conv_plate/spacing=0.004_seed=1.json") == "conv_plate"  # analyze_<study>
    assert study_of("paper/report.md") is None and study_of("results/sections/cost.md") is None


def test_a_resumed_run_adds_its_invocations_without_the_pause_between():
    """The same log read as two invocations an hour apart (the second's job ids reused): the wall
    time is 40 s + 40 s, not the hour between, and every job counts once per invocation."""
    later = LOG.replace("10:00:", "11:00:")
    jobs = [{**j, "log": k} for k, text in enumerate((LOG, later)) for j in parse_log(text)]
    res = profile(jobs, cores=2)
    assert res["wall_s"] == 80 and res["busy_core_s"] == 2 * 60
    assert res["idle_core_s"] == 2 * 80 - 120 and res["rules"]["simulate"]["n"] == 4
    assert res["studies"]["a"]["simulate_s"] == 2 * 40


def test_the_command_reads_several_logs(tmp_path, capsys):
    import json

    from dlsm.workflow.profile import main

    first, second = tmp_path / "a.log", tmp_path / "b.log"
    first.write_text(LOG)
    second.write_text(LOG.replace("10:00:", "11:00:"))
    assert main([str(first), str(second), "--cores", "2", "--root", str(tmp_path), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["wall_s"] == 80
