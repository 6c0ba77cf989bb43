"""Scenario documents from Python arguments.

A scenario is the JSON document the command line reads (``bha``, ``duration``,
``output_interval``, ``window``, ``parameters``, ``inputs``, ``stop``, ``profiles``), given as a dict, a path to a JSON file, or nothing
(the built-in default: DR, the documented defaults, 60 s). Keywords add to it or override
it: ``bha`` (the string in dimensions, replacing the document's: see :func:`drillsim.bha`),
``duration``, ``output_interval``, ``window``, ``profiles`` (times of the pipe's profiles),
``parameters``, ``inputs`` and ``stop`` (a
bit run's stopping rules: ``wearflat``, ``drilled``, ``rop_floor``, ``rop_window``) as in the
document, ``wob`` (the applied weight W_0 in N, in place of the hookload: the hookload is
then the string's buoyed weight less it), and any FMI variable name, e.g. ``hookload=440e3`` or
``**{"regulator.enabled": False}``. A double underscore stands for the dot
(``regulator__enabled=False``). An input given as a number is constant; one given as
``[[t0, v0], [t1, v1], ...]`` is piecewise linear in time (linear between points, held
after the last one), exactly as in scenario files.
"""

from __future__ import annotations

import json
import math
import os
from typing import Any, Mapping

from . import _native

_TOP_LEVEL = ("duration", "output_interval", "window", "bha", "profiles")
# Objects whose fields a keyword adds to (``stop={"wearflat": 3e-3}``: a bit run's rules).
_OBJECTS = ("parameters", "inputs", "stop")


def _table():
    return {row[0]: row for row in _native.variables()}


_VARIABLES = _table()


def _plain(value: Any) -> Any:
    """Numpy scalars and arrays as plain JSON values (floats keep every bit: json uses repr)."""
    if hasattr(value, "tolist"):
        return value.tolist()
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    return value


def _no_duplicates(pairs):
    """An object of a scenario file, refusing a key given twice (as the library does)."""
    out = {}
    for key, value in pairs:
        if key in out:
            raise ValueError(f"scenario file: duplicate key `{key}`")
        out[key] = value
    return out


def load(scenario) -> dict:
    """The scenario as a dict: ``None`` (the defaults), a dict, or a path to a JSON file
    (read by the library: a regular file of at most 16 MiB; a key given twice is refused)."""
    if scenario is None:
        return {}
    if isinstance(scenario, Mapping):
        return json.loads(json.dumps(_plain(dict(scenario))))
    if isinstance(scenario, (str, os.PathLike)):
        text = _native.read_scenario(os.fspath(scenario))
        return json.loads(text, object_pairs_hook=_no_duplicates)
    raise TypeError(f"scenario must be None, a dict or a path, not {type(scenario).__name__}")


def document(scenario=None, **keywords) -> dict:
    """The scenario document of ``scenario`` with ``keywords`` applied (see the module doc)."""
    doc = load(scenario)
    for key, value in keywords.items():
        value = _plain(value)
        if key in _TOP_LEVEL:
            doc[key] = value
        elif key in _OBJECTS:
            doc.setdefault(key, {}).update(value)
        elif key == "wob":
            # The applied weight in place of the hookload (a scenario input, not an FMU's).
            inputs = doc.setdefault("inputs", {})
            inputs.pop("hookload", None)
            inputs["wob"] = value
        else:
            name = key.replace("__", ".")
            row = _VARIABLES.get(name)
            if row is None:
                raise ValueError(
                    f"`{key}`: not a scenario field (bha, duration, output_interval, window, "
                    "profiles, parameters, inputs, stop) nor a variable name (drillsim.variables())"
                )
            causality = row[1]
            if causality == "output":
                raise ValueError(f"`{name}` is an output; only parameters and inputs can be set")
            doc.setdefault("inputs" if causality == "input" else "parameters", {})[name] = value
    return doc


def _non_finite(value, path: str):
    """The path of the first NaN or infinity in a document (``parameters.well.survey[1][1]``),
    or None."""
    if isinstance(value, float) and not math.isfinite(value):
        return path
    if isinstance(value, dict):
        items = ((f"{path}.{k}" if path else str(k), v) for k, v in value.items())
    elif isinstance(value, (list, tuple)):
        items = ((f"{path}[{i}]", v) for i, v in enumerate(value))
    else:
        return None
    for p, v in items:
        found = _non_finite(v, p)
        if found:
            return found
    return None


def to_json(doc: dict) -> str:
    """The document as JSON, which has no NaN or infinity: one is refused by its field."""
    field = _non_finite(doc, "")
    if field:
        raise ValueError(f"scenario field `{field}`: must be a finite number (JSON has no NaN or infinity)")
    return json.dumps(doc, allow_nan=False)
