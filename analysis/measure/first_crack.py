"""First crack and the order of water-bond and spring failures (claims C4, C7).

Event log contract: a mapping (dict, xarray Dataset, ...) with equal-length
1D arrays ``step`` (K,), ``w`` (K,) water content (fraction), ``bond`` (K,)
bond index and ``kind`` (K,): ``WATER_BOND_FAILURE`` (air entry) or ``SPRING_FAILURE``
(dlsm.analysis.measure.events).
"""

from __future__ import annotations

import numpy as np

from dlsm.analysis.measure._validation import as_bond_steps, as_bonds, as_domain, as_positions
from dlsm.analysis.measure.events import SPRING_FAILURE, WATER_BOND_FAILURE


def _as_events(events, n_bonds: int) -> dict:
    """Validated event arrays ``step``, ``w``, ``bond``, ``kind``."""
    out = {}
    for key in ("step", "w", "bond", "kind"):
        try:
            value = events[key]
        except (KeyError, IndexError, TypeError):
            raise ValueError(f"events: missing array {key!r} (need step, w, bond, kind)") from None
        out[key] = np.asarray(value).ravel()
    k = out["step"].size
    for key, value in out.items():
        if value.size != k:
            raise ValueError(f"events[{key!r}]: expected {k} entries like events['step'], got {value.size}")
    out["step"] = out["step"].astype(np.int64)
    out["bond"] = out["bond"].astype(np.int64)
    out["kind"] = out["kind"].astype(np.int64)
    out["w"] = out["w"].astype(np.float64)
    if k:
        if out["bond"].min() < 0 or out["bond"].max() >= n_bonds:
            bad = out["bond"].min() if out["bond"].min() < 0 else out["bond"].max()
            raise ValueError(f"events['bond']: bond index {int(bad)} out of range [0, {n_bonds - 1}]")
        wrong = ~np.isin(out["kind"], (WATER_BOND_FAILURE, SPRING_FAILURE))
        if wrong.any():
            raise ValueError(
                f"events['kind']: expected {WATER_BOND_FAILURE} (water bond) or {SPRING_FAILURE} (spring), "
                f"got {int(out['kind'][wrong][0])}"
            )
        if out["step"].min() < 0:
            raise ValueError(f"events['step']: steps must be >= 0, got {int(out['step'].min())}")
    return out


def failure_steps_from_events(events, n_bonds: int) -> tuple[np.ndarray, np.ndarray]:
    """Per-bond failure steps reconstructed from an event log.

    Parameters
    ----------
    events : mapping
        Event log (module docstring).
    n_bonds : int
        Number of bonds M.

    Returns
    -------
    spring_fail_step, water_fail_step : ndarray, shape (M,), int64
        Earliest step of each kind of failure per bond, -1 if never.
    """
    ev = _as_events(events, n_bonds)
    out = []
    for kind in (SPRING_FAILURE, WATER_BOND_FAILURE):
        sel = ev["kind"] == kind
        step = np.full(n_bonds, np.iinfo(np.int64).max)
        np.minimum.at(step, ev["bond"][sel], ev["step"][sel])
        step[step == np.iinfo(np.int64).max] = -1
        out.append(step)
    return out[0], out[1]


def first_crack(events, x0, bonds, domain) -> dict:
    """When and where the first spring broke, and the first air entry.

    Parameters
    ----------
    events : mapping
        Event log (module docstring).
    x0 : array_like, shape (N, 2) or (N, 3)
        Initial positions, m.
    bonds : array_like, shape (M, 2), int
        Particle index pairs.
    domain : (Lx, Ly) or (Lx, Ly, Lz)
        Sample size, m; the bar's middle is at x = Lx / 2.

    Returns
    -------
    dict
        ``first_crack_step`` (-1 if no spring failed), ``first_crack_w`` (-),
        ``first_crack_bond`` (-1 if none), ``first_crack_x_m``,
        ``first_crack_y_m`` (bond midpoint, m),
        ``first_crack_offset_from_middle`` = |x - Lx/2| / (Lx/2) (0 at the
        middle, 1 at an end), ``first_air_entry_step``, ``first_air_entry_w``;
        NaN where there is no such event. Ties in step go to the earlier
        log entry.
    """
    x = as_positions(x0)
    b = as_bonds(bonds, x.shape[0])
    lx, _ = as_domain(domain)
    ev = _as_events(events, b.shape[0])
    out = {
        "first_crack_step": -1,
        "first_crack_w": np.nan,
        "first_crack_bond": -1,
        "first_crack_x_m": np.nan,
        "first_crack_y_m": np.nan,
        "first_crack_offset_from_middle": np.nan,
        "first_air_entry_step": -1,
        "first_air_entry_w": np.nan,
    }
    for kind, prefix in ((SPRING_FAILURE, "first_crack"), (WATER_BOND_FAILURE, "first_air_entry")):
        idx = np.flatnonzero(ev["kind"] == kind)
        if idx.size == 0:
            continue
        k = idx[np.argmin(ev["step"][idx])]  # argmin keeps the first of equal steps
        out[prefix + "_step"] = int(ev["step"][k])
        out[prefix + "_w"] = float(ev["w"][k])
        if kind == SPRING_FAILURE:
            bond = int(ev["bond"][k])
            mid = 0.5 * (x[b[bond, 0]] + x[b[bond, 1]])
            out["first_crack_bond"] = bond
            out["first_crack_x_m"] = float(mid[0])
            out["first_crack_y_m"] = float(mid[1])
            out["first_crack_offset_from_middle"] = float(abs(mid[0] - 0.5 * lx) / (0.5 * lx))
    return out


def spring_after_water(spring_fail_step, water_fail_step) -> dict:
    """How many spring failures came after air entry at the same bond (claim C7).

    Parameters
    ----------
    spring_fail_step, water_fail_step : array_like, shape (M,), int
        Step at which the spring / the water bond of each bond failed, -1 if never.

    Returns
    -------
    dict
        ``n_spring_failures``; ``n_spring_failures_after_water`` (water bond
        failed at the same or an earlier step); ``n_spring_failures_intact_water``
        (water bond still intact when the spring broke); and
        ``frac_spring_after_water`` (NaN without spring failures). C7 holds
        when the fraction is 1.
    """
    s = np.asarray(spring_fail_step)
    if s.ndim != 1:
        raise ValueError(f"spring_fail_step: expected shape (M,), got {s.shape}")
    s = as_bond_steps(s, s.shape[0], "spring_fail_step")
    w = as_bond_steps(water_fail_step, s.shape[0], "water_fail_step")
    failed = s >= 0
    after = failed & (w >= 0) & (w <= s)
    n = int(failed.sum())
    return {
        "n_spring_failures": n,
        "n_spring_failures_after_water": int(after.sum()),
        "n_spring_failures_intact_water": int(n - after.sum()),
        "frac_spring_after_water": float(after.sum() / n) if n else np.nan,
    }
