"""companion.frozen: the per-period builder gives the constructor's instance, and refuses the
classes whose __init__ does more than set the fields."""

from __future__ import annotations

import dataclasses

import pytest

from companion.frozen import positional_builder


@dataclasses.dataclass(frozen=True)
class _Msg:
    t_s: float
    name: str
    rate_hz: float = 50.0


def test_the_builder_makes_the_constructors_instance() -> None:
    built = positional_builder(_Msg)(1.5, "a", 20.0)
    made = _Msg(1.5, "a", 20.0)
    assert built == made and type(built) is _Msg
    assert list(built.__dict__.items()) == list(made.__dict__.items())  # the fields in order
    with pytest.raises(dataclasses.FrozenInstanceError):
        built.t_s = 2.0  # type: ignore[misc]
    with pytest.raises(TypeError):
        positional_builder(_Msg)(1.5, "a")  # every field is given


def test_classes_with_more_than_field_stores_are_refused() -> None:
    @dataclasses.dataclass
    class Mutable:
        x: float

    @dataclasses.dataclass(frozen=True)
    class Checked:
        x: float

        def __post_init__(self) -> None:
            if self.x < 0.0:
                raise ValueError("x < 0")

    @dataclasses.dataclass(frozen=True, slots=True)
    class Slotted:
        x: float

    for cls in (Mutable, Checked, Slotted, int):
        with pytest.raises(TypeError):
            positional_builder(cls)
