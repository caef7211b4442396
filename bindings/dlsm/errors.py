"""Errors the Python layer raises for bad input (a ValueError, so callers can catch either), and the
one "did you mean" suggestion that every refusal of an unknown name gives."""
from __future__ import annotations

import difflib


class SceneError(ValueError):
    """A scene parameter is missing or outside its allowed range.

    The message names the parameter (dotted path), its value and the allowed range.
    """


def bad(path: str, value, allowed: str) -> SceneError:
    return SceneError(f"{path} = {value!r} is invalid: allowed {allowed}")


def closest(name, options) -> str | None:
    """The option closest to `name` (difflib's ratio at least 0.6), or None."""
    close = difflib.get_close_matches(str(name), [str(o) for o in options], n=1, cutoff=0.6)
    return close[0] if close else None


def suggestion(name, options) -> str:
    """' (did you mean X?)' for the option closest to `name`, or ''."""
    close = closest(name, options)
    return f" (did you mean {close!r}?)" if close else ""
