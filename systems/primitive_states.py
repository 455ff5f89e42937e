"""The primitive state record: what perception publishes (the paper's `/pri_states` message).

Every object is an axis-aligned box in the table plane of the world frame W, given by its minimum and
maximum corner points (X_min, Y_min, X_max, Y_max) in metres, as in section 4.2 of the paper. A tool also
carries its parts: the handle's box and each hook's box, with the end of the handle the hook is at and the
side it sticks out to. The tube carries its inner free space.

Conventions (docs/conventions.md): the tube's axis is W's x axis, its open end faces the robot (-x); "back"
is +x (deeper into the tube), "front" is -x; "left" is +y, "right" is -y, as seen by the robot looking along +x.

The records are frozen dataclasses so that a Drake AbstractValue holding them can be shared and copied safely.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

OBJECT_KINDS = ("cube", "tube", "tool")
HOOK_ENDS = ("back", "front", "middle")
HOOK_SIDES = ("left", "right")


class PrimitiveStateError(ValueError):
    """A primitive state record that is malformed; the message names the field and the value."""


def _check_finite(owner: str, name: str, value: float) -> None:
    if not isinstance(value, int | float) or isinstance(value, bool) or not math.isfinite(value):
        raise PrimitiveStateError(f"{owner}.{name} must be a finite number, got {value!r}")


@dataclass(frozen=True)
class Box2:
    """An axis-aligned rectangle in the table plane: its min and max corner points, metres in W."""

    x_min: float
    y_min: float
    x_max: float
    y_max: float

    def __post_init__(self):
        for name in ("x_min", "y_min", "x_max", "y_max"):
            _check_finite("Box2", name, getattr(self, name))
        if not (self.x_min < self.x_max and self.y_min < self.y_max):
            raise PrimitiveStateError(
                f"Box2 needs x_min < x_max and y_min < y_max, got "
                f"({self.x_min}, {self.y_min}, {self.x_max}, {self.y_max})")

    @property
    def width_x(self) -> float:
        return self.x_max - self.x_min

    @property
    def width_y(self) -> float:
        return self.y_max - self.y_min

    @property
    def center(self) -> tuple[float, float]:
        return (0.5 * (self.x_min + self.x_max), 0.5 * (self.y_min + self.y_max))

    def corners(self) -> tuple[float, float, float, float]:
        return (self.x_min, self.y_min, self.x_max, self.y_max)


@dataclass(frozen=True)
class Hook:
    """One hook of a tool: its box, the end of the handle it is attached to, and the side it points to."""

    box: Box2
    end: str
    side: str

    def __post_init__(self):
        if not isinstance(self.box, Box2):
            raise PrimitiveStateError(f"Hook.box must be a Box2, got {self.box!r}")
        if self.end not in HOOK_ENDS:
            raise PrimitiveStateError(f"Hook.end must be one of {HOOK_ENDS}, got {self.end!r}")
        if self.side not in HOOK_SIDES:
            raise PrimitiveStateError(f"Hook.side must be one of {HOOK_SIDES}, got {self.side!r}")


@dataclass(frozen=True)
class DetectedObject:
    """One detected object. `handle` and `hooks` are set for tools only; `free_space` for the tube only."""

    kind: str
    id: str
    box: Box2
    handle: Box2 | None = None
    hooks: tuple[Hook, ...] = ()
    free_space: Box2 | None = None

    def __post_init__(self):
        if self.kind not in OBJECT_KINDS:
            raise PrimitiveStateError(f"DetectedObject.kind must be one of {OBJECT_KINDS}, got {self.kind!r}")
        if not isinstance(self.id, str) or not self.id or not self.id.isidentifier() or self.id != self.id.lower():
            raise PrimitiveStateError(
                f"DetectedObject.id must be a lower-case identifier (it becomes a Prolog atom), got {self.id!r}")
        if not isinstance(self.box, Box2):
            raise PrimitiveStateError(f"DetectedObject.box of {self.id} must be a Box2, got {self.box!r}")
        if self.kind == "tool":
            if not isinstance(self.handle, Box2):
                raise PrimitiveStateError(f"DetectedObject.handle of tool {self.id} must be a Box2, "
                                          f"got {self.handle!r}")
        elif self.handle is not None or self.hooks:
            raise PrimitiveStateError(f"DetectedObject {self.id} of kind {self.kind} cannot have a handle or hooks")
        if not isinstance(self.hooks, tuple) or not all(isinstance(h, Hook) for h in self.hooks):
            raise PrimitiveStateError(f"DetectedObject.hooks of {self.id} must be a tuple of Hook, got {self.hooks!r}")
        if self.free_space is not None and self.kind != "tube":
            raise PrimitiveStateError(f"DetectedObject {self.id} of kind {self.kind} cannot have a free_space")
        if self.kind == "tube" and not isinstance(self.free_space, Box2):
            raise PrimitiveStateError(f"DetectedObject.free_space of tube {self.id} must be a Box2, "
                                      f"got {self.free_space!r}")


@dataclass(frozen=True)
class PrimitiveStates:
    """Every object seen at one time. `valid` is False, with a `reason`, when perception cannot be trusted
    (for example too little light); then `objects` is empty rather than invented."""

    time: float = 0.0
    objects: tuple[DetectedObject, ...] = ()
    valid: bool = True
    reason: str = ""
    held_tool: str | None = field(default=None)

    def __post_init__(self):
        if not isinstance(self.objects, tuple) or not all(isinstance(o, DetectedObject) for o in self.objects):
            raise PrimitiveStateError(f"PrimitiveStates.objects must be a tuple of DetectedObject, "
                                      f"got {self.objects!r}")
        ids = [o.id for o in self.objects]
        if len(set(ids)) != len(ids):
            raise PrimitiveStateError(f"PrimitiveStates.objects has duplicate ids: {sorted(ids)}")
        if not self.valid and self.objects:
            raise PrimitiveStateError("PrimitiveStates with valid=False must not carry objects")
        if not self.valid and not self.reason:
            raise PrimitiveStateError("PrimitiveStates with valid=False must give a reason")
        if self.held_tool is not None and self.held_tool not in ids:
            raise PrimitiveStateError(f"PrimitiveStates.held_tool {self.held_tool!r} is not among {ids}")

    def of_kind(self, kind: str) -> tuple[DetectedObject, ...]:
        return tuple(o for o in self.objects if o.kind == kind)

    def by_id(self, object_id: str) -> DetectedObject:
        for o in self.objects:
            if o.id == object_id:
                return o
        raise KeyError(f"no object with id {object_id!r}; have {[o.id for o in self.objects]}")
