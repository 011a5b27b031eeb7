"""Input rules shared by experiment files and drive configs, as pydantic types, and
pydantic's errors as one line each: the file, the dotted key, the value, what is allowed.

TOML has no types beyond what it writes, so the rules are strict: a number is a finite
int or float (not a bool), a whole number is an int, a flag is ``true`` or ``false``.
"""

from __future__ import annotations

import difflib
import math
from typing import Annotated

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError


class InputError(ValueError):
    """Bad input from a user: one line naming the file, the key, the value and the fix."""


def _number(value):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError("must be a number")
    if not math.isfinite(value):
        raise ValueError("must be a finite number")
    return float(value)


def _whole(value):
    if isinstance(value, bool) or not isinstance(value, int):
        raise ValueError("must be a whole number")
    return value


def _flag(value):
    if not isinstance(value, bool):
        raise ValueError("must be true or false")
    return value


def Number(**bounds):  # noqa: N802 (a type)
    """A finite number within ``bounds`` (pydantic's ``gt``, ``ge``, ``lt``, ``le``)."""
    return Annotated[float, BeforeValidator(_number), Field(allow_inf_nan=False, **bounds)]


def Whole(lo: int, hi: int):  # noqa: N802 (a type)
    """A whole number in ``[lo, hi]``."""
    return Annotated[int, BeforeValidator(_whole), Field(ge=lo, le=hi)]


Flag = Annotated[bool, BeforeValidator(_flag)]
Positive = Number(gt=0)


class Strict(BaseModel):
    """A table whose every key is known."""

    model_config = ConfigDict(extra="forbid")


def say(value) -> str:
    """A value as a user wrote it, cut to fit one line."""
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def did_you_mean(name: str, choices) -> str:
    """``did you mean 'x'? use one of [...]`` for an unknown name."""
    close = difflib.get_close_matches(name, list(choices), n=1)
    hint = f"did you mean {close[0]!r}? " if close else ""
    return f"{hint}use one of {sorted(choices)}"


def known_keys(tables: dict[str, type[BaseModel]]) -> dict[str, list[str]]:
    """The keys of each table, by its dotted name (``""`` for the top level)."""
    return {name: list(model.model_fields) for name, model in tables.items()}


def error_line(file, error: dict, known: dict[str, list[str]]) -> str:
    """One pydantic error as one line: file, dotted key, value, what is allowed."""
    loc = [part for part in error["loc"] if not str(part).startswith(("function-", "literal["))]
    key = "".join(f"[{part}]" if isinstance(part, int) else f".{part}" for part in loc).lstrip(".")
    loc = [str(part) for part in loc]
    message = error["msg"].replace("Value error, ", "").replace("Input should be", "must be")
    message = message.replace("List should have", "must have").replace(" after validation", "")
    if error["type"] == "extra_forbidden":
        choices = known.get(".".join(loc[:-1]), [])
        return f"{file}: {key} = {say(error['input'])}: is not a known key; {did_you_mean(loc[-1], choices)}"
    if error["type"] == "missing":
        return f"{file}: {key}: is required"
    if error["type"] == "model_type":
        return f"{file}: {key} = {say(error['input'])}: must be a table ([{key}])"
    return f"{file}: {key} = {say(error['input'])}: {message}"


def validate(model: type[BaseModel], raw: dict, file, known: dict[str, list[str]]):
    """``raw`` as ``model``, or the first broken rule as an :class:`InputError`."""
    try:
        return model.model_validate(raw)
    except ValidationError as exc:
        raise InputError(error_line(file, exc.errors()[0], known)) from None
