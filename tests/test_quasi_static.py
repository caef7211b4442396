"""Drying duration in physical time and the drying hold after failures (issue 4)."""
import numpy as np
import pytest

import dlsm
from dlsm.studies import accuracy
from scenes import drying, elastic_2d


def strip(**solver):
    """A 2D strip 40 x 6 particles, drying with weak bonds and tied ends: it cracks."""
    s = drying(elastic_2d(nx=40, ny=6, jitter=0.05), random_ratio=0.2, kappa=0.5, steps=3000)
    s["restraint"] = {"base": {"region": "ends", "components": "x", "stiffness": 1e9, "strength": 1e9}}
    s["solver"].update(solver)
    return s


def test_tau_in_periods_is_physical_time_for_any_time_step():
    """tau_periods fixes tau = n T1 with T1 = 2 L / c: halving the step doubles the step count,
    and both runs end at the same drying time and the analytic eps_s(tau) = eps_v^f / 3."""
    ends = []
    for safety in (0.5, 0.25):
        s = drying(elastic_2d(nx=20, ny=6), steps=1)
        s["solver"].update(tau_periods=2.0, dt_safety=safety)
        sim = dlsm.build(s)
        m = sim.model
        L = sim.lattice.extent[0]
        T1 = 2 * L / np.sqrt(s["material"]["E"] / s["material"]["density"])
        assert sim.period == pytest.approx(T1, rel=1e-12)
        assert m.parameters.drying.tau == pytest.approx(2.0 * T1, rel=1e-12)
        steps = sim.drying_steps
        assert steps == round(2.0 * T1 / m.dt)
        m.advance(steps)
        assert abs(m.drying_time - 2.0 * T1) <= 0.5 * m.dt * (1 + 1e-9)  # rounded to whole steps
        ends.append((steps, m.parameters.drying.shrinkage_strain(2.0 * T1)))
    assert ends[1][0] == pytest.approx(2 * ends[0][0], abs=1)
    assert ends[0][1] == ends[1][1] == pytest.approx(0.145 / 3, rel=1e-12)


def test_hold_stops_the_drying_clock_after_each_spring_failure():
    """After a step with a spring failure the drying time stands still for hold_steps steps
    (restarted by each new failure); otherwise it advances by dt every step."""
    sim = dlsm.build(strip(tau_periods=1.0, hold_periods=0.02))
    m = sim.model
    hold = round(0.02 * sim.period / m.dt)
    dry = [m.drying_time]
    assert sim.hold_steps == hold
    for _ in range(sim.drying_steps + 3 * hold):
        m.advance(1)
        dry.append(m.drying_time)
    dry = np.array(dry)
    ev = m.events()
    fail_steps = sorted(set(ev["step"][ev["kind"] == 2].tolist()))
    assert len(fail_steps) >= 2  # the strip cracks
    held = np.zeros(len(dry) - 1, bool)  # held[s]: step s did not advance the clock
    for s in fail_steps:
        held[s:s + hold] = True
    step_dt = np.diff(dry)
    assert np.all(step_dt[held] == 0.0)
    assert np.allclose(step_dt[~held], m.dt, rtol=1e-6)
    assert m.held_steps == held.sum()
    # Water content of an event is taken on the drying clock.
    sched = m.parameters.drying
    for step, w in zip(ev["step"][:5], ev["w"][:5]):
        assert w == pytest.approx(sched.water_content(dry[step]), rel=1e-12)


def test_hold_changes_nothing_without_cracks():
    """The hold reacts to spring failures only: a free strip (no failure) runs bit for bit as
    without it, air-entry events included."""
    free = drying(elastic_2d(nx=20, ny=6, jitter=0.1), random_ratio=0.3, kappa=0.5, steps=2000)
    a = dlsm.run_scene(free)
    free["solver"]["hold_periods"] = 0.5
    b = dlsm.run_scene(free)
    assert int(b.attrs["held_steps"]) == 0
    assert np.array_equal(a.displacement.values, b.displacement.values)
    assert np.array_equal(a.event_step.values, b.event_step.values)


def test_run_with_hold_reaches_the_end_of_drying():
    """The run goes on until the drying clock reaches tau, so held steps are added, not lost."""
    ds = dlsm.run_scene(strip(tau_periods=1.0, hold_periods=0.05, relax_periods=0.1))
    held = int(ds.attrs["held_steps"])
    assert held > 0
    s = dlsm.load_scene(strip(tau_periods=1.0, relax_periods=0.1))
    sim = dlsm.build(s)
    n_dry, n_relax = sim.drying_steps, sim.relax_steps
    assert int(ds.attrs["total_steps"]) == n_dry + n_relax + held
    assert ds.eps_s.values[-1] == pytest.approx(0.145 / 3, rel=1e-3)


@pytest.mark.parametrize("bad", [{"tau_periods": 0}, {"tau_periods": -1}, {"hold_periods": -0.1},
                                 {"relax_periods": -2}, {"hold_periods": "long"}])
def test_bad_durations_are_refused(bad):
    s = strip(**bad)
    with pytest.raises(dlsm.SceneError) as err:
        dlsm.build(s)
    assert f"solver.{next(iter(bad))}" in str(err.value)


def test_probes_converge_to_analytic_truths():
    """Accuracy probes: wave speed closer to sqrt(E/rho) on a finer lattice; free shrinkage
    closer to eps_s(t) with slower drying, as 1 / tau; modulus error of a regular lattice only from the
    free-edge alpha bias, smaller for a wider strip."""
    def bar(nx, ny, d=1e-3):
        return drying(elastic_2d(nx=nx, ny=ny, d=d, nu=0.0), steps=1)

    coarse = accuracy.wave_speed_error(bar(20, 5, d=2e-3))
    fine = accuracy.wave_speed_error(bar(40, 10))
    assert fine < coarse < 0.1
    fast, slow = [], []
    for tau in (1.0, 8.0):
        s = bar(30, 6)
        s["solver"]["tau_periods"] = tau
        (fast if tau == 1.0 else slow).append(accuracy.free_shrinkage_error(s))
    # The lag of a damped body behind a slow load is proportional to the loading rate, so the
    # free-shrinkage error falls as 1 / tau: 8 times slower drying, 8 times smaller error.
    assert fast[0] / slow[0] == pytest.approx(8.0, rel=0.15)
    assert slow[0] < 0.05
    narrow = accuracy.modulus_error(bar(30, 8))
    wide = accuracy.modulus_error(bar(30, 24))
    assert wide < narrow < 0.2
