"""Pictures and text made from the numbers of measure/ and study/ (the top layer: no number
depends on anything here).

``figure_io`` (the one figure idiom: a matplotlib Figure saved atomically as PDF and PNG),
``figures`` (the paper's Figures 3 and 8-11), ``sweep_figure`` (trend figure of any sweep),
``speed_error_figure``, ``report`` (the Markdown report), ``numerics_report`` (its sections on
the numerics) and ``reproduction_report`` (the workflow's last step: claims and report).
"""
