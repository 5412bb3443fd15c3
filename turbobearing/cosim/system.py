"""A co-simulation system: components (FMUs with start values), connections, master settings."""

from __future__ import annotations

from dataclasses import dataclass, field

from turbobearing.errors import ParameterError

METHODS = ("jacobi", "gauss-seidel", "implicit", "interface")


@dataclass
class Component:
    name: str
    source: str  # path of the .fmu
    start_values: dict = field(default_factory=dict)


@dataclass
class Connection:
    src: str
    src_var: str
    dst: str
    dst_var: str


@dataclass
class System:
    name: str = "system"
    components: dict = field(default_factory=dict)
    connections: list = field(default_factory=list)
    step: float | None = None
    method: str = "interface"
    order: list | None = None
    start_time: float = 0.0
    stop_time: float | None = None

    def add_component(self, name, source, **start_values):
        self.components[name] = Component(name, str(source), dict(start_values))
        return self

    def connect(self, src: str, dst: str):
        """``connect("rotor.turbine.journal.x", "turbine.journal.x")`` (component = first dotted part)."""
        a, _, av = src.partition(".")
        b, _, bv = dst.partition(".")
        for c in (a, b):
            if c not in self.components:
                raise ParameterError(f"unknown component {c!r} in connection {src} -> {dst}")
        self.connections.append(Connection(a, av, b, bv))
        return self

    def to_ssd(self, path, fmu_dir=None):
        from turbobearing.cosim.ssd import write_ssd
        return write_ssd(self, path, fmu_dir)

    @classmethod
    def from_ssd(cls, path):
        from turbobearing.cosim.ssd import read_ssd
        return read_ssd(path)
