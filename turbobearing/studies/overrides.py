"""A case's model file: the study's model with its overrides, film choice and constant speed written in.

Parameters are addressed by their model-file key path, the names of ``turbobearing.cosim.modelparams``
(the FMU parameters): ``model.gravity_m_per_s2``, ``rotor.rayleigh_alpha_per_s``, ``body[0].mass_kg``,
and for bearings ``<bearing name>.<key path in its table>``, e.g. ``turbine.inner.clearance_um``. A
path may leave out

* the bearing name: ``inner.clearance_um`` addresses that key of every bearing that has it;
* a list index: ``inner.axial_groove.depth_um`` addresses every ``[[bearing.inner.axial_groove]]``
  table (``inner.axial_groove[1].depth_um`` only the second).

Values are written into the TOML document and the text is parsed by the ordinary loader, so an
override gets exactly the checks and messages of a model file.
"""

from __future__ import annotations

import copy
import difflib
import re
import tomllib
from dataclasses import dataclass, replace

from turbobearing.cosim.modelparams import ModelParameter, apply_parameters, bearing_parameters, ensure_tables, rotor_parameters
from turbobearing.cosim.toml_write import dumps
from turbobearing.errors import ParameterError

_SEGMENT = re.compile(r"^([A-Za-z0-9_]+)(\[(\d+)\])?$")
# keys the study itself sets for every case
_OPERATION_SET = frozenset({"kind", "speed_rpm", "from_rpm", "to_rpm", "duration_s"})


def parameter_index(data: dict) -> dict[str, ModelParameter]:
    """Every numeric parameter of a model document by its full name (bearings prefixed by their name)."""
    index = {p.name: p for p in rotor_parameters(data)}
    for i, b in enumerate(data.get("bearing", [])):
        for p in bearing_parameters(data, i):
            if not p.name.startswith("model."):
                full = f"{b.get('name', i)}.{p.name}"
                index[full] = replace(p, name=full)
    return index


def _pattern(path: str) -> re.Pattern:
    parts = []
    for seg in path.split("."):
        m = _SEGMENT.match(seg)
        if not m:
            raise ParameterError(f"parameter path {path!r}: {seg!r} is not a key or key[index]")
        parts.append(re.escape(m.group(1)) + (re.escape(m.group(2)) if m.group(2) else r"(\[\d+\])?"))
    return re.compile(r"\.".join(parts))


def resolve(data: dict, path: str, index: dict[str, ModelParameter] | None = None) -> list[ModelParameter]:
    """The parameters a key path addresses (see the module docstring); a clear error if none."""
    index = parameter_index(data) if index is None else index
    path = path.strip()
    if path.split(".")[0] == "operation" and path.split(".")[-1] in _OPERATION_SET:
        raise ParameterError(f"parameter {path!r} is set by the study (--speeds, --duration/--revolutions, --settle)")
    pat = _pattern(path)
    names = [n for n in index if pat.fullmatch(n)]
    bearings = [b.get("name") for b in data.get("bearing", [])]
    if not names and path.split(".")[0] not in bearings:  # bearing-relative: every bearing's match
        names = [n for n in index if n.split(".")[0] in bearings and pat.fullmatch(n.split(".", 1)[1])]
    if not names:
        plain = sorted({re.sub(r"\[\d+\]", "", n) for n in index})
        near = difflib.get_close_matches(path, plain, n=3, cutoff=0.6)
        raise ParameterError(f"parameter {path!r} is not a numeric key of the model"
                             + (f" (did you mean {', '.join(near)}?)" if near else "")
                             + f"; bearing keys may leave out the bearing name ({', '.join(map(str, bearings)) or 'no bearings'})")
    return [index[n] for n in names]


def groove_of(name: str) -> str | None:
    """The axial groove table a parameter belongs to (``turbine.inner.axial_groove[2]``), or None."""
    m = re.match(r"^(.*\.axial_groove\[\d+\])\.", name)
    return m.group(1) if m else None


def expand_grooves(data: dict) -> dict:
    """A copy with every ``axial_groove`` table of ``count`` > 1 written as ``count`` tables of one groove
    each (the loader's positions, so the same model), so that each groove can take its own values."""
    data = copy.deepcopy(data)
    for b in data.get("bearing", []):
        for film in ("inner", "outer"):
            f = b.get(film)
            if not isinstance(f, dict) or "axial_groove" not in f:
                continue
            out = []
            for g in f["axial_groove"]:
                n = int(g.get("count", 1))
                for k in range(n):
                    one = dict(g, count=1)
                    one["position_deg"] = float(g.get("position_deg", 0.0)) + k * 360.0 / n
                    out.append(one)
            f["axial_groove"] = out
    return data


def set_film(data: dict, film: str | None) -> None:
    """Every film of every floating-ring bearing set to ``film`` (in place); None keeps the file's."""
    if film is None:
        return
    for b in data.get("bearing", []):
        if b.get("kind") == "floating_ring":
            for f in ("inner", "outer"):
                b[f]["film"] = film


def set_constant_speed(data: dict, speed_rpm: float, duration_s: float) -> None:
    """The operation as a constant speed (in place); drive and its controller stay as in the file."""
    op = data.setdefault("operation", {})
    for k in _OPERATION_SET:
        op.pop(k, None)
    data["operation"] = {"kind": "constant", "speed_rpm": float(speed_rpm), "duration_s": float(duration_s), **op}


def check_grooves_modelled(data: dict, params: list[ModelParameter], what: str) -> None:
    """Axial grooves act only in direct Reynolds films: varying one in a short or database film would
    change nothing and look like a finding."""
    names = {b.get("name"): b for b in data.get("bearing", [])}
    for p in params:
        g = groove_of(p.name)
        if g is None:
            continue
        bearing, film = g.split(".")[0], g.split(".")[1]
        model = names[bearing][film].get("film", "short")
        if model != "reynolds":
            raise ParameterError(f"{what}: {p.name} is an axial groove of the {film} film of bearing {bearing!r}, whose "
                                 f"film model is {model!r}; grooves act only in direct Reynolds films "
                                 f"(--film reynolds, or film = \"reynolds\" in [bearing.{film}])")


def apply(data: dict, values: dict[str, float]) -> dict:
    """A copy of the document with each named parameter (full names) set to its value."""
    index = parameter_index(data)
    missing = [n for n in values if n not in index]
    if missing:
        raise ParameterError(f"no parameter {', '.join(missing)} in the model")
    for i in range(len(data.get("bearing", []))):
        data = ensure_tables(data, i)
    return apply_parameters(data, [index[n] for n in values], values)


@dataclass(frozen=True)
class CaseModel:
    """How a case's model file is made from the study's model text."""

    base_text: str
    overrides: dict  # full parameter name -> value (edge units)
    speed_rpm: float
    duration_s: float  # simulated in all (settling included)
    film: str | None = None
    per_groove: bool = False

    def document(self) -> dict:
        data = tomllib.loads(self.base_text)
        if self.per_groove:
            data = expand_grooves(data)
        set_film(data, self.film)
        data = apply(data, self.overrides)
        set_constant_speed(data, self.speed_rpm, self.duration_s)
        return data

    def text(self) -> str:
        return dumps(self.document())
