"""Bitwise identical results for any thread count and between runs (checked by results, not time)."""
import numpy as np

import dlsm
from scenes import drying, elastic_2d


def cracking_scene():
    s = drying(elastic_2d(nx=90, ny=60, jitter=0.2), random_ratio=0.2, kappa=0.6,
               air_entry_stress=4.0e3, tensile_strength=800.0, steps=2000, seed=4)
    s["restraint"] = {"base": {"region": "all", "stiffness": 5e7, "strength": 2e3}}
    s["output"] = {"samples": 5, "frames": 2}
    return s


def run(threads):
    ds = dlsm.run_scene(cracking_scene(), threads=threads)
    return ds


def test_same_bits_for_one_and_two_threads():
    a, b = run(1), run(2)
    assert a.attrs["threads"] == 1 and b.attrs["threads"] == 2
    assert int(a.sizes["event"]) > 0  # something happened: cracks and air entry
    assert a.n_broken.values[-1] > 0
    for name in ("displacement", "event_step", "event_bond", "event_kind", "kinetic_energy",
                 "elastic_energy", "strain_length", "bond_broken"):
        assert np.array_equal(a[name].values, b[name].values), name


def test_same_bits_for_one_and_two_threads_with_the_drying_process():
    """The moisture field, the air entry drawn from the retention curve and the curve's suction
    (the full model's drying; docs/model.md) on the scatter sweep: the same bits on 1 and 2 threads."""
    s = cracking_scene()
    s["heterogeneity"].update(air_entry="van_genuchten", suction="retention_curve", residual_water=0.1)
    s["drying"]["field"] = {"diffusivity": 9e-8, "evaporation_rate": 2.3e-8, "duration": 1.0e5,
                            "crack_faces": True, "updates": 20}
    a, b = (dlsm.run_scene(s, threads=t) for t in (1, 2))
    assert "+suction_curve" in a.attrs["laws"] and a.n_broken.values[-1] > 0
    for name in ("displacement", "event_step", "event_bond", "event_kind", "elastic_energy", "bond_broken"):
        assert np.array_equal(a[name].values, b[name].values), name


def test_same_bits_between_runs():
    a, b = run(2), run(2)
    assert np.array_equal(a.displacement.values, b.displacement.values)
    assert np.array_equal(a.event_bond.values, b.event_bond.values)


def test_both_threads_do_work():
    sim = dlsm.build(cracking_scene(), threads=2)
    sim.model.advance(3)
    ids = np.array(sim.model.last_thread_ids())
    assert sim.model.n_particles > 4096
    assert set(ids.tolist()) == {0, 1}


def test_seed_changes_the_draw():
    s1, s2 = cracking_scene(), cracking_scene()
    s2["seed"] = 5
    w1 = dlsm.build(s1).weak_bonds
    w2 = dlsm.build(s2).weak_bonds
    assert len(w1) == len(w2) and not np.array_equal(w1, w2)
