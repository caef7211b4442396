CLAIMS_CSV = os.path.join(os.path.dirname(config["report"]), "claims.csv")


rule report_section:
    """A report section from the datasets of the studies its config block names
    (dlsm.analysis.present.sections.SECTIONS)."""
    input:
        datasets=lambda wc: [dataset_of(s) for s in section_studies(wc.section)],
        files=lambda wc: section_files(wc.section),
    output:
        f"{RESULTS}/sections/{{section}}.md",
    wildcard_constraints:
        section="|".join(sorted(set(config.get("report_sections") or ["none"]) - STUDY_SECTIONS)) or "none",
    params:
        code=RESULTS_CODE,
        block=lambda wc: config.get(SECTIONS[wc.section].block),
        scenes=lambda wc: {s: config["studies"][s] for s in section_studies(wc.section)},
        claims=config.get("claims") or {},
    log:
        f"{RESULTS}/logs/section/{{section}}.log",
    script:
        "../scripts/section.py"


rule claims:
    """Claims C1-C14 (dlsm.analysis.study.claims): claims.csv, and every row as JSON for the report."""
    input:
        # the studies' own datasets, not their fresh-seed twins (rule claims_fresh decides on those)
        datasets=[f"{RESULTS}/datasets/{s}.nc" for s in config["studies"] if s not in FRESH_TWINS.values()],
        drying_stages=stage_tables(),
        fresh=[f"{RESULTS}/claims_fresh.json"] if FRESH_TWINS else [],  # rule claims_fresh
        convergence=[CONVERGENCE_RESULT] if (config.get("convergence") or {}).get("scenes") else [],
    output:
        csv=CLAIMS_CSV,
        rows=f"{RESULTS}/claims.json",
    params:
        code=RESULTS_CODE,
        paper=config["paper"],
        controls=config.get("controls") or {},
        claims=config.get("claims") or {},
        convergence_tolerance=(config.get("convergence") or {}).get("tolerance"),
        convergence_result="main",
        thickness_series=config.get("thickness_series") or [],
        scene_controls=config.get("scene_controls") or [],
        experiments=config.get("experiments") or {},
        studies=config["studies"],
        crack_network=config.get("crack_network") or {},
    log:
        f"{RESULTS}/logs/claims.log",
    script:
        "../scripts/claims.py"


rule claims_fresh:
    """The claims decided again on fresh seeds (config `replication:`): every block's studies
    replaced by their twins <study>_fresh where they have one, and only the twins' datasets read
    (a claim whose studies have no twin says 'no data' and is not replicated);
    claims_fresh_seeds.csv beside claims.csv."""
    input:
        datasets=[f"{RESULTS}/datasets/{s}.nc" for s in FRESH_TWINS.values()],
        drying_stages=stage_tables(fresh=True),  # the twin's own frames
        convergence=[CONVERGENCE_RESULT] if (config.get("convergence") or {}).get("scenes") else [],
    output:
        csv=os.path.join(os.path.dirname(config["report"]), "claims_fresh_seeds.csv"),
        rows=f"{RESULTS}/claims_fresh.json",
    params:
        code=RESULTS_CODE,
        paper=with_fresh_studies(config["paper"], FRESH_TWINS),
        controls=with_fresh_studies(config.get("controls") or {}, FRESH_TWINS),
        claims=config.get("claims") or {},
        convergence_tolerance=(config.get("convergence") or {}).get("tolerance"),
        convergence_result="fresh",
        thickness_series=with_fresh_studies(config.get("thickness_series") or [], FRESH_TWINS),
        scene_controls=with_fresh_studies(config.get("scene_controls") or [], FRESH_TWINS),
        experiments=with_fresh_studies(config.get("experiments") or {}, FRESH_TWINS),
        studies=config["studies"],
        crack_network=config.get("crack_network") or {},
    log:
        f"{RESULTS}/logs/claims_fresh.log",
    script:
        "../scripts/claims.py"


rule report:
    """The report (last target): the figures, the claims, the sections config `report_sections`
    lists (in that order), the parameter table with sources."""
    input:
        figures=[f"{FIGS}/{f}.png" for f in ("fig03", "fig08", "fig09", "fig10", "fig11") if f in config["paper"]]
        + [f"{FIGS}/sweep_{s}.png" for s in (config.get("extra") or [])]
        + [f"{FIGS}/{f}.png" for f in ("speed_error", "convergence", "orientation", "particle_size",
                                       "boundary_conditions", "experiments") if config.get(f)],
        sections=[f"{RESULTS}/sections/{s}.md" for s in report_sections()],
        claims=rules.claims.output.rows,
        datasets=[f"{RESULTS}/datasets/{s}.nc" for s in config["studies"]],
        calibration=f"{RESULTS}/calibration.yaml",
    output:
        report=config["report"],
    params:
        code=RESULTS_CODE,
        paper=config["paper"],
        studies=config["studies"],
    log:
        f"{RESULTS}/logs/report.log",
    script:
        "../scripts/report.py"
