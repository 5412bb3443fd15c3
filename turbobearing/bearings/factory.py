"""Bearing objects from the bearing descriptions of a model file."""

from __future__ import annotations

import dataclasses

from turbobearing.bearings.axial_linear import AxialLinearBearing
from turbobearing.bearings.axial_load import AxialLoad
from turbobearing.bearings.axial_specs import AxialLinearSpec, ThrustBearingSpec
from turbobearing.bearings.ball_sfd import BallSFDBearing
from turbobearing.bearings.floating_ring import FloatingRingBearing
from turbobearing.bearings.linear import LinearBearing
from turbobearing.bearings.specs import FILM_MODELS, BallSFDSpec, FloatingRingSpec
from turbobearing.bearings.thrust import ThrustBearing
from turbobearing.errors import ParameterError
from turbobearing.rotor.components import LinearSupport


def with_film_model(spec, film: str | None):
    """The description with every film switched to ``film`` ('short', 'database', 'reynolds'); None keeps it."""
    if film is None or not isinstance(spec, (FloatingRingSpec, BallSFDSpec)):
        return spec
    if film not in FILM_MODELS:
        raise ParameterError(f"film = {film!r} is not one of {', '.join(FILM_MODELS)}")
    if isinstance(spec, BallSFDSpec):
        return dataclasses.replace(spec, damper=dataclasses.replace(spec.damper, model=film))
    return dataclasses.replace(spec, inner=dataclasses.replace(spec.inner, model=film),
                               outer=dataclasses.replace(spec.outer, model=film))


def build_bearing(spec, gravity=9.81, film: str | None = None):
    """The bearing object of one description."""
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
        return BallSFDBearing(spec, gravity=gravity)
    raise ParameterError(f"unknown bearing description {type(spec).__name__}")


def build_bearings(model, film: str | None = None) -> list:
    """The bearing objects of a model's ``[[bearing]]`` tables."""
    return [build_bearing(s, model.gravity, film) for s in model.bearings]


def axial_elements(model, total_mass: float) -> list:
    """The axial bearing objects of a model, then its axial load (if any) on a rotor of ``total_mass`` (kg)."""
    out = [build_bearing(s) for s in model.axial_bearings]
    if model.axial_load is not None:
        out.append(AxialLoad(model.axial_load, total_mass))
    return out
