# Helper functions of the rules (kept apart from the rules, as the Snakemake style guide asks).


def scene_of(wildcards):
    return config["studies"][wildcards.study]["scene"]


def runs_of(study, seed_index=0):
    """Run files of a study: the first seed of every sweep point, keyed by the swept value."""
    spec = config["studies"][study]
    keys = swept_keys(spec)
    first = {}
    for c in STUDIES[study]:
        key = c.params[0][1] if keys else c.seed
        first.setdefault(key, []).append(f"{RESULTS}/runs/{study}/{c.id}.nc")
    if keys:
        return {k: v[min(seed_index, len(v) - 1)] for k, v in first.items()}
    return [v[0] for v in first.values()]


def dataset_of(study):
    return f"{RESULTS}/datasets/{study}.nc"


def control_datasets(figure):
    """The dataset of a crack figure's r = 0 control study (config `controls`), as a list (empty
    when the figure has none)."""
    study = (config.get("controls") or {}).get(figure)
    return [dataset_of(study)] if study else []


def points_of(study):
    """{point id: first-seed case} of a study: one entry per sweep point."""
    out = {}
    for c in STUDIES[study]:
        out.setdefault(c.point_id, c)
    return out


def probes_of(study):
    return [f"{RESULTS}/probes/{study}/{p}.json" for p in points_of(study)]


def plate_spacing():
    """Particle spacing of the 3D plate study (fig10), for the 2D-against-3D comparison."""
    from dlsm.workflow.steps import study_scene

    spec = config["studies"][config["paper"]["fig10"]]
    return study_scene(spec)["geometry"]["spacing"]


def air_entry_points(study):
    """{point id: case} of the r = 0 sweep points of a study (config `air_entry_margin`)."""
    return {pid: c for pid, c in points_of(study).items()
            if float(c.overrides.get("heterogeneity.random_ratio", -1.0)) == 0.0}


def air_entry_files():
    return [f"{RESULTS}/air_entry/{s}/{p}.json" for s in config.get("air_entry_margin") or []
            for p in air_entry_points(s)]


_BASE_GEOMETRY = {}


def simulate_priority(wildcards):
    """The scheduling priority of a simulation: about log2 of its cost (particles x steps, steps
    growing as length / spacing), so that Snakemake starts the longest runs first and the short
    ones fill the cores at the end instead of one long run finishing alone."""
    import math

    import yaml

    scene = scene_of(wildcards)
    if scene not in _BASE_GEOMETRY:
        with open(scene) as fh:
            _BASE_GEOMETRY[scene] = yaml.safe_load(fh).get("geometry", {})
    g = dict(_BASE_GEOMETRY[scene])
    for key, value in CASES[wildcards.study][wildcards.case].overrides.items():
        if key.startswith("geometry."):
            g[key.split(".", 1)[1]] = value
    d = float(g["spacing"])
    particles = float(g["length"]) / d * float(g["width"]) / d
    if g.get("model") == "3d":
        particles *= max(float(g.get("thickness", d)) / d, 1.0)
    return max(0, int(math.log2(max(particles * float(g["length"]) / d, 1.0))))


def thickness_series_studies():
    """The studies of the config's thickness_series (claim C9; figure experiments)."""
    return [e["study"] for e in config.get("thickness_series") or []]


# The report's sections (dlsm.analysis.present.sections.SECTIONS): those without a function are
# written by their study's own rule beside its figure, the others by report_section. A section is
# in the report when config `report_sections` lists it and the config block it belongs to is set.
from dlsm.analysis.present.sections import SECTIONS
from dlsm.workflow.config import section_blocks, study_refs

STUDY_SECTIONS = {name for name, s in SECTIONS.items() if s.write is None}
# The workflow products a section may read besides datasets (Section.reads).
SECTION_PRODUCTS = {
    "speed_error_table": lambda: [os.path.join(os.path.dirname(config["report"]), "speed_error.csv")]
    if config.get("speed_error") else [],
    "air_entry_records": lambda: air_entry_files(),
    "calibration": lambda: [f"{RESULTS}/calibration.yaml"],
    "stage_tables": lambda: [f"{RESULTS}/stages/{s}.csv" for s in stage_studies()],
    "claims_rows": lambda: [f"{RESULTS}/claims.json"],  # the claims rule's rows (C14's measured bounds)
}


def section_files(section):
    """The files a section reads besides the datasets of its studies."""
    return [f for product in SECTIONS[section].reads for f in SECTION_PRODUCTS[product]()]


def stages_study(fresh=False):
    """The study of config `experiments: stages` (C10-C12), or its twin on fresh seeds; None
    without one (a study without a twin has no stages on fresh seeds)."""
    study = (config.get("experiments") or {}).get("stages")
    if study and fresh:
        study = FRESH_TWINS.get(study)
    return study if study in config["studies"] else None


def stage_tables(fresh=False):
    """The stages table of the stages study (or of its fresh twin), as a list (empty without one)."""
    study = stages_study(fresh)
    return [f"{RESULTS}/stages/{study}.csv"] if study else []


def stage_studies():
    """The studies whose frames give a stages table: the drying-process variants (C10 per
    ingredient) and the stages study with its twin (C10-C12), each table computed once."""
    variants = ((config.get("drying_process") or {}).get("variants") or {}).values()
    out = [s for s in variants if s in config["studies"]]
    return out + [s for s in (stages_study(), stages_study(fresh=True)) if s and s not in out]


def report_sections():
    return [s for s in config.get("report_sections") or [] if config.get(SECTIONS[s].block)]


def section_studies(section):
    """The studies a section reads (Section.studies): every study its config block names, every
    study, or none."""
    which = SECTIONS[section].studies
    if which == "all":
        return list(config["studies"])
    if which == "none":
        return []
    spec = SECTIONS[section]
    schema = section_blocks().get(spec.block)  # the block's schema, whichever section owns it
    if schema is None:
        raise SceneError(f"report section {section}: it reads the studies of block {spec.block!r}, "
                         "which no section registers a schema for")
    return list(dict.fromkeys(study_refs(schema, config.get(spec.block))))
