"""Building frozen dataclasses on the per-period paths without their ``__init__``.

A frozen dataclass's ``__init__`` sets each field through ``object.__setattr__`` (≈ 0.2 µs a
field); the messages built every period (setpoints, planner and chase outputs, platform
states) cost ≈ 1–1.5 µs each that way. :func:`positional_builder` gives the same instance for a
third of that: the object made by ``object.__new__`` and its ``__dict__`` filled with the
fields in declaration order, as ``__init__`` leaves it (tests/test_control_period_speed.py
compares them). It is refused for a class whose ``__init__`` does more than assign: one with
``__post_init__`` (its checks would be skipped) or ``__slots__`` (no ``__dict__``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import Any, TypeVar

T = TypeVar("T")


def positional_builder(cls: type[T]) -> Callable[..., T]:
    """``cls(*values)`` for the frozen dataclass ``cls``, every field given, in order."""
    if not (dataclasses.is_dataclass(cls) and cls.__dataclass_params__.frozen):  # type: ignore[attr-defined]
        raise TypeError(f"{cls.__name__} is not a frozen dataclass")
    if hasattr(cls, "__post_init__") or hasattr(cls, "__slots__"):
        raise TypeError(f"{cls.__name__}: its __init__ does more than set the fields")
    names = [f.name for f in dataclasses.fields(cls)]
    # generated, as dataclasses generates __init__: one dict store per field (a generic
    # *args loop costs as much as the __init__ it replaces)
    args = ", ".join(f"v{i}" for i in range(len(names)))
    body = "".join(f"    d[{n!r}] = v{i}\n" for i, n in enumerate(names))
    src = f"def build({args}):\n    obj = new(cls)\n    d = obj.__dict__\n{body}    return obj\n"
    scope: dict[str, Any] = {"new": object.__new__, "cls": cls}
    exec(src, scope)  # the source is made above from the field names only
    build: Callable[..., T] = scope["build"]
    build.__qualname__ = build.__name__ = f"build_{cls.__name__}"
    return build
