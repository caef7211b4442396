"""Scene description: load from YAML or a dict, fill numerical defaults, validate.

Every key, type, unit, range and default is in `dlsm.scene_schema`; this module applies that table
to a scene. A scene has the sections geometry, packing, material, drying, heterogeneity, restraint,
solver and output (SI units throughout: m, kg, s, Pa). Unknown keys at any depth are refused with a
"did you mean" suggestion. Every error names the parameter by its dotted path, its value and the
allowed range.
"""
from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

import yaml

from . import scene_schema as schema
from .errors import SceneError, bad
from .scene_schema import OPTIONAL, REQUIRED, Key, Section
from .suction_curve import residual_water


class _ReadOnly(dict):
    """A section of a validated scene: reads as a dict, refuses every change."""

    def _refuse(self, *args, **kwargs):
        raise TypeError("a validated scene is read-only: change a copy (copy.deepcopy(scene) or "
                        "scene.to_dict()) and validate it again (load_scene)")

    __setitem__ = __delitem__ = clear = pop = popitem = setdefault = update = __ior__ = _refuse

    def to_dict(self) -> dict:
        """A plain, mutable deep copy (no longer validated)."""
        return {k: v.to_dict() if isinstance(v, _ReadOnly) else copy.deepcopy(v) for k, v in self.items()}

    def __deepcopy__(self, memo):
        return self.to_dict()

    def __copy__(self):
        return dict(self)

    def __reduce__(self):
        return (_freeze, (self.to_dict(), type(self)))


class Scene(_ReadOnly):
    """A scene that passed validate_scene, defaults filled in: read-only, so `build` and
    `run_scene` take it as it is, without validating it again."""


def _freeze(node: dict, cls=None) -> _ReadOnly:
    """A read-only copy of ``node`` (a Scene unless ``cls`` says otherwise), its sections too."""
    def freeze(v):
        return _ReadOnly({k: freeze(x) for k, x in v.items()}) if isinstance(v, dict) else v

    return (cls or Scene)({k: freeze(v) for k, v in node.items()})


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


def load_scene(source: str | Path | dict) -> Scene:
    """Read a scene from a YAML file or a dict and return the validated, completed scene (a
    Scene is returned as it is: it was validated when it was made)."""
    if isinstance(source, Scene):
        return source
    if isinstance(source, dict):
        return validate_scene(copy.deepcopy(source))
    return validate_scene(read_scene_file(source), place=f"scene file {str(source)!r}")


def check_key(dotted: str, place: str) -> None:
    """Refuse a dotted key the schema does not know (with a suggestion)."""
    msg = schema.unknown_key_message(dotted, place)
    if msg is not None:
        raise SceneError(msg)


def set_path(scene: dict, dotted: str, value: Any, place: str = "--set") -> None:
    """Set scene['a']['b'] = value for dotted = 'a.b' (used by `--set` and sweeps); the key must
    be a scene parameter."""
    keys = dotted.split(".")
    if not all(keys):
        raise SceneError(f"{place}: key {dotted!r} is not a dotted path like solver.steps")
    check_key(dotted, place)
    node = scene
    for k in keys[:-1]:
        node = node.setdefault(k, {})
        if not isinstance(node, dict):
            raise SceneError(f"{place}: key {dotted!r}: {k!r} is not a section")
    node[keys[-1]] = value


def parse_assignment(text: str) -> tuple[str, Any]:
    """'solver.steps=2000' -> ('solver.steps', 2000), the value parsed as YAML."""
    if "=" not in text:
        raise SceneError(f"--set {text!r} must look like key.path=value")
    key, value = text.split("=", 1)
    return key.strip(), yaml.safe_load(value)


def _refuse_unknown(node: dict, section: Section, prefix: str, place: str) -> None:
    for name, value in node.items():
        path = f"{prefix}{name}"
        if name not in section.keys:
            raise SceneError(schema.unknown_key_message(path, place))
        entry = section.keys[name]
        if isinstance(entry, Section):
            if value is None:
                continue
            if not isinstance(value, dict):
                raise bad(path, value, "a mapping of parameters (" + ", ".join(entry.keys) + ")")
            _refuse_unknown(value, entry, path + ".", place)


def _merge_defaults(raw: dict) -> dict:
    scene = copy.deepcopy(raw)

    def fill(into: dict, section: Section, defaults: dict):
        for name, entry in section.keys.items():
            if isinstance(entry, Section):
                if into.get(name) is None:
                    if not entry.required:
                        continue  # an optional section stays absent
                    into[name] = {}
                fill(into[name], entry, defaults.get(name, {}))
            elif name in defaults:
                into.setdefault(name, copy.deepcopy(defaults[name]))

    fill(scene, schema.SCENE, schema.defaults())
    return scene


def _get(scene: dict, path: str):
    node: Any = scene
    for k in path.split("."):
        if not isinstance(node, dict) or k not in node or node[k] is None:
            return None
        node = node[k]
    return node


def _put(scene: dict, path: str, value) -> None:
    keys = path.split(".")
    node = scene
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = value


def _check(scene: dict, path: str, key: Key, required: bool):
    """Type and range of one key; returns the (normalised) value or None when absent."""
    v = _get(scene, path)
    if v is None:
        if required:
            raise SceneError(f"{path} is missing: it is a physical parameter and has no default")
        return None
    if key.kind == "text":
        if not isinstance(v, str):
            raise bad(path, v, "text")
        return v
    if key.kind == "choice" or (key.kind == "number_or_choice" and isinstance(v, str) and v in key.choices):
        if v not in key.choices:
            raise bad(path, v, key.range_text())
        return v
    if isinstance(v, str):  # YAML 1.1 reads 1.0e5 (no sign in the exponent) as a string
        try:
            v = float(v)
        except ValueError:
            raise bad(path, v, key.range_text()) from None
        _put(scene, path, v)
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise bad(path, v, key.range_text())
    if key.kind == "integer" and int(v) != v:
        raise bad(path, v, key.range_text())
    ok_lo = v > key.lo if key.lo_open else v >= key.lo
    ok_hi = v < key.hi if key.hi_open else v <= key.hi
    if not (ok_lo and ok_hi) or math.isnan(v):
        raise bad(path, v, key.range_text())
    v = int(v) if key.kind == "integer" else float(v)
    _put(scene, path, v)
    return v


def validate_scene(raw: dict, place: str = "scene") -> Scene:
    """Refuse unknown keys, fill numerical defaults and check every parameter; returns a new,
    read-only Scene."""
    if not isinstance(raw, dict):
        raise SceneError(f"{place} must be a mapping of sections")
    _refuse_unknown(raw, schema.SCENE, "", place)
    s = _merge_defaults(raw)
    has_drying = isinstance(s.get("drying"), dict)
    if s.get("drying", {}) is None:
        s.pop("drying")
    # Type and range of every key the table describes; REQUIRED keys of present sections must be
    # given (the drying section's keys only when it is present).
    optional = {path for path, entry in schema.walk() if isinstance(entry, Section) and not entry.required}
    for path, entry in schema.walk():
        if isinstance(entry, Section):
            continue
        parts = path.split(".")
        prefixes = [".".join(parts[:k]) for k in range(1, len(parts))]
        if any(p in optional and _get(s, p) is None for p in prefixes):
            continue  # a key of an optional section that is absent (no drying, no walls, ...)
        _check(s, path, entry, required=entry.default is REQUIRED)
    _cross_rules(s, has_drying)
    return _freeze(s)


# Poisson's ratios the irregular packing reaches with k_s >= 0, rounded down from its measured
# central-spring values (0.284-0.29 plane stress, 0.221 plane strain; docs/model.md, "Packings").
IRREGULAR_NU_MAX = {"plane_stress": 0.28, "plane_strain": 0.21}


def _cross_rules(s: dict, has_drying: bool) -> None:
    """The rules of scene_schema.CROSS_RULES."""
    g, mat = s["geometry"], s["material"]
    model, d = g["model"], g["spacing"]
    for k in ("length", "width") + (("thickness",) if model == "3d" else ()):
        if g[k] < d:
            raise bad(f"geometry.{k}", g[k], f">= geometry.spacing = {d}")
    form = mat.get("formulation")
    if model == "3d":
        if form not in (None, "3d"):
            raise bad("material.formulation", form, "3d for geometry.model = 3d")
        mat["formulation"] = "3d"
    elif form is None:
        raise SceneError("material.formulation is missing: geometry.model = 2d needs plane_stress or plane_strain")
    elif form == "3d":
        raise bad("material.formulation", form, "plane_stress or plane_strain for geometry.model = 2d")
    nu_max = 1 / 3 if mat["formulation"] == "plane_stress" else 0.25
    if mat["nu"] > nu_max:
        raise bad("material.nu", mat["nu"], f"(-1, {nu_max:g}] for material.formulation = {mat['formulation']}")
    if mat["failure_law"] == "softening":
        for k in ("tensile_strength", "fracture_energy"):
            if mat.get(k) is None:
                raise SceneError(f"material.{k} is missing: material.failure_law = softening needs it")
    elif mat.get("fracture_energy") is not None:
        raise SceneError("material.fracture_energy is set but material.failure_law is brittle: "
                         "set material.failure_law: softening to use it")
    if has_drying:
        if mat.get("air_entry_stress") is None:
            raise SceneError("material.air_entry_stress is missing: it is a physical parameter and has no default")
        dry = s["drying"]
        if dry["w_final"] > dry["w0"]:
            raise bad("drying.w_final", dry["w_final"], f"[0, {dry['w0']:g}] (at most drying.w0)")
        fld = dry.get("field")
        if isinstance(fld, dict):
            if not dry["w_final"] < dry["w0"]:
                raise bad("drying.w_final", dry["w_final"], f"[0, {dry['w0']:g}) with drying.field (w0 - w_final "
                          "scales the shrinkage of each particle's water content)")
    if s["heterogeneity"]["suction"] == "retention_curve":
        if not has_drying:
            raise bad("heterogeneity.suction", "retention_curve", "shrinkage without a drying section (the "
                      "curve is the suction of drying water bonds)")
        dry = s["drying"]
        if not dry["w_final"] < dry["w0"]:
            raise bad("drying.w_final", dry["w_final"], f"[0, {dry['w0']:g}) with heterogeneity.suction = "
                      "retention_curve (the curve is saturated at w0 and drains over the drying)")
        residual_water(s)  # refuses a w_r outside [0, w_final), naming the key
    pk = s["packing"]
    if pk["kind"] == "irregular":
        if model != "2d":
            raise bad("packing.kind", pk["kind"], "regular for geometry.model = 3d (irregular is 2d only)")
        if mat["failure_law"] == "softening":
            raise bad("material.failure_law", "softening", "brittle for packing.kind = irregular (the "
                      "softening strain that gives G_f is derived for the regular lattices)")
        nu_irregular = IRREGULAR_NU_MAX[mat["formulation"]]
        if mat["nu"] > nu_irregular:
            raise bad("material.nu", mat["nu"], f"(-1, {nu_irregular:g}] for packing.kind = irregular in "
                      f"{mat['formulation']} (its central springs reach about {nu_irregular + 0.01:g}; a "
                      "higher nu would need k_s < 0)")
        if pk["jitter"] != 0.0:
            raise bad("packing.jitter", pk["jitter"], "0 for packing.kind = irregular (its positions are random already)")
    base = s["restraint"].get("base")
    if isinstance(base, dict) and base.get("friction") and base.get("region") != "notches":
        raise bad("restraint.base.friction", "set", "only with restraint.base.region = notches (the floor "
                  "between the notches; other regions set their own stiffness and strength)")
    if isinstance(base, dict) and base.get("region") == "notches":
        for k in ("notch_spacing", "notch_width"):
            if base.get(k) is None:
                raise SceneError(f"restraint.base.{k} is missing: restraint.base.region = notches needs it")
