"""The engine's expm1 and log1p (drying law, paper eqs 5 and 14) against mpmath at 200 bits,
rounded once to the nearest double: they must be correctly rounded on every argument tried, so
their bits do not depend on the machine (glibc's differ by CPU code path; see
tests/cpp/build_fingerprint.cpp and the ctest cross_cpu_libm_bits)."""
import math
import random

import mpmath
import pytest

from dlsm import _core

mpmath.mp.prec = 200


def nearest_double(value: mpmath.mpf) -> float:
    """The double nearest to a 200-bit value (ties to even)."""
    return float(mpmath.mpf(value, prec=53, rounding="n"))


def arguments(lo: float, hi: float, n: int, seed: int) -> list[float]:
    rng = random.Random(seed)
    xs = [rng.uniform(lo, hi) for _ in range(n)]
    # small magnitudes too, where expm1 and log1p are near x
    xs += [math.copysign(10.0 ** rng.uniform(-300, 0), rng.uniform(-1, 1)) for _ in range(n // 4)]
    return xs


def test_expm1_is_correctly_rounded():
    # the engine's range: -a t/tau in (-1, 0]; beyond it, the halving and doubling steps
    xs = arguments(-1.0, 0.0, 8000, 1) + arguments(-40.0, 40.0, 2000, 2) + [-700.0, 700.0, 1e-320]
    # near overflow (e^x - 1 is e^x there; DBL_MAX = e^709.7827128933840)
    xs += arguments(700.0, 709.78, 300, 5) + [709.7827128784829, 709.782712893384]
    bad = [x for x in xs if _core.expm1_portable(x) != nearest_double(mpmath.expm1(mpmath.mpf(x)))]
    assert not bad, f"{len(bad)} of {len(xs)} not correctly rounded, e.g. {bad[:3]}"


def test_log1p_is_correctly_rounded():
    # the engine's range: -eps_v^f / 3 in (-1, 0]
    ys = arguments(-0.999, 0.0, 8000, 3) + arguments(0.0, 1e6, 1000, 4)
    ys += [10.0 ** e for e in range(290, 309)] + [2.0**1000, 1.7976931348623157e308]
    ys += [-1 + k * 2.0**-53 for k in range(1, 200)]
    bad = [y for y in ys if _core.log1p_portable(y) != nearest_double(mpmath.log1p(mpmath.mpf(y)))]
    assert not bad, f"{len(bad)} of {len(ys)} not correctly rounded, e.g. {bad[:3]}"


def test_special_values():
    for zero in (0.0, -0.0):  # e^x - 1 and ln(1 + y) keep the sign of zero
        assert math.copysign(1, _core.expm1_portable(zero)) == math.copysign(1, zero)
        assert math.copysign(1, _core.log1p_portable(zero)) == math.copysign(1, zero)
    assert _core.expm1_portable(709.7827128933841) == math.inf  # just above DBL_MAX
    assert _core.expm1_portable(709.79) == math.inf
    assert _core.expm1_portable(-1000.0) == -1.0
    assert _core.expm1_portable(1000.0) == math.inf
    assert _core.log1p_portable(-1.0) == -math.inf
    assert math.isnan(_core.log1p_portable(-1.5))
    assert math.isnan(_core.expm1_portable(math.nan)) and math.isnan(_core.log1p_portable(math.nan))


@pytest.mark.parametrize("eps_v", [0.145, 0.3, 1.7])
def test_drying_law_uses_them(eps_v):
    a = _core.exponent_from_volumetric_strain(eps_v)
    assert a == -_core.log1p_portable(-eps_v / 3.0)  # eq 14
    d = _core.DryingSchedule()
    d.a, d.tau = a, 2.0
    for t in (0.1, 0.7, 1.3, 2.0):
        assert d.shrinkage_strain(t) == -_core.expm1_portable(-a * t / 2.0)  # eq 5
    assert math.copysign(1, d.shrinkage_strain(0.0)) == 1.0  # +0, not -0, before drying
