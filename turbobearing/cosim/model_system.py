"""The co-simulation system of a model file: one rotor FMU, one bearing FMU per bearing (radial and
axial), their wiring.

Component names are ``rotor`` and the bearing names of the model (``turbine``, ``compressor``,
``thrust``). Start values: each bearing instance gets the numbers of its own table of the model file (one
FMU file serves both bearings of a kind) and its static load; the rotor gets the speed programme. The
results channels are those of the monolithic model (``AssembledSystem.channels()``), each read from the
component that computes it (the axial load is computed inside the rotor).

The rotor's axial coordinate: an axial bearing's FMU takes the collar's ``journal.z``, ``journal.vz`` and
the shaft speed and returns ``force.z`` and ``friction_torque``; with every method but Jacobi and
Gauss-Seidel also its ``stiffness.zz`` and ``damping.zz``, so the rotor integrates the axial force
linearised over the step (the interface coupling's local journal model is lateral: axially it is the
implicit coupling). A radial bearing kind that carries axial load (ball bearings: its component takes
``journal.z``) is wired the same way on the axial coordinate, besides its lateral wiring.
"""

from __future__ import annotations

import tomllib
from pathlib import Path

from turbobearing.cosim import modelparams as mp
from turbobearing.cosim.interface_model import NAMES as INTERFACE
from turbobearing.cosim.system import System
from turbobearing.errors import ParameterError
from turbobearing.system.assembly import AssembledSystem

ROTOR_FMU = "BeamRotor.fmu"
SYSTEM_FMU = "TurbochargerSystem.fmu"
JOURNAL = ("journal.x", "journal.y", "journal.vx", "journal.vy")
COEFS = ("stiffness.xx", "stiffness.xy", "stiffness.yx", "stiffness.yy",
         "damping.xx", "damping.xy", "damping.yx", "damping.yy")
AXIAL_JOURNAL = ("journal.z", "journal.vz")
AXIAL_COEFS = ("stiffness.zz", "damping.zz")


def bearing_fmus() -> dict[str, str]:
    """Bearing kind -> its FMU file (from ``bearing.BEARING_COMPONENTS``)."""
    from turbobearing.cosim.bearing import BEARING_COMPONENTS

    return {kind: f"{c.fmu_name}.fmu" for kind, c in BEARING_COMPONENTS.items()}


def fmu_files(model) -> list[str]:
    """The FMU files a model's co-simulation needs (one per bearing kind, the rotor, the whole system)."""
    kinds = bearing_fmus()
    return (sorted({kinds[b.kind] for b in model.bearings + model.axial_bearings if b.kind in kinds})
            + [ROTOR_FMU, SYSTEM_FMU])


def system_for_model(model, fmu_dir, step=1e-5, method="interface", operation=None) -> System:
    """``model``: a SystemModel; ``operation``: rotor start values overriding the speed programme
    (e.g. {"operation.from_rpm": 60000.0, ...})."""
    from turbobearing.cosim.bearing import BEARING_COMPONENTS

    fmu_dir = Path(fmu_dir)
    data = tomllib.loads(model.source)
    sysm = System(name=model.name, step=step, method=method)
    rotor_start = dict(operation or {})
    sysm.add_component("rotor", fmu_dir / ROTOR_FMU, **rotor_start)
    loads = AssembledSystem(model, n_modes=None).static_loads()
    fmus = bearing_fmus()
    for i, b in enumerate(model.bearings):
        if b.kind not in fmus:
            raise ParameterError(f"bearing {b.name!r}: no FMU for bearing kind {b.kind!r} (available: {', '.join(fmus)})")
        start = {p.name: p.start for p in mp.bearing_parameters(data, i)}
        start["init.load.x"], start["init.load.y"] = loads[i]
        start["bearing.index"] = i
        sysm.add_component(b.name, fmu_dir / fmus[b.kind], **start)
    for b in model.bearings:
        for q in JOURNAL:
            sysm.connect(f"rotor.{b.name}.{q}", f"{b.name}.{q}")
        sysm.connect("rotor.shaft.speed", f"{b.name}.shaft.speed")
        if model.axial and BEARING_COMPONENTS[b.kind].takes_z():  # the balls on the axial coordinate
            _connect_axial(sysm, b.name)
        if method == "interface":  # the rotor's journal model in, the step's mean force out
            for q in INTERFACE:
                sysm.connect(f"rotor.{b.name}.{q}", f"{b.name}.{q}")
            for q in "xy":
                sysm.connect(f"{b.name}.force_mean.{q}", f"rotor.{b.name}.force.{q}")
            sysm.connect(f"{b.name}.friction_torque", f"rotor.{b.name}.friction_torque")
            continue
        for q in ("force.x", "force.y", "friction_torque") + COEFS:
            sysm.connect(f"{b.name}.{q}", f"rotor.{b.name}.{q}")
    for i, b in enumerate(model.axial_bearings):
        if b.kind not in fmus:
            raise ParameterError(f"axial bearing {b.name!r}: no FMU for bearing kind {b.kind!r} (available: "
                                 f"{', '.join(fmus)})")
        start = {p.name: p.start for p in mp.bearing_parameters(data, i, "axial_bearing")}
        start["bearing.index"] = i
        sysm.add_component(b.name, fmu_dir / fmus[b.kind], **start)
        _connect_axial(sysm, b.name)
        sysm.connect("rotor.shaft.speed", f"{b.name}.shaft.speed")
        sysm.connect(f"{b.name}.friction_torque", f"rotor.{b.name}.friction_torque")
    return sysm


def _connect_axial(sysm, name) -> None:
    """Bearing ``name`` on the rotor's axial coordinate: the journal's z motion in, the axial force and its
    linearisation back."""
    for q in AXIAL_JOURNAL:
        sysm.connect(f"rotor.{name}.{q}", f"{name}.{q}")
    for q in ("force.z",) + AXIAL_COEFS:
        sysm.connect(f"{name}.{q}", f"rotor.{name}.{q}")


def record_map(model) -> list[tuple[str, str, str]]:
    """(results channel, unit, "component.variable") in the monolithic model's channel order (of the
    model; the axial load's channels from the rotor, which computes it)."""
    system = AssembledSystem(model, n_modes=None)
    inner = {b.name for b in system.bearings[len(model.bearings) + len(model.axial_bearings):]}
    out = []
    for ch, unit in system.channels():
        parts = ch.split("/")
        if parts[0] == "rotor":
            src = f"rotor.shaft.{parts[1]}"
        elif parts[0] == "outputs":
            src = f"rotor.{parts[1]}.{parts[2]}"
        elif parts[2].startswith("journal.") or parts[1] in inner:
            src = f"rotor.{parts[1]}.{parts[2]}"
        else:
            src = f"{parts[1]}.{parts[2]}"
        out.append((ch, unit, src))
    return out
