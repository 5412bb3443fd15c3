"""Bearing objects from the bearing descriptions of a model file."""

from __future__ import annotations

import dataclasses

from turbobearing.bearings.ball_sfd import BallSFDBearing
from turbobearing.bearings.floating_ring import FloatingRingBearing
from turbobearing.bearings.linear import LinearBearing
from turbobearing.bearings.specs import FILM_MODELS, BallSFDSpec, FloatingRingSpec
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


def build_bearing(spec, gravity=9.81, film: str | None = None, thrust=None):
    """The bearing object of one description; a ball bearing alone keeps its rigid preload (no partner
    to share a thrust with: ``build_bearings`` sets up the axial load path of a model's ball bearings)."""
    spec = with_film_model(spec, film)
    if isinstance(spec, LinearSupport):
        return LinearBearing.from_support(spec)
    if isinstance(spec, FloatingRingSpec):
        return FloatingRingBearing(spec, gravity=gravity)
    if isinstance(spec, BallSFDSpec):
        return BallSFDBearing(spec, gravity=gravity, thrust=thrust)
    raise ParameterError(f"unknown bearing description {type(spec).__name__}")


def speed_range(model) -> float:
    """Highest shaft speed (rad/s) a model's runs and modal analyses ask of its bearings, with 25 % margin."""
    op = model.operation
    return 1.25 * max([op.speed_start, op.speed_end, *model.campbell_speeds, 0.0])


def build_bearings(model, film: str | None = None) -> list:
    """The bearing objects of a model, the ball bearings with their axial load path (preload and the
    model's thrust shared by the pair, ``ball_axial``)."""
    from turbobearing.bearings.ball_axial import set_axial_tables

    bearings = [build_bearing(s, model.gravity, film, model.thrust) for s in model.bearings]
    balls = [b for b in bearings if isinstance(b, BallSFDBearing)]
    if model.thrust is not None and not balls:
        raise ParameterError(f"model {model.name!r} has a [thrust] table but no ball bearing to carry it")
    set_axial_tables(balls, model.thrust, speed_range(model))
    return bearings
