"""Where a workflow run's time went, from Snakemake's own log: per rule the jobs and their wall
time, the cores left idle (over the run and at its end, where the last long jobs run alone), and
per simulation the job's overhead (its wall time less the simulation's own, which the run file
stores as ``wall_time_s``: start-up, imports, scene building, writing the NetCDF file), and per
study the core-seconds of its simulations and of its other jobs (probes, air entry, analysis,
stages).

    python -m dlsm.workflow.profile .snakemake/log/<stamp>.snakemake.log [more logs] --cores 2 [--json]

Several logs are one run resumed over several invocations (a stopped ``make paper`` run again):
their jobs are added up, and the wall time is the sum of each invocation's own, without the
pauses between them.

Snakemake writes a job's start as ``[date]`` then ``rule <name>:`` (or ``localrule``) with
``jobid:``, ``output:`` and optionally ``threads:`` lines, and its end as ``[date]`` then
``Finished jobid: <id> (Rule: <name>)``; timestamps have a resolution of one second.
"""
from __future__ import annotations

import argparse
import json
import re
import statistics
import sys
from datetime import datetime
from pathlib import Path

_STAMP = re.compile(r"^\[(\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4})\]$")
_START = re.compile(r"^(?:local)?rule (\w+):$")
_FIELD = re.compile(r"^\s+(jobid|output|threads): (.*)$")
_END = re.compile(r"^Finished jobid: (\d+) \(Rule: (\w+)\)$")


def parse_log(text: str) -> list[dict]:
    """Jobs of a Snakemake log that started and finished: jobid, rule, start and end (datetime),
    threads (1 unless the log says otherwise), output (the first output path, '' if none)."""
    jobs, stamp, current = {}, None, None
    for line in text.splitlines():
        if m := _STAMP.match(line):
            stamp = datetime.strptime(" ".join(m.group(1).split()), "%a %b %d %H:%M:%S %Y")
            current = None
        elif (m := _START.match(line)) and stamp is not None:
            current = {"rule": m.group(1), "start": stamp, "threads": 1, "output": ""}
        elif current is not None and (m := _FIELD.match(line)):
            key, value = m.groups()
            if key == "jobid":
                current["jobid"] = int(value)
                jobs[current["jobid"]] = current
            elif key == "threads":
                current["threads"] = int(value)
            else:
                current["output"] = value.split(",")[0].strip()
        elif (m := _END.match(line)) and stamp is not None:
            job = jobs.get(int(m.group(1)))
            if job is not None:
                job["end"] = stamp
    return [j for j in jobs.values() if "end" in j]


#: Where a job's first output names its study: runs/<study>/..., metrics/<study>/... (an
#: analyze job's first output), probes/<study>/..., air_entry/<study>/..., stages/<study>.csv,
#: datasets/<study>.nc.
_STUDY_OF_OUTPUT = re.compile(r"(?:^|/)(?:runs|metrics|probes|air_entry)/([^/]+)/|(?:^|/)(?:stages|datasets)/([^/]+)\.(?:csv|nc)$")


def study_of(output: str) -> str | None:
    """The study a job's output belongs to, None for a figure, section, claims or report job."""
    m = _STUDY_OF_OUTPUT.search(output)
    return (m.group(1) or m.group(2)) if m else None


def per_study(jobs: list[dict]) -> dict:
    """{study: jobs, simulate_s (the simulate jobs' wall time x threads), other_s (its probe,
    air-entry, analysis and stages jobs), total_s}, the most expensive first."""
    out: dict = {}
    for j in jobs:
        study = study_of(j["output"])
        if study is None:
            continue
        row = out.setdefault(study, {"jobs": 0, "simulate_s": 0.0, "other_s": 0.0})
        row["jobs"] += 1
        row["simulate_s" if j["rule"] == "simulate" else "other_s"] += \
            (j["end"] - j["start"]).total_seconds() * j["threads"]
    for row in out.values():
        row["total_s"] = row["simulate_s"] + row["other_s"]
    return dict(sorted(out.items(), key=lambda kv: -kv[1]["total_s"]))


def profile(jobs: list[dict], cores: int, run_walls: dict | None = None) -> dict:
    """Per-rule totals and the idle cores of a run.

    Parameters
    ----------
    jobs : list of dict
        parse_log's jobs.
    cores : int
        The cores the run was given (--cores).
    run_walls : dict, optional
        Output path -> the simulation's own wall time [s] (a run file's ``wall_time_s``), for the
        simulate jobs' overhead.

    Returns
    -------
    dict
        wall_s (first start to last end), busy_core_s (job durations x threads), idle_core_s,
        idle_fraction, tail_s (from the last time all cores stopped being busy to the end) and
        tail_idle_core_s, rules ({rule: n, total_s, median_s}), and with run_walls
        simulate_overhead_median_s, simulate_overhead_total_s, simulate_overhead_n.
    """
    if not jobs:
        raise ValueError("profile: no finished job in the log")
    # One invocation after another (a job's "log": its index in the logs read): each invocation's
    # times count from its own first start, and its wall time follows the ones before it.
    spans, wall = [], 0.0
    for log in sorted({j.get("log", 0) for j in jobs}):
        part = [j for j in jobs if j.get("log", 0) == log]
        t0 = min(j["start"] for j in part)
        spans += [(wall + (j["start"] - t0).total_seconds(), wall + (j["end"] - t0).total_seconds(), j["threads"])
                  for j in part]
        wall = max(e for _, e, _ in spans)
    busy = sum((e - s) * t for s, e, t in spans)
    # Cores in use over time (a step function): the last moment all cores stopped being busy
    # (ends sort before starts at the same second, so a job that follows another at once is no gap).
    events = sorted([(s, t) for s, _, t in spans] + [(e, -t) for _, e, t in spans])
    used, last_full = 0, 0.0
    for time, delta in events:
        if used >= cores > used + delta:
            last_full = time
        used += delta
    tail_busy = sum((e - max(s, last_full)) * t for s, e, t in spans if e > last_full)
    tail = wall - last_full
    rules: dict = {}
    for j in jobs:
        rules.setdefault(j["rule"], []).append((j["end"] - j["start"]).total_seconds())
    out = {"n_jobs": len(jobs), "cores": cores, "wall_s": wall, "busy_core_s": busy,
           "idle_core_s": cores * wall - busy, "idle_fraction": 1 - busy / (cores * wall) if wall else 0.0,
           "tail_s": tail, "tail_idle_core_s": cores * tail - tail_busy,
           "rules": {r: {"n": len(d), "total_s": sum(d), "median_s": statistics.median(d)}
                     for r, d in sorted(rules.items(), key=lambda kv: -sum(kv[1]))},
           "studies": per_study(jobs)}
    if run_walls:
        over = [(j["end"] - j["start"]).total_seconds() - run_walls[j["output"]]
                for j in jobs if j["rule"] == "simulate" and j["output"] in run_walls]
        if over:
            out.update(simulate_overhead_median_s=statistics.median(over), simulate_overhead_total_s=sum(over),
                       simulate_overhead_n=len(over))
    return out


def run_walls_of(jobs: list[dict], root: Path) -> dict:
    """Output path -> wall_time_s of every simulate job's run file that exists under root."""
    import xarray as xr

    out = {}
    for j in jobs:
        path = root / j["output"]
        if j["rule"] == "simulate" and path.is_file():
            with xr.open_dataset(path, engine="netcdf4") as ds:
                out[j["output"]] = float(ds.attrs["wall_time_s"])
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m dlsm.workflow.profile", description=__doc__.splitlines()[0])
    p.add_argument("log", nargs="+", help="Snakemake logs (.snakemake/log/*.snakemake.log): one, or the "
                   "invocations of one resumed run in order")
    p.add_argument("--cores", type=int, required=True, help="the cores the run was given")
    p.add_argument("--root", default=".", help="the run directory (for the simulate jobs' run files)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    args = p.parse_args(argv)
    jobs = [{**j, "log": k} for k, log in enumerate(args.log) for j in parse_log(Path(log).read_text())]
    res = profile(jobs, args.cores, run_walls_of(jobs, Path(args.root)))
    if args.json:
        print(json.dumps(res))
    else:
        for key, value in res.items():
            if key not in ("rules", "studies"):
                print(f"{key:28s} {value:.6g}" if isinstance(value, float) else f"{key:28s} {value}")
        print(f"{'rule':28s} {'jobs':>5s} {'total s':>10s} {'median s':>9s}")
        for rule, r in res["rules"].items():
            print(f"{rule:28s} {r['n']:5d} {r['total_s']:10.0f} {r['median_s']:9.1f}")
        print(f"{'study':28s} {'jobs':>5s} {'simulate s':>10s} {'other s':>9s} {'total s':>9s}")
        for study, r in res["studies"].items():
            print(f"{study:28s} {r['jobs']:5d} {r['simulate_s']:10.0f} {r['other_s']:9.0f} {r['total_s']:9.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
