"""Calibration of the physical parameters the paper does not give, from published anchors
(DESIGN 3.4). Run by the workflow's `calibrate` rule so the numbers are re-derived, not remembered.

Anchors (each with its source in config/config.yaml):
- eps_v^f = 0.145 at w_f = 22 % (paper Fig 3)          -> drying exponent a (eq 14)
- the saturated line through that point (Table 1: Gs)   -> initial water content w0
- first crack at sigma = 3.7 kPa near w = 24 % in the restrained test (Hu et al. 2006)
      -> E = sigma / eps_s(w = 24 %) (a fully restrained bar carries sigma = E eps_s, eq 9a)
      -> weak water bonds reach air entry at w = 24 %: kappa sigma_s* = E eps_s(24 %)
- air entry of the bulk soil, from exactly one of two anchors:
  air_entry_w, its water content, below w_f (Hu et al. 2008: w still above 20 %)
      -> sigma_s* = E eps_s(w_air_entry) with the drying law extended past tau;
  or air_entry_margin m, the share of the air-entry strain that a fully restrained homogeneous
  soil reaches at the end of the drying (the margin by which an r = 0 soil stays uncracked)
      -> sigma_s* = E eps_s(w_f) / m.
  Either way the calibration reports the other (air_entry_w = 0.21 is m = 0.910).
- sigma_t* = ratio x the first-crack stress (ratio given in the config)
"""
from __future__ import annotations

import math

from . import _core

GS = 27.1 / 9.81  # specific gravity of Bioley silt, from Table 1 (unit weight of solids / gamma_w)


def saturation_w0(eps_v_final: float, w_final: float, gs: float = GS) -> float:
    """w0 such that the saturated line eps_v = 1 - (1 + Gs w)/(1 + Gs w0) passes (w_f, eps_v^f)."""
    return ((1 + gs * w_final) / (1 - eps_v_final) - 1) / gs


def shrinkage_at(w: float, a: float, w0: float, w_final: float) -> float:
    """eps_s of eq 5 at water content w (w falls linearly with t; extended past t = tau). The
    engine's expm1, not math.expm1: the C library's differs by machine in the last bit."""
    s = (w0 - w) / (w0 - w_final)
    return -_core.expm1_portable(-a * s)


def water_content_at(eps: float, a: float, w0: float, w_final: float) -> float:
    """The water content at which eq 5 (extended past t = tau) reaches the strain eps: the inverse
    of shrinkage_at."""
    return w0 - (w0 - w_final) * (-math.log1p(-eps) / a)


def bulk_air_entry(anchors: dict, a: float, w0: float, w_final: float) -> dict:
    """The bulk soil's air-entry strain from exactly one of the anchors air_entry_w and
    air_entry_margin (module docstring); returns eps_ae, the water content w_ae and the margin m
    at air entry, and how eps_ae was obtained. ValueError names the anchors when both or neither
    is given, or a value out of range."""
    w_ae, m = anchors.get("air_entry_w"), anchors.get("air_entry_margin")
    if (w_ae is None) == (m is None):
        raise ValueError("calibration: give exactly one of air_entry_w and air_entry_margin (set the other "
                         f"to null); got air_entry_w = {w_ae!r}, air_entry_margin = {m!r}")
    eps_end = shrinkage_at(w_final, a, w0, w_final)
    if w_ae is not None:
        eps_ae = shrinkage_at(w_ae, a, w0, w_final)
        return {"eps_ae": eps_ae, "w_ae": float(w_ae), "margin": eps_end / eps_ae,
                "how": f"eps_s(w = {w_ae})"}
    if not 0 < m < 1 / eps_end:
        raise ValueError(f"calibration: air_entry_margin = {m!r} is out of range: allowed 0 < air_entry_margin "
                         f"< {1 / eps_end:.4g} (an air-entry strain below 1)")
    eps_ae = eps_end / m
    return {"eps_ae": eps_ae, "w_ae": water_content_at(eps_ae, a, w0, w_final), "margin": float(m),
            "how": f"eps_s(w_f) / air_entry_margin {m}"}


def calibrate_soil(anchors: dict) -> dict:
    """Material and drying parameters from the anchors; returns {dotted scene key: value} and,
    under '_derivation', how each was obtained, and under '_air_entry' the bulk air entry as
    water content and as margin (whichever of the two anchors was given)."""
    eps_v, w_f = anchors["eps_v_final"], anchors["w_final"]
    a = _core.exponent_from_volumetric_strain(eps_v)
    w0 = saturation_w0(eps_v, w_f)
    eps_crack = shrinkage_at(anchors["first_crack_w"], a, w0, w_f)
    E = anchors["first_crack_stress"] / eps_crack
    air = bulk_air_entry(anchors, a, w0, w_f)
    eps_ae = air["eps_ae"]
    sigma_s = E * eps_ae
    kappa = eps_crack / eps_ae
    sigma_t = anchors["tensile_strength_ratio"] * anchors["first_crack_stress"]
    return {
        "drying.eps_v_final": eps_v,
        "drying.w_final": w_f,
        "drying.w0": w0,
        "material.E": E,
        "material.air_entry_stress": sigma_s,
        "material.tensile_strength": sigma_t,
        "heterogeneity.kappa": kappa,
        "_derivation": {
            "drying.a": f"-ln(1 - eps_v^f/3) = {a:.5f} (eq 14; the paper prints 0.0483 = eps_v^f/3)",
            "drying.w0": f"saturated line through eps_v = {eps_v} at w = {w_f} with Gs = {GS:.3f}",
            "material.E": f"{anchors['first_crack_stress']} Pa / eps_s(w = {anchors['first_crack_w']}) = {eps_crack:.5f}",
            "material.air_entry_stress": f"E {air['how']} = E x {eps_ae:.5f}",
            "heterogeneity.kappa": f"eps_s(w = {anchors['first_crack_w']}) / {eps_ae:.5f}",
            "material.tensile_strength": f"{anchors['tensile_strength_ratio']} x {anchors['first_crack_stress']} Pa",
        },
        "_air_entry": {"w": air["w_ae"], "margin": air["margin"], "strain": eps_ae},
    }


#: The keys the calibration ties together, and the rule that ties them (with the anchors'
#: tensile_strength_ratio = 1): a weak water bond's air entry kappa sigma_s* is the first-crack
#: stress, which is the tensile strength, so C7 (no spring breaks before its water bond) holds by
#: construction. Sweeping one of these keys alone breaks the tie; move them together (or sweep the
#: calibration anchors instead).
TIES = {
    "kappa x air entry = tensile strength": ("heterogeneity.kappa", "material.air_entry_stress",
                                             "material.tensile_strength"),
}


def broken_ties(scene: dict, rel_tol: float = 1e-6) -> list[str]:
    """Why a scene departs from the ties the calibration sets (:data:`TIES`), one line each; []
    when it keeps them or lacks the keys (no drying, no spring failure)."""
    mat, het = scene.get("material") or {}, scene.get("heterogeneity") or {}
    kappa, air, strength = het.get("kappa"), mat.get("air_entry_stress"), mat.get("tensile_strength")
    if scene.get("drying") is None or None in (kappa, air, strength):
        return []
    weak = kappa * air
    if abs(weak - strength) <= rel_tol * abs(strength):
        return []
    return [f"heterogeneity.kappa x material.air_entry_stress = {weak:.6g} Pa differs from "
            f"material.tensile_strength = {strength:.6g} Pa: the calibration ties them (a weak bond's air entry "
            "is the tensile strength, so claim C7 holds by construction); changing one alone breaks the tie "
            "(docs/model.md, 'Keys the calibration ties together')"]
