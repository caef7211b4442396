"""The water bond's suction from the retention curve (``heterogeneity.suction: retention_curve``;
``Model.set_suction_curve``; docs/model.md, "Suction from the retention curve").

The air-entry test of eqs 10-12 reads a suction strain s. In the paper it is the shrinkage
strain eps_s (eq 9a's suction force is k_n eps_s l0). With the retention curve it is the van
Genuchten (1980) curve's suction at each particle's own water content, as a strain,

    s(w) = (sigma_s* / E) psi_a(S_e(w)) / psi_a(1/2),  psi_a(S) = (S^(-1/m) - 1)^(1/n),
    S_e(w) = (w - w_r) / (w0 - w_r),  m = 1 - 1/n,

the same curve and scale that ``heterogeneity.air_entry: van_genuchten`` draws the bonds' entry
values from (``dlsm.air_entry``), so a bond whose spring is unloaded (u_n = 0, as in a fully
restrained body) drawn at rank U drains exactly when S_e(w) <= 1 - U: the drained share at w is
the curve's. The force on the particles stays eq 9a (the paper's shrinkage, eqs 5 and 14). In a
free body the springs are compressed by eps_s l0 (they balance the water bonds' force), so there
the test reads s - eps_s >= the entry value, and few bonds drain (docs/model.md).

The curve is saturated at the start (w_s = drying.w0), n is ``heterogeneity.van_genuchten_n``,
and w_r is ``heterogeneity.residual_water``: a number, or ``air_entry`` (the default), where the
curve's median pore drains at the bulk air entry of the calibration, the water content w_ae at
which eps_s (eq 5 or 6, extended past tau) reaches sigma_s* / E: S_e(w_ae) = 1/2, w_r = 2 w_ae - w0.
The scene's calibrated air entry (0.21, Hu et al. 2008) then stays where it is.
"""
from __future__ import annotations

import math

from . import _core
from .errors import SceneError
from .soil_calibration import water_content_at


def bulk_air_entry_water(scene: dict) -> float:
    """w_ae: where the drying law's eps_s, extended past tau, reaches sigma_s* / E."""
    from .simulation import drying_exponent  # here: simulation imports this module

    dry, mat = scene["drying"], scene["material"]
    eps_ae = mat["air_entry_stress"] / mat["E"]
    if dry["law"] == "exponential":  # eq 5 inverted, as the calibration does
        if eps_ae >= 1.0:
            return -math.inf
        return water_content_at(eps_ae, drying_exponent(scene), dry["w0"], dry["w_final"])
    return dry["w0"] - (dry["w0"] - dry["w_final"]) * 3.0 * eps_ae / dry["eps_v_final"]  # eq 6


def residual_water(scene: dict) -> float:
    """w_r of the curve: heterogeneity.residual_water, or 2 w_ae - w0 for ``air_entry``; refused
    outside [0, drying.w_final), where S_e would not stay positive over the drying."""
    het, dry = scene["heterogeneity"], scene["drying"]
    given = het["residual_water"]
    w_r = 2.0 * bulk_air_entry_water(scene) - dry["w0"] if given == "air_entry" else float(given)
    if not 0.0 <= w_r < dry["w_final"]:
        how = (f"air_entry gives 2 w_ae - w0 = {w_r:.4g} (w_ae = {bulk_air_entry_water(scene):.4g}, where eps_s "
               "reaches material.air_entry_stress / material.E)" if given == "air_entry" else f"{w_r:g}")
        hint = "; give it as a number" if given == "air_entry" else ""
        raise SceneError(f"heterogeneity.residual_water = {how} is invalid: allowed [0, drying.w_final = "
                         f"{dry['w_final']:g}) with heterogeneity.suction = retention_curve{hint}")
    return w_r


def retention_curve(scene: dict) -> _core.RetentionCurve:
    """The engine's RetentionCurve of the scene (module docstring)."""
    mat = scene["material"]
    c = _core.RetentionCurve()
    c.residual_water = residual_water(scene)
    c.saturated_water = scene["drying"]["w0"]
    c.n = scene["heterogeneity"]["van_genuchten_n"]
    c.median_strain = mat["air_entry_stress"] / mat["E"]
    return c
