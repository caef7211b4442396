"""Errors the Python layer raises for bad scenes (a ValueError, so callers can catch either)."""


class SceneError(ValueError):
    """A scene parameter is missing or outside its allowed range.

    The message names the parameter (dotted path), its value and the allowed range.
    """


def bad(path: str, value, allowed: str) -> SceneError:
    return SceneError(f"{path} = {value!r} is invalid: allowed {allowed}")
