"""Measure the cracks of one run (the bottom layer: no statistics over runs, no pictures).

- on the bond graph: ``bond_graph`` (clods, cracks, through-cracks; ``bond_lookup``), ``top_layer``
  (the surface layer of a 3D run);
- on a rasterised crack map, as image-analysis tools report photographs: ``crack_raster``,
  ``skeleton_graph``, ``skeleton_pruning``, ``skeleton_network``, ``junction_angles``,
  ``crack_map`` (the whole chain) and ``raster_metrics``;
- from the failure log: ``events`` (the event kinds, named once), ``first_crack``;
- ``metrics`` (every metric of a run in one dict) and ``run_metrics`` (the same from a run file,
  as the workflow's per-run step); ``_validation`` checks the array arguments of all of them.
"""
