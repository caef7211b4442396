"""Command line: `dlsm run`, `dlsm bench`, `dlsm check`."""
from __future__ import annotations

import argparse
import json
import sys

from ._core import NumericalInstabilityError
from .atomic import OutputPathError, prepare_folder
from .errors import SceneError


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="dlsm", description="DLSM desiccation cracking simulator")
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run a scene and write one NetCDF file")
    r.add_argument("scene", help="scene YAML file")
    r.add_argument("-o", "--output", required=True, help="output NetCDF file")
    r.add_argument("--set", action="append", default=[], metavar="KEY.PATH=VALUE",
                   help="override a scene parameter (repeatable), e.g. --set solver.steps=2000")
    r.add_argument("--threads", type=int, default=None,
                   help="OpenMP threads (default: the scene's solver.threads, else 1, as the workflow runs; "
                        "any count gives the same bits)")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    c = sub.add_parser("check", help="validate a scene and print it with its defaults filled in")
    c.add_argument("scene")
    c.add_argument("--set", action="append", default=[], metavar="KEY.PATH=VALUE")
    sub.add_parser("keys", help="print the reference of every scene key (Markdown, docs/scene-keys.md)")
    b = sub.add_parser("bench", help="engine throughput on a 3D lattice (and a 2D DLSM plate)")
    b.add_argument("--json", action="store_true", help="print one JSON object")
    b.add_argument("--size", type=int, default=50, help="particles per cube side (default 50: 125,000)")
    b.add_argument("--steps", type=int, default=100)
    b.add_argument("--repeats", type=int, default=5)
    b.add_argument("--threads", type=int, default=None)
    b.add_argument("--lammps", action="store_true",
                   help="also time LAMMPS harmonic bonds on the same bond graph and threads (pip install 'dlsm[bench]')")
    b.add_argument("--analysis", action="store_true",
                   help="time the crack-network analysis of a 100,000-particle plate instead (one core)")
    return p


def _scene_with_overrides(path: str, sets: list[str]) -> dict:
    from .scene import parse_assignment, read_scene_file, set_path, validate_scene

    raw = read_scene_file(path)
    for text in sets:
        set_path(raw, *parse_assignment(text))
    return validate_scene(raw, place=f"scene file {path!r}" + (" with --set" if sets else ""))


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "run":
            from .api import run_scene

            if args.threads is not None and args.threads < 1:
                raise SceneError(f"--threads = {args.threads} is invalid: allowed >= 1")
            scene = _scene_with_overrides(args.scene, args.set)
            prepare_folder(args.output)  # a bad path fails now, before the run, in one line
            threads = args.threads or scene["solver"].get("threads") or 1
            ds = run_scene(scene, threads=threads, progress=not args.quiet, output=args.output)
            from dlsm.analysis.measure.run_metrics import run_summary

            print(f"wrote {args.output}: {run_summary(ds)}", file=sys.stderr)
        elif args.command == "check":
            import yaml

            from .soil_calibration import broken_ties

            scene = _scene_with_overrides(args.scene, args.set)
            print(yaml.safe_dump(scene.to_dict(), sort_keys=False))
            for why in broken_ties(scene):
                print(f"dlsm: warning: {why}", file=sys.stderr)
        elif args.command == "keys":
            from .scene_schema import markdown

            print(markdown(), end="")
        elif args.command == "bench":
            if args.analysis:
                from dlsm.analysis.measure.crack_network_bench import run_analysis_bench

                res = run_analysis_bench(repeats=args.repeats)
            else:
                from .studies.bench import run_bench

                res = run_bench(args.size, args.steps, args.repeats, args.threads, lammps=args.lammps)
            if args.json:
                print(json.dumps(res))
            else:
                for k, v in res.items():
                    print(f"{k:28s} {v}")
    except (SceneError, ValueError, NumericalInstabilityError, OutputPathError) as err:
        print(f"dlsm: error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("dlsm: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
