"""Measure the cracks of one run (the bottom layer: no statistics over runs, no pictures).

- on the bond graph: ``bond_graph`` (clods, cracks, through-cracks; ``bond_lookup``), ``top_layer``
  (the surface layer of a 3D run);
- the crack network, as image-analysis tools report photographs: ``crack_network`` (with
  ``crack_bridging``), ``crack_orientation``, ``crack_history`` (its growth over frames);
- from the failure log: ``events`` (the event kinds, named once), ``first_crack``;
- ``metrics`` (every metric of a run in one dict) and ``run_metrics`` (the same from a run file,
  as the workflow's per-run step); ``_validation`` checks the array arguments of all of them.
"""
