"""The air-entry margin (claim C2's diagnostic, dlsm.studies.air_entry) against the two bodies whose
answer is known: a free body shrinks with the drying and its bonds do not stretch (effective
strain u_n / l0 + eps_s = 0), a fully clamped one cannot shrink (effective strain = eps_s)."""
import numpy as np
import pytest

import dlsm
from dlsm.studies.air_entry import air_entry_margin
from scenes import drying, elastic_2d


def _scene(restrained: bool):
    s = drying(elastic_2d(nx=10, ny=8, nu=0.2, jitter=0.1), random_ratio=0.3, steps=3000, relax_steps=500)
    if restrained:
        s["restraint"] = {"base": {"region": "all", "stiffness": 1e13, "strength": 1e12}}
    return s


def test_a_free_body_stays_far_from_air_entry():
    r = air_entry_margin(_scene(False), checks=20)
    assert abs(r["margin"]) < 0.02 and r["share_above"] == 0.0


def test_a_clamped_body_reaches_the_final_shrinkage_strain_over_air_entry():
    scene = _scene(True)
    sim = dlsm.build(scene)
    sched = sim.model.parameters.drying
    final = max(sched.shrinkage_strain(t) for t in np.linspace(0, 2 * sim.drying_steps * sim.dt, 50))
    r = air_entry_margin(scene, checks=20)
    assert r["margin"] == pytest.approx(final / r["air_entry_strain"], rel=1e-3)
    assert r["margin"] > 1 and r["share_above"] > 0.99  # 4.65 kPa / E is below this drying's strain
