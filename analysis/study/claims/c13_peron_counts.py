"""C13 (not testable here): the crack counts of the Peron et al. (2009) bar and plates."""
from __future__ import annotations

from dlsm.analysis.study.claims.claim import Claim

SETTINGS: dict = {}
WHY = ("the paper gives no crack counts, only its figures (Figs 5, 9 and 10), and no count read off those "
       "figures or Peron et al.'s is on record here (config/experiments/README.md)")


def statement(s: dict) -> str:
    return ("The model gives the crack counts of the Peron et al. (2009) bar and plates that the paper "
            f"reports. Not testable here: {WHY}.")


def decide(rows, inp) -> dict:
    return rows.row("C13", None, f"not testable here: {WHY}", 0)


CLAIM = Claim("C13", "", "not testable here", SETTINGS, statement, decide, registered="2026-12-17", rule_sha="de57f409b6fc")
