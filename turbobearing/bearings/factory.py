"""Bearing objects from the bearing descriptions of a model file."""

from __future__ import annotations

import dataclasses

from turbobearing.bearings.axial_linear import AxialLinearBearing
from turbobearing.bearings.axial_specs import AxialLinearSpec, ThrustBearingSpec
from turbobearing.bearings.floating_ring import FloatingRingBearing
from turbobearing.bearings.linear import LinearBearing
from turbobearing.bearings.specs import FILM_MODELS, BallSFDSpec, FloatingRingSpec
from turbobearing.bearings.thrust import ThrustBearing
from turbobearing.errors import ParameterError
from turbobearing.rotor.components import LinearSupport


def with_film_model(spec, film: str | None):
    """The description with every film switched to ``film`` ('short', 'database', 'reynolds'); None keeps it."""
    if film is None or not isinstance(spec, FloatingRingSpec):
        return spec
    if film not in FILM_MODELS:
        raise ParameterError(f"film = {film!r} is not one of {', '.join(FILM_MODELS)}")
    return dataclasses.replace(spec, inner=dataclasses.replace(spec.inner, model=film),
                               outer=dataclasses.replace(spec.outer, model=film))


def build_bearing(spec, gravity=9.81, film: str | None = None):
    spec = with_film_model(spec, film)
    if isinstance(spec, LinearSupport):
        return LinearBearing.from_support(spec)
    if isinstance(spec, FloatingRingSpec):
        return FloatingRingBearing(spec, gravity=gravity)
    if isinstance(spec, ThrustBearingSpec):
        return ThrustBearing(spec)
    if isinstance(spec, AxialLinearSpec):
        return AxialLinearBearing(spec)
    if isinstance(spec, BallSFDSpec):
        raise ParameterError(f"bearing {spec.name!r}: the ball-bearing/SFD model is not available yet; "
                             "its modal stand-in ([bearing.linearized]) serves modes and campbell")
    raise ParameterError(f"unknown bearing description {type(spec).__name__}")
