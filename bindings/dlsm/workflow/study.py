"""A study = a base scene + a sweep (lists or a table) + seeds: expanded into runs with readable ids."""
from __future__ import annotations

import itertools
from dataclasses import dataclass, field

from ..errors import SceneError


@dataclass(frozen=True)
class Case:
    """One simulation of a study."""

    study: str
    params: tuple  # ((dotted key, value), ...) of the swept parameters
    seed: int
    overrides: dict = field(default_factory=dict, hash=False, compare=False)

    @property
    def id(self) -> str:
        parts = [f"{short_name(k)}={format_value(v)}" for k, v in self.params]
        return "_".join(parts + [f"seed={self.seed}"])

    @property
    def point_id(self) -> str:
        """The id of the sweep point, without the seed (e.g. for per-setting accuracy probes)."""
        return "_".join(f"{short_name(k)}={format_value(v)}" for k, v in self.params) or "base"


def short_name(key: str) -> str:
    return key.split(".")[-1]


def format_value(v) -> str:
    return f"{v:g}" if isinstance(v, float) else str(v)


def seeds_of(spec: dict) -> list[int]:
    s = spec.get("seeds", 1)
    if isinstance(s, int):
        if s < 1:
            raise SceneError(f"seeds = {s} is invalid: allowed a count >= 1 or a list of seeds")
        return list(range(1, s + 1))
    return [int(v) for v in s]


def sweep_points(spec: dict) -> list[tuple]:
    """Parameter points of a study: the product of `sweep` lists, or the rows of a `table`."""
    if "table" in spec:
        rows = spec["table"]
        keys = list(rows[0])
        for r in rows:
            if list(r) != keys:
                raise SceneError(f"table rows must all have the keys {keys}, got {list(r)}")
        return [tuple((k, r[k]) for k in keys) for r in rows]
    sweep = spec.get("sweep") or {}
    keys = list(sweep)
    return [tuple(zip(keys, combo)) for combo in itertools.product(*(sweep[k] for k in keys))]


def expand_study(name: str, spec: dict) -> list[Case]:
    """All runs of a study, each with its scene overrides (study `set`, swept values, seed)."""
    cases = []
    for point in sweep_points(spec):
        for seed in seeds_of(spec):
            over = dict(spec.get("set") or {})
            over.update(dict(point))
            over["seed"] = seed
            cases.append(Case(name, point, seed, over))
    ids = [c.id for c in cases]
    if len(set(ids)) != len(ids):
        raise SceneError(f"study {name!r} has repeated runs: {sorted(ids)[:3]} ...")
    return cases


def swept_keys(spec: dict) -> list[str]:
    if "table" in spec:
        return list(spec["table"][0])
    return list((spec.get("sweep") or {}).keys())
