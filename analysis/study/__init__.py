"""Study-level numbers: many runs of a study taken together (reads measure/, never present/).

``aggregate`` (a study's runs as one dataset with dims (swept parameter, seed)), ``statistics``
(confidence intervals and trend tests over seeds), ``claims`` (claims C1-C9, each decided by a
stated rule), ``speed_error`` (each numerical knob's cost against its error) and
``cost_scaling`` (how the cost grows with the number of particles).
"""
