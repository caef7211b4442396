"""Input checks shared by the crack-analysis functions.

Every public function validates its arguments here once, so that a bad input
fails early with a ``ValueError`` that names the parameter, the offending value
and the allowed range, instead of an ``IndexError`` deep inside numpy.
"""

from __future__ import annotations

import numbers

import numpy as np


def as_positions(x0, name: str = "x0", dims: tuple[int, ...] = (2, 3)) -> np.ndarray:
    """Return particle positions as a finite float64 array of shape (N, D).

    Parameters
    ----------
    x0 : array_like, shape (N, D)
        Positions in m.
    name : str
        Parameter name used in error messages.
    dims : tuple of int
        Allowed values of D.
    """
    x = np.asarray(x0, dtype=np.float64)
    if x.ndim != 2 or x.shape[1] not in dims:
        allowed = " or ".join(f"(N, {k})" for k in dims)
        raise ValueError(f"{name}: expected shape {allowed}, got {x.shape}")
    if x.shape[0] == 0:
        raise ValueError(f"{name}: expected at least 1 particle, got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        bad = int(np.argwhere(~np.isfinite(x))[0, 0])
        raise ValueError(f"{name}: positions must be finite, row {bad} is {x[bad].tolist()}")
    return x


def as_bonds(bonds, n_particles: int, name: str = "bonds") -> np.ndarray:
    """Return a bond list as an int64 array of shape (M, 2) with valid indices.

    Parameters
    ----------
    bonds : array_like, shape (M, 2)
        Particle index pairs; each index in [0, n_particles - 1], i != j.
    n_particles : int
        Number of particles N.
    name : str
        Parameter name used in error messages.
    """
    b = np.asarray(bonds)
    if b.size == 0:
        b = b.reshape(0, 2)
    if b.ndim != 2 or b.shape[1] != 2:
        raise ValueError(f"{name}: expected shape (M, 2), got {b.shape}")
    if b.size and not np.issubdtype(b.dtype, np.integer):
        if not np.all(np.equal(np.mod(b, 1), 0)):
            raise ValueError(f"{name}: particle indices must be integers, got dtype {b.dtype}")
    b = b.astype(np.int64, copy=False)
    if b.size:
        lo, hi = int(b.min()), int(b.max())
        if lo < 0 or hi >= n_particles:
            bad = lo if lo < 0 else hi
            raise ValueError(
                f"{name}: particle index {bad} out of range [0, {n_particles - 1}] "
                f"(N = {n_particles} particles)"
            )
        same = b[:, 0] == b[:, 1]
        if same.any():
            k = int(np.flatnonzero(same)[0])
            raise ValueError(f"{name}: bond {k} joins particle {int(b[k, 0])} to itself")
    return b


def as_bond_flags(flags, n_bonds: int, name: str = "broken") -> np.ndarray:
    """Return a per-bond boolean array of shape (M,)."""
    f = np.asarray(flags)
    if f.shape != (n_bonds,):
        raise ValueError(f"{name}: expected shape ({n_bonds},) (one flag per bond), got {f.shape}")
    if f.dtype != np.bool_:
        if f.size and not np.all(np.isin(f, (0, 1))):
            raise ValueError(f"{name}: expected booleans (or 0/1), got values outside {{0, 1}}")
        f = f.astype(bool)
    return f


def as_bond_steps(steps, n_bonds: int, name: str) -> np.ndarray:
    """Return per-bond failure steps, shape (M,), int64, -1 meaning never."""
    s = np.asarray(steps)
    if s.shape != (n_bonds,):
        raise ValueError(f"{name}: expected shape ({n_bonds},) (one step per bond), got {s.shape}")
    s = s.astype(np.int64, copy=False)
    if s.size and s.min() < -1:
        raise ValueError(f"{name}: steps must be >= -1 (-1 = never failed), got {int(s.min())}")
    return s


def positive(value, name: str) -> float:
    """Return ``value`` as a float after checking 0 < value < inf."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ValueError(f"{name}: expected a positive number, got {value!r}")
    v = float(value)
    if not (np.isfinite(v) and v > 0):
        raise ValueError(f"{name}: must be in (0, inf), got {v}")
    return v


def non_negative_int(value, name: str) -> int:
    """Return ``value`` as an int after checking value >= 0."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < 0:
        raise ValueError(f"{name}: expected an integer >= 0, got {value!r}")
    return int(value)


def as_domain(domain, name: str = "domain") -> tuple[float, float]:
    """Return the in-plane domain size (Lx, Ly) in m from (Lx, Ly) or (Lx, Ly, Lz)."""
    dom = np.asarray(domain, dtype=np.float64)
    if dom.shape not in ((2,), (3,)):
        raise ValueError(f"{name}: expected (Lx, Ly) or (Lx, Ly, Lz) in m, got shape {dom.shape}")
    if not np.all(np.isfinite(dom)) or np.any(dom <= 0):
        raise ValueError(f"{name}: sizes must be in (0, inf) m, got {dom.tolist()}")
    return float(dom[0]), float(dom[1])


def choice(value, name: str, allowed: tuple) -> object:
    """Check that ``value`` is one of ``allowed``."""
    if value not in allowed:
        raise ValueError(f"{name}: expected one of {list(allowed)}, got {value!r}")
    return value
