"""A complete rotor–bearing system as read from a model file (SI throughout)."""

from __future__ import annotations

from dataclasses import dataclass, replace

from turbobearing.bearings.axial_specs import AxialLinearSpec, AxialLoadSpec, ThrustBearingSpec
from turbobearing.bearings.specs import BallSFDSpec, FloatingRingSpec
from turbobearing.rotor.components import BeamRotorSpec, JeffcottRotorSpec, LinearSupport
from turbobearing.speed_profile import SpeedProfile


@dataclass(frozen=True)
class OutputPoint:
    """A named point whose lateral motion is recorded: a node, or an axial offset from it (rigid extension)."""

    name: str
    node: int
    offset: float = 0.0  # m along +z from the node


@dataclass(frozen=True)
class SystemModel:
    name: str
    description: str
    rotor: BeamRotorSpec | JeffcottRotorSpec
    bearings: tuple[LinearSupport | FloatingRingSpec | BallSFDSpec, ...]
    operation: SpeedProfile
    outputs: tuple[OutputPoint, ...]
    gravity: float  # m/s², acting along −y
    campbell_speeds: tuple[float, ...]  # rad/s, default speed grid for modes/Campbell
    source: str  # the model file text, embedded in results and FMUs
    origin: str  # built-in name or file path
    axial_bearings: tuple[ThrustBearingSpec | AxialLinearSpec, ...] = ()
    axial_load: AxialLoadSpec | None = None
    axial: bool = True  # False: no axial coordinate (the ball bearings at their preload, z held at 0)

    def without_axial(self) -> "SystemModel":
        """The model without its axial bearings, load and coordinate (a radial-only study of the same
        rotor)."""
        return replace(self, axial_bearings=(), axial_load=None, axial=False)

    def output(self, name: str) -> OutputPoint:
        for p in self.outputs:
            if p.name == name:
                return p
        raise KeyError(name)
