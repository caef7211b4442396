"""Scene description: load from YAML or a dict, fill numerical defaults, validate.

A scene has the sections geometry, packing, material, drying, heterogeneity, restraint, solver and
output (SI units throughout: m, kg, s, Pa). Physical parameters never get defaults; numerical knobs
(time-step safety, damping, number of steps, output sampling) do. Every error names the parameter
by its dotted path, its value and the allowed range.
"""
from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

import yaml

from .errors import SceneError, bad

# Numerical knobs only: the defaults a researcher would not need to think about.
NUMERICAL_DEFAULTS: dict[str, Any] = {
    "packing": {"jitter": 0.0},
    "heterogeneity": {"random_ratio": 0.0, "kappa": 1.0},
    "solver": {
        "steps": 20000,        # drying duration tau in time steps (pseudo-time)
        "relax_steps": 0,      # steps after tau with the drying held
        "tau_periods": None,   # tau in fundamental periods T1 = 2 L / c (overrides steps)
        "relax_periods": None, # relaxation in T1 (overrides relax_steps)
        "hold_periods": 0.0,   # hold the drying this long (in T1) after each spring failure
        "dt_safety": 0.5,      # fraction of the stability limit 2/omega_max
        "dt": None,            # explicit step [s]; None = dt_safety x limit
        "damping_ratio": 0.5,  # fraction of critical damping of the fundamental mode
        "threads": None,
    },
    "output": {"samples": 100, "frames": 2, "frame_dtype": "float32"},
    "restraint": {},
    "seed": 0,
}

MODELS = ("2d", "3d")
FORMULATIONS = ("3d", "plane_stress", "plane_strain")
LAWS = ("exponential", "linear")
REGIONS = ("none", "all", "notches", "ends")


def read_scene_file(source: str | Path) -> dict:
    """The raw (unvalidated) scene of a YAML file, with clear errors for a missing or bad file."""
    path = Path(source)
    if not path.is_file():
        raise SceneError(f"scene file {str(path)!r} does not exist")
    try:
        raw = yaml.safe_load(path.read_text())
    except yaml.YAMLError as err:
        raise SceneError(f"scene file {str(path)!r} is not valid YAML: {err}") from None
    if not isinstance(raw, dict):
        raise SceneError(f"scene file {str(path)!r} must hold a mapping of sections")
    return raw


def load_scene(source: str | Path | dict) -> dict:
    """Read a scene from a YAML file or a dict and return the validated, completed scene."""
    raw = copy.deepcopy(source) if isinstance(source, dict) else read_scene_file(source)
    return validate_scene(raw)


def set_path(scene: dict, dotted: str, value: Any) -> None:
    """Set scene['a']['b'] = value for dotted = 'a.b' (used by `--set` and sweeps)."""
    keys = dotted.split(".")
    if not all(keys):
        raise SceneError(f"--set key {dotted!r} is not a dotted path like solver.steps")
    node = scene
    for k in keys[:-1]:
        node = node.setdefault(k, {})
        if not isinstance(node, dict):
            raise SceneError(f"--set key {dotted!r}: {k!r} is not a section")
    node[keys[-1]] = value


def parse_assignment(text: str) -> tuple[str, Any]:
    """'solver.steps=2000' -> ('solver.steps', 2000), the value parsed as YAML."""
    if "=" not in text:
        raise SceneError(f"--set {text!r} must look like key.path=value")
    key, value = text.split("=", 1)
    return key.strip(), yaml.safe_load(value)


def _merge_defaults(raw: dict) -> dict:
    scene = copy.deepcopy(raw)
    for key, default in NUMERICAL_DEFAULTS.items():
        if isinstance(default, dict):
            section = scene.setdefault(key, {})
            if not isinstance(section, dict):
                raise bad(key, section, "a mapping of parameters")
            for k, v in default.items():
                section.setdefault(k, v)
        else:
            scene.setdefault(key, default)
    return scene


def _get(scene: dict, path: str, required: bool = True):
    node: Any = scene
    for k in path.split("."):
        if not isinstance(node, dict) or k not in node or node[k] is None:
            if required:
                raise SceneError(f"{path} is missing: it is a physical parameter and has no default")
            return None
        node = node[k]
    return node


def _put(scene: dict, path: str, value) -> None:
    keys = path.split(".")
    node = scene
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = value


def _number(scene, path, lo=-math.inf, hi=math.inf, lo_open=True, hi_open=True, required=True,
            integer=False):
    v = _get(scene, path, required)
    if v is None:
        return None
    if isinstance(v, str):  # YAML 1.1 reads 1.0e5 (no sign in the exponent) as a string
        try:
            v = float(v)
        except ValueError:
            raise bad(path, v, "a number") from None
        _put(scene, path, v)
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise bad(path, v, "a number")
    if integer and int(v) != v:
        raise bad(path, v, "an integer")
    ok_lo = v > lo if lo_open else v >= lo
    ok_hi = v < hi if hi_open else v <= hi
    if not (ok_lo and ok_hi) or math.isnan(v):
        rng = f"{'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}"
        raise bad(path, v, rng)
    return int(v) if integer else float(v)


def _choice(scene, path, options, required=True):
    v = _get(scene, path, required)
    if v is None:
        return None
    if v not in options:
        raise bad(path, v, "one of " + ", ".join(map(str, options)))
    return v


KNOWN = {
    "name", "description", "seed", "geometry", "packing", "material", "drying", "heterogeneity",
    "restraint", "solver", "output", "source",
}


def validate_scene(raw: dict) -> dict:
    """Fill numerical defaults and check every parameter; returns a new dict."""
    unknown = set(raw) - KNOWN
    if unknown:
        raise bad(sorted(unknown)[0], raw[sorted(unknown)[0]], "a section among " + ", ".join(sorted(KNOWN)))
    s = _merge_defaults(raw)
    _number(s, "seed", 0, 2**63, lo_open=False, integer=True)
    model = _choice(s, "geometry.model", MODELS)
    _number(s, "geometry.length", 0, 100)
    _number(s, "geometry.width", 0, 100)
    _number(s, "geometry.thickness", 0, 100)
    d = _number(s, "geometry.spacing", 0, 1)
    for k in ("length", "width") + (("thickness",) if model == "3d" else ()):
        if s["geometry"][k] < d:
            raise bad(f"geometry.{k}", s["geometry"][k], f">= geometry.spacing = {d}")
    _number(s, "packing.jitter", 0, 0.5, lo_open=False)
    _number(s, "packing.seed", 0, 2**63, lo_open=False, required=False, integer=True)

    _number(s, "material.E", 0, math.inf)
    _number(s, "material.density", 0, math.inf)
    form = _choice(s, "material.formulation", FORMULATIONS, required=model == "2d")
    if model == "3d":
        if form not in (None, "3d"):
            raise bad("material.formulation", form, "3d for geometry.model = 3d")
        s["material"]["formulation"] = "3d"
    elif form == "3d":
        raise bad("material.formulation", form, "plane_stress or plane_strain for geometry.model = 2d")
    nu_max = 1 / 3 if s["material"]["formulation"] == "plane_stress" else 0.25
    _number(s, "material.nu", -1, nu_max, hi_open=False)
    drying = s.get("drying")
    if drying is not None:
        _choice(s, "drying.law", LAWS)
        _number(s, "drying.eps_v_final", 0, 1)
        a = _get(s, "drying.a", required=False)
        if a is None or a == "exact":
            s["drying"]["a"] = "exact"
        elif a != "paper":
            _number(s, "drying.a", 0, 1)
        w0 = _number(s, "drying.w0", 0, 10)
        _number(s, "drying.w_final", 0, w0, lo_open=False)
        _number(s, "material.air_entry_stress", 0, math.inf)
        _number(s, "heterogeneity.random_ratio", 0, 1, lo_open=False, hi_open=False)
        _number(s, "heterogeneity.kappa", 0, 1, hi_open=False)
        _number(s, "heterogeneity.seed", 0, 2**63, lo_open=False, required=False, integer=True)
    _number(s, "material.tensile_strength", 0, math.inf, required=False)

    for part in ("base", "walls"):
        r = s["restraint"].get(part)
        if r is None:
            continue
        if not isinstance(r, dict):
            raise bad(f"restraint.{part}", r, "a mapping with stiffness, strength, region")
        _number(s, f"restraint.{part}.stiffness", 0, math.inf, lo_open=False)
        _number(s, f"restraint.{part}.strength", 0, math.inf, lo_open=False, hi_open=False)
        if part == "base":
            _choice(s, "restraint.base.components", ("x", "xy"), required=False)
            region = _choice(s, "restraint.base.region", REGIONS)
            if region == "notches":
                _number(s, "restraint.base.notch_spacing", 0, math.inf)
                _number(s, "restraint.base.notch_width", 0, math.inf)
    _number(s, "solver.steps", 0, 1e10, integer=True)
    _number(s, "solver.relax_steps", 0, 1e10, lo_open=False, integer=True)
    _number(s, "solver.tau_periods", 0, 1e6, required=False)
    _number(s, "solver.relax_periods", 0, 1e6, lo_open=False, required=False)
    _number(s, "solver.hold_periods", 0, 1e3, lo_open=False)
    _number(s, "solver.dt_safety", 0, 1, hi_open=False)
    _number(s, "solver.dt", 0, math.inf, required=False)
    _number(s, "solver.damping_ratio", 0, 100, lo_open=False)
    _number(s, "solver.threads", 1, 1024, lo_open=False, required=False, integer=True)
    _number(s, "output.samples", 1, 1e6, lo_open=False, integer=True)
    _number(s, "output.frames", 1, 1000, lo_open=False, integer=True)
    _choice(s, "output.frame_dtype", ("float32", "float64"))
    return s
