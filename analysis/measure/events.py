"""The kinds of failure event in a run's event log (``event_kind``), named once for all of analysis.

The engine logs two kinds of event per bond: the water bond fails (air entry, the meniscus
retreats) or the spring breaks (a crack). When the compiled engine exports ``dlsm._core.EventKind``
the values are taken from it, so analysis and engine cannot disagree; otherwise the values the
run files have always used.
"""
from __future__ import annotations

from dlsm import _core

_ENGINE_KINDS = getattr(_core, "EventKind", None)

#: Event kind of a water-bond failure (air entry at that bond).
WATER_BOND_FAILURE = int(_ENGINE_KINDS.water_bond_failure) if _ENGINE_KINDS is not None else 1
#: Event kind of a spring failure (the bond breaks: a crack).
SPRING_FAILURE = int(_ENGINE_KINDS.spring_failure) if _ENGINE_KINDS is not None else 2
