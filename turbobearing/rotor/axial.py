"""A rotor model with one rigid-body axial coordinate added: for rotors without axial beam DOF that sit in
axial bearings. The lateral (and torsional) model is untouched; every node's ``z`` is the one added
coordinate, carrying the rotor's whole mass and nothing else (the shaft is axially rigid)."""

from __future__ import annotations

import numpy as np
from scipy.linalg import block_diag

from turbobearing.errors import ParameterError
from turbobearing.rotor.model import RotorModel


class RigidAxialRotor(RotorModel):
    """``base`` plus the axial translation z (last coordinate) of mass ``base.total_mass``."""

    def __init__(self, base: RotorModel):
        if base.layout.has("z"):
            raise ParameterError("the rotor already has axial DOF ([rotor] axial = true)")
        self.base = base
        self.layout = base.layout
        self.node_z = base.node_z
        m = base.total_mass
        if not m > 0.0:
            raise ParameterError("a rotor in axial bearings needs mass")
        self.z_index = base.n_dof
        z = np.zeros((1, 1))
        self._set_matrices(block_diag(base.M, [[m]]), block_diag(base.K, z), block_diag(base.C, z),
                           block_diag(base.G, z), block_diag(base.K_spin, z), np.append(base._gravity_unit, 0.0),
                           np.append(base._unb_re, 0.0), np.append(base._unb_im, 0.0))
        self.modal_slice = getattr(base, "modal_slice", slice(0, 0))

    @property
    def total_mass(self) -> float:
        return self.base.total_mass

    def dof(self, node: int, name: str) -> int:
        if name == "z":
            self.layout.check_node(node)
            return self.z_index
        return self.base.dof(node, name)

    @property
    def physical(self) -> RotorModel:
        return self.base.physical

    def expand(self, q) -> np.ndarray:
        return self.base.expand(np.asarray(q)[:self.z_index])

    def _displacement_rows(self, node: int, offset: float) -> np.ndarray:
        return np.concatenate([self.base._displacement_rows(node, offset), np.zeros((2, 1))], axis=1)
