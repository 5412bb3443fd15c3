"""Static bearing loads: the force the rotor's weight puts on each bearing node."""

from __future__ import annotations

import numpy as np

from turbobearing.errors import ParameterError

_STIFF = 1e12  # N/m: point supports stiff enough to be rigid, soft enough for a well-conditioned solve


def bearing_reactions(rotor, nodes, gravity=9.81) -> list[tuple[float, float]]:
    """(Fx, Fy) in N on each bearing node from the rotor on rigid point supports at ``nodes`` (the load
    a bearing carries; negative Fy = downwards). Two supports make this exact statics; more supports
    share the load by the shaft's flexibility."""
    if len(nodes) == 0:
        raise ParameterError("a static load needs at least one bearing node")
    K = rotor.K.copy()
    for node in nodes:
        for name in ("x", "y", "z"):  # z (when carried) only holds the free axial motion; it is decoupled
            i = rotor.dof(node, name)
            if i >= 0:
                K[i, i] += _STIFF
    try:
        q = np.linalg.solve(K, rotor.gravity_force(gravity))
    except np.linalg.LinAlgError:
        raise ParameterError(f"the rotor is not held by bearings at nodes {list(nodes)} (singular statics)") from None
    return [(_STIFF * q[rotor.dof(n, "x")], _STIFF * q[rotor.dof(n, "y")]) for n in nodes]
