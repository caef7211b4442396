$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the DLSM paper-reproduction workflow (see config/README.md)
type: object
additionalProperties: false
required: [results, figures, report, threads, calibration, studies, paper]
properties:
  results: {type: string, description: output folder for runs, metrics, datasets}
  figures: {type: string, description: folder of the figure files}
  report: {type: string, pattern: "\\.md$", description: report path (Markdown)}
  threads: {type: integer, minimum: 1, maximum: 1024}
  numerics:
    type: object
    description: scene overrides merged into every study (a study's set and sweep win)
  crack_network:
    type: object
    description: settings of the crack-network analysis (dlsm.analysis.crack_network DEFAULTS; docs/crack-metrics.md says which were fixed before the data)
    additionalProperties: {type: number, exclusiveMinimum: 0}
  only_studies:
    type: array
    description: run only these studies (a reduced config merged over the full one)
    items: {type: string}
    uniqueItems: true
  calibration:
    type: object
    additionalProperties: false
    required: [eps_v_final, w_final, first_crack_stress, first_crack_w, tensile_strength_ratio]
    properties:
      eps_v_final: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      w_final: {type: number, exclusiveMinimum: 0, maximum: 1}
      first_crack_stress: {type: number, exclusiveMinimum: 0}
      first_crack_w: {type: number, exclusiveMinimum: 0, maximum: 1}
      air_entry_w: {type: [number, "null"], exclusiveMinimum: 0, maximum: 1, description: bulk air entry as a water content (exactly one of this and air_entry_margin; null unsets it)}
      air_entry_margin: {type: [number, "null"], exclusiveMinimum: 0, description: "bulk air entry as the share of its strain a fully restrained r = 0 soil reaches at the end of drying (eps_ae = eps_s(w_f) / margin)"}
      tensile_strength_ratio: {type: number, exclusiveMinimum: 0}
  studies:
    type: object
    minProperties: 1
    additionalProperties:
      type: object
      additionalProperties: false
      required: [scene]
      properties:
        scene: {type: string}
        seeds:
          oneOf:
            - {type: integer, minimum: 1}
            - {type: array, items: {type: integer, minimum: 0}, minItems: 1, uniqueItems: true}
        set: {type: object}
        sweep:
          type: object
          additionalProperties: {type: array, minItems: 1}
        table:
          type: array
          minItems: 1
          items: {type: object, minProperties: 1}
  paper:
    type: object
    additionalProperties: false
    required: [fig03, fig08, fig09, fig10, fig11]
    properties:
      fig03: {type: string}
      fig08: {type: string}
      fig09: {type: string}
      fig10: {type: string}
      fig11: {type: string}
  controls:
    type: object
    description: the r = 0 control study of a plate figure (fig10, fig11); the bar's (fig09) is its own r = 0 point
    additionalProperties: false
    properties:
      fig10: {type: string}
      fig11: {type: string}
  boundary_conditions:
    type: array
    description: studies swept in one restraint parameter the paper does not give, with the metrics whose trends are tested
    items:
      type: object
      additionalProperties: false
      required: [study, metrics]
      properties:
        study: {type: string}
        metrics: {type: array, items: {type: string}, minItems: 1}
  particle_size:
    type: object
    description: Fig 11 twice, the crack statistics' trend against d in paper mode and against the heterogeneity length in the fracture-energy law
    additionalProperties: false
    required: [paper, law, metrics]
    properties:
      paper: {type: string}
      law: {type: string}
      metrics: {type: array, items: {type: string}, minItems: 1}
  orientation:
    type: object
    description: crack directions against the packing (figure orientation); packing_study's regular and irregular packings are compared
    additionalProperties: false
    required: [studies]
    properties:
      studies: {type: array, items: {type: string}, minItems: 1}
      packing_study: {type: string}
  thickness_series:
    type: array
    description: the same plate at increasing thickness (claim C9), each study (one thickness, or swept in geometry.thickness) with its optional r = 0 control
    items:
      type: object
      additionalProperties: false
      required: [study]
      properties:
        study: {type: string}
        control: {type: string}
  scene_controls:
    type: array
    description: further crack scenes whose r = 0 control study joins claim C2 (beside the figures' controls)
    items:
      type: object
      additionalProperties: false
      required: [study, control]
      properties:
        study: {type: string}
        control: {type: string}
  experiments:
    type: object
    description: the studies compared with drying experiments (claims C10-C12; config/experiments/)
    additionalProperties: false
    required: [stages]
    properties:
      stages: {type: string, description: study with displacement frames over the drying (CIF, junctions and length against water content; junction angles)}
      junction_control: {type: string, description: study with a regular and an irregular packing, whose junctions are set beside}
  claims:
    type: object
    description: decision rules of the claims (dlsm.analysis.study.claims DEFAULTS), fixed before the data
  convergence:
    type: object
    description: the convergence study (figure convergence, claim C8)
    additionalProperties: false
    required: [scenes, metrics, tolerance]
    properties:
      scenes:
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          additionalProperties: false
          required: [law, paper]
          properties:
            law: {type: string, description: the fracture-energy law's study (C8 decides on it)}
            paper: {type: string, description: paper mode's study (reported beside)}
            no_air_entry: {type: string, description: "control: the law with air entry off"}
            process: {type: string, description: "control: the law in the drying-process model"}
      metrics: {type: array, items: {type: string}, minItems: 1}
      tolerance: {type: number, exclusiveMinimum: 0}
  extra:
    type: array
    items: {type: string}
  replication:
    description: >-
      replication on fresh seeds: each named study gets a twin <study>_fresh whose seeds are its
      own moved by seed_offset; the claims are decided again on the twins (claims_fresh_seeds.csv)
    type: object
    additionalProperties: false
    required: [seed_offset, studies]
    properties:
      seed_offset: {type: integer, minimum: 1}
      studies: {type: array, items: {type: string}}
  report_sections:
    description: >-
      the report's sections after the figures, in this order (dlsm.analysis.present.sections);
      a section is left out when the config block it belongs to is not set
    type: array
    items: {type: string}
  speed_error:
    description: >-
      knob studies for the speed-against-error figure, each with its reference: the finest end of
      its own sweep (min or max), or an end of another study ({study, end})
    type: object
    additionalProperties:
      oneOf:
        - {enum: [min, max]}
        - type: object
          required: [study, end]
          additionalProperties: false
          properties:
            study: {type: string}
            end: {enum: [min, max]}
