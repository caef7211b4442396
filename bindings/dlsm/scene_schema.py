"""The one description of a scene: every section and key, its type, unit, allowed range and default.

Everything else derives from this table: validation (`dlsm.scene.validate_scene`), the refusal of
unknown keys with a "did you mean" suggestion, `dlsm check`, the key reference
`docs/scene-keys.md` (`dlsm keys > docs/scene-keys.md`, kept equal by a test) and
the scene keys a workflow study may `set:`, `sweep:` or `table:` (`dlsm.workflow.config`).

Physical parameters never get defaults; numerical knobs (time-step safety, damping, duration in
steps, output sampling) do, here and nowhere else (the C++ engine takes every value explicitly).
Rules that tie keys together (nu's upper limit depends on the formulation, notch keys are needed
only for notched bases, ...) are listed in `CROSS_RULES` and checked in `dlsm.scene`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from .errors import closest, suggestion

REQUIRED = object()  # no default: the scene must give it (a physical parameter)
OPTIONAL = object()  # no default: absent means "not used" (e.g. no tensile strength, no failure)


@dataclass(frozen=True)
class Key:
    """One scene key. kind: number, integer, choice, text, number_or_choice."""

    kind: str
    doc: str
    unit: str = "-"
    default: Any = REQUIRED
    lo: float = -math.inf
    hi: float = math.inf
    lo_open: bool = True
    hi_open: bool = True
    choices: tuple = ()

    def range_text(self) -> str:
        if self.kind == "choice":
            return "one of " + ", ".join(map(str, self.choices))
        if self.kind == "text":
            return "text"
        lo = "-inf" if self.lo == -math.inf else f"{self.lo:g}"
        hi = "inf" if self.hi == math.inf else f"{self.hi:g}"
        num = f"{'(' if self.lo_open else '['}{lo}, {hi}{')' if self.hi_open else ']'}"
        if self.kind == "integer":
            num = "an integer in " + num
        if self.kind == "number_or_choice":
            return num + " or one of " + ", ".join(self.choices)
        return num

    def default_text(self) -> str:
        if self.default is REQUIRED:
            return "required"
        if self.default is OPTIONAL:
            return "optional"
        return repr(self.default)


@dataclass(frozen=True)
class Section:
    doc: str
    keys: dict = field(default_factory=dict)   # name -> Key or Section
    required: bool = True                       # False: the whole section may be absent


SEED = 2**63

SCENE = Section("a scene", {
    "name": Key("text", "label of the scene (used in progress bars and file attributes)", default=OPTIONAL),
    "description": Key("text", "free text", default=OPTIONAL),
    "source": Key("text", "where the scene comes from (paper figure, file)", default=OPTIONAL),
    "seed": Key("integer", "seed of every random choice not seeded on its own (packing: 2 x seed, weak bonds: 2 x seed + 1)",
                default=0, lo=0, hi=SEED, lo_open=False),
    "geometry": Section("the body and its lattice", {
        "model": Key("choice", "3d: simple cubic lattice; 2d: hexagonal plan view of a layer", choices=("2d", "3d")),
        "length": Key("number", "extent along x", "m", lo=0, hi=100),
        "width": Key("number", "extent along y", "m", lo=0, hi=100),
        "thickness": Key("number", "extent along z (2d: the layer thickness, sets particle volume)", "m", lo=0, hi=100),
        "spacing": Key("number", "particle spacing d (the lattice constant)", "m", lo=0, hi=1),
    }),
    "packing": Section("the particle positions: a regular lattice (jittered) or an irregular packing", {
        "kind": Key("choice", "regular: the hexagonal (2d) or cubic (3d) lattice; irregular (2d only): "
                    "Poisson-disk particles bonded to their Delaunay neighbours, no preferred bond "
                    "direction (dlsm.packing; its elastic constants are measured by the patch test)",
                    default="regular", choices=("regular", "irregular")),
        "jitter": Key("number", "random displacement of each particle, in units of d", "d",
                      default=0.0, lo=0, hi=0.5, lo_open=False),
        "seed": Key("integer", "seed of the jitter or of the irregular packing (default: 2 x scene seed)", default=OPTIONAL,
                    lo=0, hi=SEED, lo_open=False),
    }),
    "material": Section("elastic and strength constants of the soil", {
        "E": Key("number", "Young's modulus (calibrated: see config/README.md)", "Pa", lo=0),
        "nu": Key("number", "Poisson's ratio; at most 1/4 (3d, plane strain) or 1/3 (plane stress), "
                  "where the shear stiffness k_s reaches 0", lo=-1, hi=1 / 3, hi_open=False),
        "density": Key("number", "bulk density", "kg/m^3", lo=0),
        "formulation": Key("choice", "2d: plane_stress or plane_strain (required); 3d: 3d (the default)",
                           default=OPTIONAL, choices=("3d", "plane_stress", "plane_strain")),
        "air_entry_stress": Key("number", "sigma_s*: suction stress of air entry (eq 12); required with drying",
                                "Pa", default=OPTIONAL, lo=0),
        "tensile_strength": Key("number", "sigma_t*: tensile strength of a spring (eq 13); absent: springs never fail",
                                "Pa", default=OPTIONAL, lo=0),
        "failure_law": Key("choice", "what a spring does past its tensile strength: brittle (the paper, eq 13: it "
                           "breaks at once) or softening (its tension falls linearly to 0, dissipating "
                           "material.fracture_energy per crack area whatever the spacing; docs/model.md)",
                           default="brittle", choices=("brittle", "softening")),
        "fracture_energy": Key("number", "G_f: energy dissipated per unit crack area by the softening law; "
                               "required with failure_law softening", "J/m^2", default=OPTIONAL, lo=0),
    }),
    "drying": Section("the drying law (eqs 5, 6, 14); absent: no drying, no water bonds", {
        "law": Key("choice", "shrinkage against time: exponential (eq 5) or linear (eq 6)",
                   choices=("exponential", "linear")),
        "eps_v_final": Key("number", "volumetric shrinkage at the end of drying", lo=0, hi=1),
        "a": Key("number_or_choice", "exponent of eq 5: exact = -ln(1 - eps_v_final / 3) (eq 14), "
                 "paper = eps_v_final / 3, or a number", default="exact", lo=0, hi=1,
                 choices=("exact", "paper")),
        "w0": Key("number", "initial water content", lo=0, hi=10),
        "w_final": Key("number", "water content at the end of drying (at most w0)", lo=0, hi=10, lo_open=False),
        "field": Section("water content as a field (dlsm.drying_field; docs/model.md, \"Drying as a process\"): "
                         "moisture diffuses between particles and evaporates at exposed surfaces, and each "
                         "particle shrinks by the drying law at its own w; absent: the whole body dries at once "
                         "(the paper)", {
            "diffusivity": Key("number", "moisture diffusivity D (constant)", "m^2/s", lo=0, hi=1e-3,
                               lo_open=False),
            "evaporation_rate": Key("number", "evaporation rate E0 at an exposed surface, as a depth of liquid "
                                    "water per time", "m/s", lo=0, hi=1e-3),
            "evaporation_law": Key("choice", "constant: E = E0 (the constant-rate stage); linear: E = E0 (w - w_f) "
                                   "/ (w0 - w_f), an exchange with the air that stops at drying.w_final",
                                   default="linear", choices=("linear", "constant")),
            "duration": Key("number", "physical drying time T that the drying clock's tau stands for", "s",
                            lo=0, hi=1e9),
            "exposed": Key("choice", "drying surfaces: top (3d: the top face; 2d plan view: the whole plan area, "
                           "the layer's depth average), sides (the four side faces: a mould opened), "
                           "or top_and_sides; there is no none: crack faces open only after a crack, which "
                           "a body that cannot dry never makes", default="top",
                           choices=("top", "sides", "top_and_sides")),
            "crack_faces": Key("choice", "a failed spring's two ends become drying surfaces (area V / l0)",
                               default=False, choices=(False, True)),
            "updates": Key("integer", "implicit diffusion steps over the drying (eps_s interpolated between them)",
                           default=200, lo=1, hi=1e6, lo_open=False),
        }, required=False),
    }, required=False),
    "heterogeneity": Section("weak water bonds (the paper's random ratio)", {
        "random_ratio": Key("number", "r: fraction of weak water bonds", default=0.0, lo=0, hi=1,
                            lo_open=False, hi_open=False),
        "kappa": Key("number", "weak bonds reach air entry at kappa sigma_s*", default=1.0, lo=0, hi=1,
                     hi_open=False),
        "correlation_length": Key("number", "correlation length of the random field the weak bonds are "
                                  "drawn from (dlsm.weak_bonds); 0: the paper's bond-scale white noise", "m",
                                  default=0.0, lo=0, hi=10, lo_open=False),
        "air_entry": Key("choice", "how water bonds' air-entry values are drawn: two_valued (the paper: the "
                         "fraction random_ratio at kappa sigma_s*, the rest at sigma_s*) or van_genuchten (each "
                         "bond's own value from the pore-size distribution of a van Genuchten retention curve, "
                         "median sigma_s*; random_ratio and kappa unused; dlsm.air_entry)",
                         default="two_valued", choices=("two_valued", "van_genuchten")),
        "van_genuchten_n": Key("number", "shape n of the retention curve S_e = (1 + (alpha psi)^n)^-(1 - 1/n) "
                               "(air_entry van_genuchten, suction retention_curve); 1.37: Carsel and Parrish "
                               "(1988), silt", default=1.37, lo=1, hi=10),
        "suction": Key("choice", "the suction strain the air-entry test (eqs 10-12) reads: shrinkage (the paper: "
                       "eps_s, eq 9a's suction) or retention_curve (the van Genuchten curve's suction at each "
                       "particle's own water content, median sigma_s* / E; the force stays eq 9a; "
                       "dlsm.suction_curve)", default="shrinkage", choices=("shrinkage", "retention_curve")),
        "residual_water": Key("number_or_choice", "w_r of the retention curve, S_e = (w - w_r) / (w0 - w_r) "
                              "(suction retention_curve): a water content below drying.w_final, or air_entry: "
                              "the curve's median pore drains at the calibrated bulk air entry, w_r = 2 w_ae - w0",
                              default="air_entry", lo=0, hi=10, lo_open=False, choices=("air_entry",)),
        "seed": Key("integer", "seed of the weak-bond choice (default: 2 x scene seed + 1)",
                    default=OPTIONAL, lo=0, hi=SEED, lo_open=False),
    }),
    "restraint": Section("springs to the base and the mould walls; {} for a free body", {
        "base": Section("springs to the base under the body", {
            "region": Key("choice", "which particles: none, all, the two ends, or notches",
                          choices=("none", "all", "notches", "ends")),
            "components": Key("choice", "x: along the length only (notches the soil slides along); xy: in plane",
                              default="xy", choices=("x", "xy")),
            "notch_spacing": Key("number", "distance between notch centres (region notches)", "m",
                                 default=OPTIONAL, lo=0),
            "notch_width": Key("number", "width of a notch (region notches)", "m", default=OPTIONAL, lo=0),
            "stiffness": Key("number", "spring stiffness per unit plan area", "Pa/m", lo=0, lo_open=False),
            "strength": Key("number", "shear strength per unit plan area", "Pa", lo=0, lo_open=False,
                            hi_open=False),
            "friction": Section("the floor between the notches (region notches only): elastic-plastic springs "
                                "in the plane, the soil's friction and adhesion on the mould's floor; absent: "
                                "the soil slides freely between the notches", {
                "stiffness": Key("number", "spring stiffness per unit plan area", "Pa/m", lo=0, lo_open=False),
                "strength": Key("number", "shear strength (friction plus adhesion) per unit plan area", "Pa",
                                lo=0, lo_open=False, hi_open=False),
            }, required=False),
        }, required=False),
        "walls": Section("springs to the four mould walls (they win over the base)", {
            "stiffness": Key("number", "spring stiffness per unit wall contact area", "Pa/m", lo=0, lo_open=False),
            "strength": Key("number", "adhesion strength per unit wall contact area", "Pa", lo=0,
                            lo_open=False, hi_open=False),
        }, required=False),
    }),
    "solver": Section("time integration (numerical knobs: every key has a default)", {
        "steps": Key("integer", "drying duration tau in time steps (pseudo-time); ignored when tau_periods is set",
                     default=20000, lo=0, hi=1e10),
        "relax_steps": Key("integer", "steps after the drying, the drying held; ignored when relax_periods is set",
                           default=0, lo=0, hi=1e10, lo_open=False),
        "tau_periods": Key("number", "drying duration tau in fundamental periods T1 = 2 L / c of the longest side",
                           "T1", default=None, lo=0, hi=1e6),
        "relax_periods": Key("number", "relaxation after the drying in T1", "T1", default=None, lo=0, hi=1e6,
                             lo_open=False),
        "hold_periods": Key("number", "hold the drying this long after each spring failure", "T1",
                            default=0.0, lo=0, hi=1e3, lo_open=False),
        "dt_safety": Key("number", "time step as a fraction of the stability limit 2 / omega_max",
                         default=0.5, lo=0, hi=1, hi_open=False),
        "dt": Key("number", "explicit time step (null: dt_safety x the limit)", "s", default=None, lo=0),
        "damping_ratio": Key("number", "mass-proportional damping, fraction of critical for the fundamental mode",
                             default=0.5, lo=0, hi=100, lo_open=False),
        "threads": Key("integer", "OpenMP threads (null: all cores); never changes the result",
                       default=None, lo=1, hi=1024, lo_open=False),
    }),
    "output": Section("what the run stores", {
        "samples": Key("integer", "number of diagnostic samples over the run", default=100, lo=1, hi=1e6,
                       lo_open=False),
        "frames": Key("integer", "number of displacement frames stored (first and last included)",
                      default=2, lo=1, hi=1000, lo_open=False),
        "frame_dtype": Key("choice", "precision of the stored frames (the engine computes in float64)",
                           default="float32", choices=("float32", "float64")),
    }),
})

CROSS_RULES = (
    "geometry.length, width (and thickness in 3d) are at least geometry.spacing",
    "material.formulation is required in 2d (plane_stress or plane_strain) and must be 3d (or absent) in 3d",
    "material.nu is at most 1/3 for plane_stress and at most 1/4 otherwise (k_s >= 0)",
    "with a drying section: material.air_entry_stress is required and drying.w_final <= drying.w0",
    "drying.field needs drying.w_final < drying.w0",
    "heterogeneity.suction = retention_curve needs a drying section, drying.w_final < drying.w0 and "
    "heterogeneity.residual_water in [0, drying.w_final)",
    "material.failure_law = softening needs material.tensile_strength and material.fracture_energy "
    "(and geometry.spacing below the snap-back limit the error names); fracture_energy is refused with brittle",
    "restraint.base.notch_spacing and notch_width are required when restraint.base.region is notches",
    "restraint.base.friction only with restraint.base.region = notches",
    "packing.kind = irregular: geometry.model 2d, packing.jitter 0, material.failure_law brittle, and "
    "material.nu at most 0.28 (plane_stress) or 0.21 (plane_strain), below the packing's central-spring "
    "limit (the patch test at build refuses a nu above the sample's own limit)",
)


def walk(section: Section = SCENE, prefix: str = ""):
    """(dotted path, Key or Section) of every entry, depth first, in the table's order."""
    for name, entry in section.keys.items():
        path = f"{prefix}{name}"
        yield path, entry
        if isinstance(entry, Section):
            yield from walk(entry, path + ".")


def key_paths() -> list[str]:
    """Dotted paths of every settable key (sections excluded)."""
    return [p for p, e in walk() if isinstance(e, Key)]


def lookup(path: str):
    """The Key or Section at a dotted path, or None."""
    node: Any = SCENE
    for part in path.split("."):
        if not isinstance(node, Section) or part not in node.keys:
            return None
        node = node.keys[part]
    return node


def unknown_key_message(path: str, place: str) -> str | None:
    """None when `path` is a known scene key; else why not, with a suggestion. place: where the
    key was written (a file, --set, a study's set:)."""
    parts = path.split(".")
    node: Any = SCENE
    for depth, part in enumerate(parts):
        here = ".".join(parts[:depth])
        if not isinstance(node, Section):
            return f"{place}: {path!r}: {here!r} is a parameter, not a section"
        if part not in node.keys:
            within = f"section {here!r}" if here else "a scene"
            known = ", ".join(node.keys)
            full = ".".join(parts[: depth + 1])
            # A full-path suggestion catches a key given in the wrong section too.
            elsewhere = [p for p in key_paths() if p.split(".")[-1] == part]  # right key, wrong section
            close = closest(part, node.keys)
            if elsewhere:
                hint = f" (did you mean {elsewhere[0]!r}?)"
            elif close:
                hint = f" (did you mean {'.'.join(parts[:depth] + [close])!r}?)"
            else:
                hint = suggestion(full, key_paths())
            return f"{place}: unknown key {full!r}{hint}; {within} has: {known}"
        node = node.keys[part]
    if isinstance(node, Section):
        return f"{place}: {path!r} is a section, not a parameter"
    return None


def defaults() -> dict:
    """The numerical defaults as a nested dict (keys with a default value only; optional sections
    too, applied only when a scene has them)."""
    out: dict = {}

    def fill(section: Section, into: dict):
        for name, entry in section.keys.items():
            if isinstance(entry, Section):
                fill(entry, into.setdefault(name, {}))
            elif entry.default is not REQUIRED and entry.default is not OPTIONAL:
                into[name] = entry.default

    fill(SCENE, out)
    return out


def markdown() -> str:
    """The key reference (docs/scene-keys.md), generated from this table."""
    lines = ["# Scene keys", "",
             "Generated from `bindings/dlsm/scene_schema.py` (`dlsm keys > docs/scene-keys.md`);"
             " a test keeps the two equal. Units are SI. `required`: a physical parameter with no default;"
             " `optional`: absent means the feature is not used or takes the value the meaning gives. Unknown keys are refused with a suggestion.", ""]
    for path, entry in walk():
        if isinstance(entry, Section):
            lines += [f"## `{path}`" + ("" if entry.required else " (optional section)"), "", entry.doc, ""]
            if any(isinstance(e, Key) for e in entry.keys.values()):
                lines += ["| key | unit | allowed | default | meaning |", "|---|---|---|---|---|"]
            else:  # a section of sections: no key of its own, so no (empty) table
                lines += ["Its sections: " + ", ".join(f"`{path}.{n}`" for n in entry.keys) + ".", ""]
            continue
        if "." not in path:
            continue  # top-level keys: table below
        lines.append(f"| `{path}` | {entry.unit} | {entry.range_text()} | {entry.default_text()} | {entry.doc} |")
    lines += ["", "## Top-level keys", "", "| key | allowed | default | meaning |", "|---|---|---|---|"]
    for name, entry in SCENE.keys.items():
        if isinstance(entry, Key):
            lines.append(f"| `{name}` | {entry.range_text()} | {entry.default_text()} | {entry.doc} |")
    lines += ["", "## Rules between keys", ""] + [f"- {r}" for r in CROSS_RULES] + [""]
    # Section tables must be separated by a blank line after their rows.
    text = "\n".join(lines)
    return text.replace("|\n## ", "|\n\n## ")
