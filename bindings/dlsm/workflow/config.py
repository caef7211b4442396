"""The workflow config: checks beyond its JSON schema, and the settings of each study.

The JSON schema (config/schemas/config.schema.yaml) checks the workflow's own keys. The scene keys
a study writes (`numerics:`, a study's `set:`, `sweep:` and `table:`) are checked here against the
scene schema (dlsm.scene_schema), so a typo refuses the whole workflow before anything runs,
naming the key, where it was written and the closest known key.

`numerics:` states the crack studies' numerical scheme once; it is merged into every study
(the study's `set:` and swept values win), so 14 studies do not repeat the same four settings.
"""
from __future__ import annotations

from pathlib import Path

import jsonschema
import yaml

from .. import scene_schema
from ..errors import SceneError, suggestion

#: The workflow config's keys, besides the blocks the report's sections own (section_blocks).
TOP_LEVEL = ("results", "figures", "report", "threads", "calibration", "numerics", "crack_network", "studies",
             "only_studies", "paper", "controls", "claims", "convergence", "orientation", "particle_size",
             "boundary_conditions", "thickness_series", "scene_controls", "experiments", "extra", "speed_error",
             "report_sections", "replication")
STUDY_KEYS = ("scene", "seeds", "set", "sweep", "table")
SCHEMA_FILE = "config/schemas/config.schema.yaml"


def section_blocks() -> dict[str, dict]:
    """{config key: JSON schema} of the blocks the report's sections own
    (dlsm.analysis.present.sections, where a section is registered with its block's schema)."""
    from dlsm.analysis.present.sections import owned_block_schemas

    owned = owned_block_schemas()
    clash = sorted(set(owned) & set(TOP_LEVEL))
    if clash:  # its pruning and schema are the workflow's own
        raise SceneError(f"report sections: the block(s) {', '.join(clash)} belong to the workflow config, "
                         "not to a section's registration")
    return owned


def config_schema(root: str | Path = ".") -> dict:
    """The workflow config's JSON schema, with the scene keys a study may set taken from the scene
    schema and the sections' blocks from their registrations (so none can drift apart)."""
    schema = yaml.safe_load((Path(root) / SCHEMA_FILE).read_text())
    schema["properties"].update(section_blocks())
    scene_keys = {"enum": scene_schema.key_paths()}
    schema["properties"]["numerics"]["propertyNames"] = scene_keys
    study = schema["properties"]["studies"]["additionalProperties"]["properties"]
    study["set"]["propertyNames"] = scene_keys
    study["sweep"]["propertyNames"] = scene_keys
    study["table"]["items"]["propertyNames"] = scene_keys
    return schema


def _scene_keys(keys, place: str) -> None:
    for key in keys:
        msg = scene_schema.unknown_key_message(str(key), place)
        if msg is not None:
            raise SceneError(msg)


def active_studies(config: dict) -> dict:
    """The studies the workflow runs: all of `studies`, or those named in `only_studies` (a
    reduced config such as ci.yaml merges into the full one and names what it keeps)."""
    studies = config["studies"]
    only = config.get("only_studies")
    if only is None:
        return dict(studies)
    return {name: studies[name] for name in only}


def check_config(config: dict, root: str | Path = ".") -> None:
    """Refuse unknown keys anywhere in the workflow config, with a suggestion (SceneError), then
    check it against its JSON schema (jsonschema.ValidationError)."""
    known = (*TOP_LEVEL, *section_blocks())
    for key in config:
        if key not in known:
            raise SceneError(f"workflow config: unknown key {key!r}{suggestion(key, known)}; "
                             f"known: {', '.join(known)}")
    numerics = config.get("numerics") or {}
    if not isinstance(numerics, dict):
        raise SceneError("workflow config: numerics must be a mapping of scene keys to values")
    _scene_keys(numerics, "workflow config numerics")
    network = config.get("crack_network") or {}
    if network:
        from dlsm.analysis.measure.crack_network import DEFAULTS as NETWORK_DEFAULTS
    for key in network:
        if key not in NETWORK_DEFAULTS:
            raise SceneError(f"workflow config crack_network: unknown key {key!r}"
                             f"{suggestion(key, NETWORK_DEFAULTS)}; known: {', '.join(NETWORK_DEFAULTS)}")
    sections = config.get("report_sections") or []
    if sections:
        from dlsm.analysis.present.sections import SECTIONS

        for name in sections:
            if name not in SECTIONS:
                raise SceneError(f"workflow config report_sections: unknown section {name!r}"
                                 f"{suggestion(name, SECTIONS)}; known: {', '.join(SECTIONS)}")
    claims = config.get("claims") or {}
    if claims:
        from dlsm.analysis.study.claims import check_claim_settings

        check_claim_settings(claims)
    studies = config.get("studies") or {}
    for name, spec in studies.items():
        if not isinstance(spec, dict):
            raise SceneError(f"workflow config: study {name!r} must be a mapping with scene, seeds, set, sweep")
        for key in spec:
            if key not in STUDY_KEYS:
                raise SceneError(f"workflow config: study {name!r}: unknown key {key!r}"
                                 f"{suggestion(key, STUDY_KEYS)}; known: {', '.join(STUDY_KEYS)}")
        for part in ("set", "sweep"):
            _scene_keys((spec.get(part) or {}), f"study {name!r} {part}")
        for i, row in enumerate(spec.get("table") or []):
            _scene_keys(row, f"study {name!r} table row {i + 1}")
        for key, values in (spec.get("sweep") or {}).items():
            for v in values if isinstance(values, list) else [values]:
                if isinstance(v, str) and _is_number(v):
                    # YAML 1.1 (PyYAML, Snakemake) reads 1.0e6 as text; the runs would be named and
                    # sorted by that text.
                    raise SceneError(f"study {name!r} sweep {key}: {v!r} is text, not a number; write it "
                                     f"with a signed exponent (e.g. 1.0e+6) or in full")
        scene = Path(root) / spec.get("scene", "")
        if "scene" in spec and not scene.is_file():
            raise SceneError(f"study {name!r}: scene file {spec['scene']!r} does not exist")
    only = list(config.get("only_studies") or [])
    uses = (list((config.get("paper") or {}).values()) + list((config.get("controls") or {}).values())
            + list(config.get("extra") or []))
    for modes in ((config.get("convergence") or {}).get("scenes") or {}).values():
        uses += list(modes.values())  # law, paper and any controls
    for key, block_schema in section_blocks().items():
        uses += study_refs(block_schema, config.get(key))
    uses += [entry.get("study") for entry in config.get("boundary_conditions") or []]
    size = config.get("particle_size") or {}
    uses += [size[k] for k in ("paper", "law") if size.get(k)]
    orientation = config.get("orientation") or {}
    if orientation.get("packing_study") and orientation["packing_study"] not in (orientation.get("studies") or []):
        raise SceneError(f"workflow config: orientation.packing_study {orientation['packing_study']!r} must be "
                         "one of orientation.studies")
    uses += list(orientation.get("studies") or [])
    for entry in (config.get("thickness_series") or []) + (config.get("scene_controls") or []):
        uses += [name for name in (entry.get("study"), entry.get("control")) if name]
    uses += [name for name in (config.get("experiments") or {}).values() if isinstance(name, str)]
    for knob, ref in speed_error_knobs(config).items():
        uses.append(knob)
        if isinstance(ref, dict):
            uses.append(ref.get("study"))
    replication = config.get("replication") or {}
    uses += list(replication.get("studies") or [])
    for name in only + uses:
        if name not in studies:
            raise SceneError(f"workflow config: study {name!r} is not defined{suggestion(name, studies)}")
    jsonschema.validate(config, config_schema(root))
    _check_fresh_seeds(config)


def _check_fresh_seeds(config: dict) -> None:
    """Refuse a replication whose twins would run a seed their study already runs (the claims
    are checked again on seeds never used before)."""
    from dlsm.workflow.study import seeds_of

    rep = config.get("replication") or {}
    offset = int(rep.get("seed_offset", 0))
    for name in rep.get("studies") or []:
        own = set(seeds_of(config["studies"][name]))
        reused = sorted(own & {s + offset for s in own})
        if offset and reused:
            raise SceneError(f"workflow config: replication.seed_offset = {offset} gives study {name!r} twin "
                             f"seeds it already runs ({', '.join(map(str, reused[:5]))}): allowed a seed_offset whose "
                             f"twin seeds miss all of its seeds {min(own)}..{max(own)} (any of at least "
                             f"{max(own) - min(own) + 1} does)")


def _sub_schema(schema: dict, key):
    extra = schema.get("additionalProperties")
    return schema.get("properties", {}).get(key, extra if isinstance(extra, dict) else None)


def study_refs(schema: dict, value) -> list[str]:
    """The study names in a config block, at the places its JSON schema marks as one
    (``"x-study": true``, dlsm.analysis.present.sections.STUDY)."""
    if schema.get("x-study"):
        return [value] if isinstance(value, str) else []
    if isinstance(value, dict):
        return [r for k, v in value.items() if (sub := _sub_schema(schema, k)) for r in study_refs(sub, v)]
    if isinstance(value, list) and isinstance(schema.get("items"), dict):
        return [r for v in value for r in study_refs(schema["items"], v)]
    return []


_DROPPED = object()


def _without_studies(schema: dict, value, keep: set):
    """A config block with every study name not in ``keep`` dropped (at the places its schema
    marks as study names); _DROPPED when the block itself is such a name."""
    if schema.get("x-study"):
        return value if value in keep else _DROPPED
    if isinstance(value, dict):
        out = {k: (_without_studies(sub, v, keep) if (sub := _sub_schema(schema, k)) else v) for k, v in value.items()}
        return {k: v for k, v in out.items() if v is not _DROPPED}
    if isinstance(value, list) and isinstance(schema.get("items"), dict):
        return [v for v in (_without_studies(schema["items"], v, keep) for v in value) if v is not _DROPPED]
    return value


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def speed_error_knobs(config: dict) -> dict:
    """The speed-against-error knob studies among the active studies, with their references (a
    knob whose reference study is not active is left out too)."""
    active = active_studies(config)
    return {knob: ref for knob, ref in (config.get("speed_error") or {}).items()
            if knob in active and (not isinstance(ref, dict) or ref.get("study") in active)}


def only_active(config: dict) -> dict:
    """The config's blocks with every part that needs a study outside the active ones left out
    (``only_studies``): a researcher's config that names its own studies runs exactly them and
    what they need, and the paper's figures, sections and controls it does not ask for go
    without being named. A block left with nothing is set to None (so the rules skip it)."""
    act = set(active_studies(config))
    ok = lambda *names: all(n in act for n in names if n)  # noqa: E731
    out = {}
    out["paper"] = {fig: s for fig, s in (config.get("paper") or {}).items() if ok(s)}
    out["controls"] = {fig: s for fig, s in (config.get("controls") or {}).items()
                       if ok(s) and fig in out["paper"]}
    conv = config.get("convergence") or {}
    # a scene needs its law and paper mode; a control whose study is not active is left out
    scenes = {k: {m: s for m, s in v.items() if ok(s)} for k, v in (conv.get("scenes") or {}).items()
              if ok(v.get("law"), v.get("paper"))}
    out["convergence"] = {**conv, "scenes": scenes} if scenes else None
    orient = config.get("orientation") or {}
    out["orientation"] = (orient if orient and ok(*(orient.get("studies") or []), orient.get("packing_study"))
                          else None)
    size = config.get("particle_size") or {}
    out["particle_size"] = size if size and ok(size.get("paper"), size.get("law")) else None
    out["boundary_conditions"] = [e for e in config.get("boundary_conditions") or [] if ok(e.get("study"))] or None
    # a thickness series entry stays with its study, its optional control only if that is active
    out["thickness_series"] = [e if ok(e.get("control")) else {k: v for k, v in e.items() if k != "control"}
                               for e in config.get("thickness_series") or [] if ok(e.get("study"))]
    out["scene_controls"] = [e for e in config.get("scene_controls") or [] if ok(e.get("study"), e.get("control"))]
    exp = config.get("experiments") or {}
    out["experiments"] = ({k: v for k, v in exp.items() if ok(v)} if exp and ok(exp.get("stages")) else None)
    out["extra"] = [s for s in config.get("extra") or [] if ok(s)]
    for key, block_schema in section_blocks().items():  # a section's block: its inactive studies dropped
        kept = _without_studies(block_schema, config.get(key), act)
        out[key] = kept if kept is not _DROPPED and jsonschema.Draft202012Validator(block_schema).is_valid(kept) \
            else None
    if "speed_error" in config:
        knobs = speed_error_knobs(config)
        # its simplifications table runs the bar of fig09 against the plates of fig10 and fig11
        out["speed_error"] = knobs if knobs and all(f in out["paper"] for f in ("fig03", "fig09", "fig10", "fig11")) \
            else None
    return {k: v for k, v in out.items() if k in config}


def study_settings(config: dict, study: str) -> dict:
    """The scene overrides every run of a study shares: `numerics:`, then the study's `set:`."""
    out = dict(config.get("numerics") or {})
    out.update(config["studies"][study].get("set") or {})
    return out


#: Suffix of a study's twin on fresh seeds (``replication:``).
FRESH = "_fresh"


def fresh_twins(config: dict) -> dict:
    """{study: its twin on fresh seeds} for the active studies ``replication.studies`` names: the
    same spec with every seed moved by ``replication.seed_offset`` (the claims are decided on the
    studies' own seeds and checked again on these)."""
    from dlsm.workflow.study import seeds_of

    rep = config.get("replication") or {}
    active = active_studies(config)
    offset = int(rep.get("seed_offset", 0))
    return {name: {**active[name], "seeds": [s + offset for s in seeds_of(active[name])]}
            for name in rep.get("studies") or [] if name in active} if offset else {}


def with_fresh_studies(block, mapping: dict):
    """A config block with every study name that has a fresh twin replaced by the twin's name
    (nested mappings and lists walked; other values kept)."""
    if isinstance(block, str):
        return mapping.get(block, block)
    if isinstance(block, dict):
        return {k: with_fresh_studies(v, mapping) for k, v in block.items()}
    if isinstance(block, (list, tuple)):
        return [with_fresh_studies(v, mapping) for v in block]
    return block


def resolved_config(config: dict) -> dict:
    """The config the rules use: only the active studies, each study's `set:` with `numerics:`
    merged under it (so every rule and the report see the settings a run really has), and every
    block pruned to the active studies (:func:`only_active`)."""
    out = dict(config)
    out["studies"] = {name: {**spec, "set": study_settings(config, name)}
                      for name, spec in active_studies(config).items()}
    for name, twin in fresh_twins(config).items():
        out["studies"][name + FRESH] = {**twin, "set": study_settings(config, name)}
    out.update(only_active(config))
    return out
