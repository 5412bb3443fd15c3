"""Linear stand-ins for the bearings of a model, for modal analysis and Campbell diagrams."""

from __future__ import annotations

import numpy as np

from turbobearing.errors import ModelFileError
from turbobearing.model.system_model import SystemModel
from turbobearing.rotor.components import LinearSupport


def linear_supports(model: SystemModel) -> list[LinearSupport]:
    """One LinearSupport per bearing: linear bearings as they are, nonlinear ones through the
    ``[bearing.linearized]`` coefficients of the model file."""
    return [_stand_in(model, b) for b in model.bearings]


def _stand_in(model, b) -> LinearSupport:
    if isinstance(b, LinearSupport):
        return b
    if getattr(b, "linearized", None) is not None:
        return LinearSupport(b.name, b.node, np.array(b.linearized.stiffness), np.array(b.linearized.damping))
    raise ModelFileError(f"{model.origin}: bearing {b.name!r} ({b.kind}) has no [bearing.linearized] coefficients for "
                         "modal analysis; add them or use --free")


def speed_supports(model: SystemModel):
    """A function speed (rad/s) -> LinearSupport per bearing for modal analysis at that speed: ball
    bearings linearised at their steady operating point under the rotor's weight, the ball set in series
    with the cartridge on its damper at the synchronous whirl (``BallSFDBearing.support_coefficients``),
    so that critical speeds follow preload, thrust and speed; the other bearings as ``linear_supports``.
    None if the model has no ball bearing (its supports do not depend on speed)."""
    from turbobearing.bearings.ball_axial import axial_position
    from turbobearing.bearings.factory import axial_elements, build_bearings
    from turbobearing.bearings.specs import BallSFDSpec
    from turbobearing.rotor import build_rotor
    from turbobearing.rotor.statics import bearing_reactions

    if not any(isinstance(b, BallSFDSpec) for b in model.bearings):
        return None
    fixed = {b.name: _stand_in(model, b) for b in model.bearings if not isinstance(b, BallSFDSpec)}
    bearings = build_bearings(model)
    rotor = build_rotor(model.rotor)
    loads = bearing_reactions(rotor, [b.node for b in model.bearings], model.gravity)
    axial = bearings + axial_elements(model, rotor.total_mass)

    def at(speed):
        z = axial_position(axial, speed)  # the rotor's thrust shared by the ball bearings
        out = []
        for spec, b, load in zip(model.bearings, bearings, loads):
            if isinstance(spec, BallSFDSpec):
                k, c = b.support_coefficients(load, speed, z=z)
                out.append(LinearSupport(spec.name, spec.node, k, c))
            else:
                out.append(fixed[spec.name])
        return out

    return at

