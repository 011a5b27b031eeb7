"""Some agents' rows of a batch's state: taken out and put back.

An agent that has not departed, or has arrived, does no work (issue 23 item 1): the fleet
steps the agents on the road as a batch of their own (:meth:`fleet.agent.AgentBatch.subset`),
on their rows of the state (:func:`take`), and puts the stepped rows back (:func:`put`),
into the arrays of the state it stepped from, so that idle agents cost no copy either.

The state is a tree of frozen dataclasses whose arrays are all per agent, with the agent
axis first unless the class names another in ``AGENT_AXES`` (field name to axis). Arrays a
class lists in ``ACCUMULATORS`` are added to in place by a step (so they belong to the
newest state) and are put back in place. Scalars (the clock, the sensors' step count)
are the batch's, not an agent's: the stepped state's are kept.
"""

from __future__ import annotations

from dataclasses import fields, is_dataclass, replace

import numpy as np


def take(value, idx, n: int):
    """``value`` with only the rows ``idx`` of its ``n`` agents."""
    return _walk(value, value, n, lambda array, _, axis, __: np.take(array, idx, axis=axis))


def put(full, rows, idx, n: int, in_place: bool = False, keep_scalars: bool = False):
    """``full`` (of ``n`` agents) with its rows ``idx`` replaced by ``rows`` (a state of
    ``len(idx)`` agents, as :func:`take` gives and a step returns), and ``rows``' scalars
    (``full``'s with ``keep_scalars``). New arrays, or with ``in_place`` ``full``'s own,
    written into (``full`` is then spent); accumulators are always written in place."""

    written: set[int] = set()

    def combine(old, new, axis, accumulator):
        # In place, an array two fields share (a state's ``nav`` is its ``truth`` before its
        # first step) gets its own copy the second time: each takes its own rows.
        if accumulator or (in_place and id(old) not in written):
            written.add(id(old))
            return _assign(old, new, idx, axis)
        return _assign(old.copy(), new, idx, axis)

    return _walk(full, rows, n, combine, scalars_of_first=keep_scalars)


def _assign(target, values, idx, axis: int):
    index = [slice(None)] * target.ndim
    index[axis] = idx
    target[tuple(index)] = values
    return target


def _walk(first, second, n: int, combine, scalars_of_first: bool = False, name: str = "state"):
    """``combine(first_array, second_array, axis, accumulator)`` over the per-agent arrays
    of two state trees of the same shape; a scalar is ``second``'s (or ``first``'s)."""
    if isinstance(first, np.ndarray) and first.ndim:
        return combine(_checked(first, 0, n, name), second, 0, False)
    if not (is_dataclass(first) and not isinstance(first, type)):
        return first if scalars_of_first else second  # a scalar or None: the batch's
    cls = type(first)
    layout = _LAYOUTS.get(cls) or _layout(cls)
    out = {}
    for field_name, axis, accumulator in layout:
        a, b = getattr(first, field_name), getattr(second, field_name)
        if isinstance(a, np.ndarray) and a.ndim:
            out[field_name] = combine(_checked(a, axis, n, field_name), b, axis, accumulator)
        else:
            out[field_name] = _walk(a, b, n, combine, scalars_of_first, f"{cls.__name__}.{field_name}")
    return replace(first, **out)


#: Each state class's fields with their agent axis and whether they accumulate in place.
_LAYOUTS: dict[type, tuple] = {}


def _layout(cls) -> tuple:
    axes, accumulators = getattr(cls, "AGENT_AXES", {}), getattr(cls, "ACCUMULATORS", ())
    layout = tuple((f.name, axes.get(f.name, 0), f.name in accumulators) for f in fields(cls))
    _LAYOUTS[cls] = layout
    return layout


def _checked(array, axis: int, n: int, where: str):
    if array.shape[axis] != n:
        raise ValueError(f"{where} has shape {array.shape}: not one row per agent of {n} on axis {axis}")
    return array
