"""``turbobearing fmu build``: build the model's FMUs (``turbobearing.fmu.build``)."""

from __future__ import annotations


def register(subparsers) -> None:
    p = subparsers.add_parser("fmu", help="build the FMUs of a model (rotor, bearings, whole system)",
                              description="FMUs for other FMI hosts: see docs/fmus.md.")
    sub = p.add_subparsers(dest="fmu_command", required=True, metavar="ACTION")
    b = sub.add_parser("build", help="build the FMUs of MODEL into --out",
                       description="Build FloatingRingBearing.fmu (one per bearing kind), BeamRotor.fmu and "
                       "TurbochargerSystem.fmu embedding MODEL (FMI 2.0 co-simulation), validated with fmpy.")
    from turbobearing.fmu.build import add_arguments

    add_arguments(b)
    b.set_defaults(func=_build)


def _build(args) -> int:
    from turbobearing.fmu.build import run

    return run(args)
