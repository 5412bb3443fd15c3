"""One FMU of a whole co-simulation system: an FMU container made with fmu-manipulation-toolbox.

    from turbobearing.cosim.container import make_container
    system = system_for_model(model, "dist", step=1e-5, method="jacobi")
    make_container(system, "dist/tc.fmu", fmi=2)      # or fmi=3

Any FMI host (FMPy's ``simulate_fmu``, a tool that runs single FMUs only) then runs the rotor and its
bearings as one co-simulation FMU; its internal master is fmu-manipulation-toolbox's (a compiled library
inside the container), not ours.

* **Wiring file**: the system is written as the toolbox's JSON description (the CSV form cannot embed
  one FMU twice, and both bearings are instances of one bearing FMU): the embedded instances
  ``<component>_fmu`` in the system's order, the connections as links, the components' start values.
  The JSON goes into the container's ``documentation/``; with the FMUs next to it,
  ``fmucontainer -container <name>.json -fmu-directory DIR [-fmi 3]`` rebuilds the same container.
* **Interface**: every output of every component is a container output, every parameter a container
  parameter (start: the system's start value, else the FMU's) and every input no connection feeds a
  container input, all named ``<component>.<variable>`` like the master's record names
  (``rotor.compressor_nose.x``, ``turbine.ring.speed``, ``turbine.housing.x``,
  ``turbine.inner.clearance_um``). Not exposed: the interface coupling's signals (the rotor's
  ``<station>.interface.*``, computed when read, and the bearings' ``interface.*``) and, unless
  ``coefficients=True``, the linearised coefficient inputs. The instances carry the ``_fmu`` suffix
  because the container names a link's internal variable ``<instance>.<output>``, which would collide
  with the exposed output of the same name.
* **Metadata** (``describe``): unit (with the FMUs' UnitDefinitions), min, max, nominal and description
  of each variable are the embedded FMU's; author, licence and copyright the FMUs'; the description names
  the components, the coupling and what a container cannot do (the interface and implicit couplings,
  FMU state get/set: the toolbox's container has no state functions). The toolbox's runtime prints
  ``[ERROR] Solver configure....`` at every load; nothing failed (it configures the solver of
  model-exchange FMUs, of which there are none here).
* **Coupling**: ``jacobi`` is the container's parallel mode, ``gauss-seidel`` its sequential mode in the
  order our master uses (``system.order``, else components without direct feedthrough first). Measured
  on tc-ffrb at 30 krpm, 10 µs steps: FMI 2 and FMI 3 containers equal ``Master(method="jacobi")`` bit
  for bit (tests/test_cosim_container.py). The implicit coupling has no container counterpart. As in our master's explicit methods,
  the linearised stiffness/damping connections are left out unless ``coefficients=True``.
* **modelDescription fix**: fmu-manipulation-toolbox 2.0 lists every container output under
  InitialUnknowns, also those with ``initial="exact"``, which FMI forbids (``fmpy validate``: "Expected {}
  but was {...}"); ``fix_initial_unknowns`` removes those entries, FMI 2 and FMI 3.
* An FMI 3 container embeds the same FMI 2 FMUs: only its own interface is FMI 3.
"""

from __future__ import annotations

import json
import logging
import re
import shutil
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from turbobearing.cosim.master import is_coefficient_input
from turbobearing.cosim.system import System
from turbobearing.errors import ParameterError, TurbobearingError

#: our coupling method -> the toolbox's "sequential" flag
CONTAINER_METHODS = {"jacobi": False, "gauss-seidel": True}
INSTANCE_SUFFIX = "_fmu"


class ContainerError(TurbobearingError):
    """fmu-manipulation-toolbox refused the system or failed to build the container."""


def _instance(component: str) -> str:
    return f"{component}{INSTANCE_SUFFIX}.fmu"


def _start_text(value, fmi_type: str) -> str:
    if fmi_type == "Integer":
        return str(int(value))
    if fmi_type == "Boolean":
        return "true" if value else "false"
    if fmi_type == "String":
        return str(value)
    return repr(float(value))


def _interface_signal(var: str) -> bool:
    """A signal of the interface coupling (the rotor's ``<station>.interface.*`` outputs, the bearings'
    ``interface.*`` inputs): a container cannot couple that way (it needs our master)."""
    return ".interface." in f".{var}"


def _unused_input(var: str, coefficients: bool) -> bool:
    """Inputs a container's coupling never uses: the interface signals and, unless asked for, the
    linearised coefficients (the implicit coupling's)."""
    return _interface_signal(var) or (is_coefficient_input(var) and not coefficients)


def wiring(system: System, method: str | None = None, coefficients: bool = False) -> tuple[dict, dict]:
    """The toolbox's JSON description of ``system`` and the FMU files it names ({file name: path})."""
    from fmpy import read_model_description

    from turbobearing.cosim.slaves import feedthrough_outputs

    method = (method or system.method).lower()
    if method not in CONTAINER_METHODS:
        # interface: the bearings step first, and the toolbox's sequential mode hands an FMU no outputs of
        # the FMUs after it before its first step (the bearings would start from shaft speed 0; measured)
        raise ParameterError(f"an FMU container couples by {' or '.join(CONTAINER_METHODS)}, not {method!r} "
                             "(the implicit and interface couplings need turbobearing.cosim.Master)")
    if system.step is None:
        raise ParameterError("the system has no communication step (System.step): the container needs one")
    step = float(system.step)
    if not step > 0.0:
        raise ParameterError(f"communication step System.step = {system.step!r} s must be positive")
    files: dict[str, Path] = {}
    mds = {}
    for name, comp in system.components.items():
        src = Path(comp.source).resolve()
        if not src.is_file():
            raise ParameterError(f"component {name!r}: FMU {src} does not exist")
        if files.get(src.name, src) != src:
            raise ParameterError(f"component {name!r}: FMU file name {src.name!r} is used by two different files "
                                 f"({files[src.name]} and {src}); the container names embedded FMUs by file name")
        files[src.name] = src
        mds[name] = read_model_description(str(src), validate=False)
    # scheduling order (sequential mode steps the FMUs in this order): the master's default
    names = list(system.components)
    no_ft = [n for n in names if not feedthrough_outputs(mds[n])]
    order = list(system.order or (no_ft + [n for n in names if n not in no_ft]))
    if sorted(order) != sorted(names):
        raise ParameterError(f"System.order {order} does not list each component once ({', '.join(names)})")

    links, fed = [], set()
    for c in system.connections:
        if is_coefficient_input(c.dst_var) and not coefficients:
            continue
        links.append([_instance(c.src), c.src_var, _instance(c.dst), c.dst_var])
        fed.add((c.dst, c.dst_var))
    inputs, outputs, starts = [], [], []
    for name in order:
        for v in mds[name].modelVariables:
            if v.causality == "output":
                if not _interface_signal(v.name):  # the rotor computes them when read: a cost for nothing here
                    outputs.append([_instance(name), v.name, f"{name}.{v.name}"])
            elif v.causality == "parameter":
                inputs.append([f"{name}.{v.name}", _instance(name), v.name])
            elif v.causality == "input" and (name, v.name) not in fed and not _unused_input(v.name, coefficients):
                inputs.append([f"{name}.{v.name}", _instance(name), v.name])
        types = {v.name: v.type for v in mds[name].modelVariables}
        for k, val in system.components[name].start_values.items():
            if k not in types:
                raise ParameterError(f"component {name!r}: start value for {k!r}, which its FMU does not have")
            starts.append([_instance(name), k, _start_text(val, types[k])])
    description = {
        "step_size": step,
        "sequential": CONTAINER_METHODS[method],
        "mt": False,  # one thread per FMU is ~10x slower with Python FMUs: they all wait for one GIL
        "auto_link": False, "auto_input": False, "auto_output": False, "auto_parameter": False,
        "auto_local": False,
        "fmu": [_instance(n) for n in order],
        "path": {_instance(n): Path(system.components[n].source).name for n in order},
        "link": links, "input": inputs, "output": outputs, "start": starts,
    }
    return description, files


def make_container(system: System, out, fmi: int = 2, method: str | None = None, coefficients: bool = False) -> Path:
    """Build the FMU container ``out`` (.fmu) of ``system`` with FMI ``fmi`` (2 or 3) interface and
    coupling ``method`` (default ``system.method``: jacobi or gauss-seidel); returns its path."""
    from fmu_manipulation_toolbox.assembly import Assembly, AssemblyError
    from fmu_manipulation_toolbox.container import FMUContainerError

    if fmi not in (2, 3):
        raise ParameterError(f"fmi = {fmi!r}: an FMU container has an FMI 2 or FMI 3 interface")
    out = Path(out)
    if out.suffix != ".fmu":
        raise ParameterError(f"container file {out} must end in .fmu")
    description, files = wiring(system, method, coefficients)
    # the container's model identifier (and binary name) is the description's stem: a C identifier
    ident = re.sub(r"\W", "_", out.stem)
    if not re.match(r"[A-Za-z_]", ident):
        ident = f"c_{ident}"
    description["name"] = f"{ident}.fmu"
    log = _Capture()
    tool_logger = logging.getLogger("fmu_manipulation_toolbox")
    with tempfile.TemporaryDirectory(prefix="tbcontainer_") as d:
        d = Path(d)
        for fname, src in files.items():  # the FMUs next to the description, so it is portable
            shutil.copyfile(src, d / fname)
        (d / f"{ident}.json").write_text(json.dumps(description, indent=1), encoding="utf-8")
        # the toolbox logs a line per unconnected port (hundreds here) and no one reads INFO: keep them
        # for the error message only
        level, propagate = tool_logger.level, tool_logger.propagate
        tool_logger.addHandler(log)
        tool_logger.setLevel(logging.INFO)
        tool_logger.propagate = False
        try:
            Assembly(f"{ident}.json", fmu_directory=d).make_fmu(fmi_version=fmi)
        except (AssemblyError, FMUContainerError) as e:
            raise ContainerError(f"fmu-manipulation-toolbox could not build {out.name}: "
                                 f"{getattr(e, 'reason', e)}\n{log.errors()}") from None
        finally:
            tool_logger.removeHandler(log)
            tool_logger.setLevel(level)
            tool_logger.propagate = propagate
        built = d / f"{ident}.fmu"
        if not built.is_file():
            raise ContainerError(f"fmu-manipulation-toolbox wrote no {built.name}\n{log.errors()}")
        order = [f[:-len(_instance(""))] for f in description["fmu"]]
        how = (method or system.method).lower()
        _rewrite_model_description(built, lambda root: (fix_initial_unknowns(root),
                                                         describe(root, system, how, order, files)))
        out.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(str(built), out)
    return out


class _Capture(logging.Handler):
    def __init__(self):
        super().__init__()
        self.records: list[logging.LogRecord] = []

    def emit(self, record):
        self.records.append(record)

    def errors(self) -> str:
        # unconnected inputs are logged as errors but are intended (housing inputs: rigid housing)
        lines = [r.getMessage() for r in self.records if r.levelno >= logging.ERROR and "is not connected" not in r.getMessage()]
        return "\n".join(f"  {m}" for m in lines[-10:])


def fix_initial_unknowns(root: ET.Element) -> None:
    """Remove the InitialUnknowns entries of outputs with ``initial="exact"`` from the modelDescription
    ``root``. FMI 2 §2.2.8 / FMI 3 §2.4.8: InitialUnknowns lists the outputs with initial "approx" or
    "calculated" only; fmu-manipulation-toolbox 2.0 lists all."""
    structure = root.find("ModelStructure")
    if structure is None:
        return
    if root.get("fmiVersion", "").startswith("3"):
        by_vr = {v.get("valueReference"): v for v in root.find("ModelVariables")}
        for u in structure.findall("InitialUnknown"):
            v = by_vr.get(u.get("valueReference"))
            if v is not None and v.get("causality") == "output" and v.get("initial", "calculated") == "exact":
                structure.remove(u)
    else:
        variables = root.find("ModelVariables").findall("ScalarVariable")
        unknowns = structure.find("InitialUnknowns")
        if unknowns is not None:
            for u in list(unknowns):
                v = variables[int(u.get("index")) - 1]  # FMI 2 indices are 1-based positions
                if v.get("causality") == "output" and v.get("initial", "calculated") == "exact":
                    unknowns.remove(u)
            if len(unknowns) == 0:  # the schema wants at least one Unknown in the element
                structure.remove(unknowns)


def describe(root: ET.Element, system: System, method: str, order: list[str], files: dict[str, Path]) -> None:
    """Give the container's variables what the embedded FMUs say of them: unit (with the FMUs'
    UnitDefinitions), min, max, nominal and description, for the exposed ``<component>.<variable>`` and
    the link variables ``<component>_fmu.<variable>``; the container's author, licence and copyright
    from the FMUs, and a description naming the components, the coupling and what the container cannot."""
    fmi3 = root.get("fmiVersion", "").startswith("3")
    units: dict[str, ET.Element] = {}
    info: dict[str, dict[str, ET.Element]] = {}  # component -> variable name -> its <Real> (FMI 2) element
    heads = []
    for name in order:
        src = Path(system.components[name].source)
        with zipfile.ZipFile(src) as z:
            md = ET.fromstring(z.read("modelDescription.xml"))
        heads.append(md)
        for u in md.iter("Unit"):
            units.setdefault(u.get("name"), u)
        info[name] = {v.get("name"): v for v in md.find("ModelVariables")}
    used = set()
    for v in root.find("ModelVariables"):
        comp, _, var = (v.get("name") or "").partition(".")
        comp = comp[:-len(INSTANCE_SUFFIX)] if comp.endswith(INSTANCE_SUFFIX) and comp[:-len(INSTANCE_SUFFIX)] in info else comp
        src = info.get(comp, {}).get(var)
        if src is None:
            continue
        if src.get("description"):
            v.set("description", f"{comp}: {src.get('description')}")
        typed = next((e for e in src if e.tag in ("Real", "Integer")), None)  # the FMUs' FMI 2 type element
        if typed is None:
            continue
        target = v if fmi3 else v.find(typed.tag)
        if target is None:
            continue
        for attr in ("unit", "min", "max", "nominal"):
            if typed.get(attr) is not None:
                target.set(attr, typed.get(attr))
        if typed.get("unit"):
            used.add(typed.get("unit"))
    if used:
        defs = root.find("UnitDefinitions")
        if defs is None:
            defs = ET.Element("UnitDefinitions")
            anchor = root.find("CoSimulation")
            root.insert(list(root).index(anchor) + 1 if anchor is not None else 0, defs)
        have = {u.get("name") for u in defs}
        for n in sorted(used - have):
            if n in units:
                defs.append(units[n])
    head = heads[0]
    for attr in ("author", "license", "copyright"):
        if head.get(attr):
            root.set(attr, head.get(attr))
    parts = ", ".join(f"{n} ({Path(system.components[n].source).name})" for n in order)
    how = ("parallel: every FMU steps on the outputs of the last communication point (Jacobi)"
           if not CONTAINER_METHODS[method] else f"sequential in the order {', '.join(order)} (Gauss-Seidel)")
    root.set("description", f"turbobearing co-simulation system {system.name!r} as one FMU container "
                            f"(fmu-manipulation-toolbox): {parts}; coupling {how}, communication step "
                            f"{float(system.step):g} s. turbobearing's default interface coupling and the implicit "
                            "one need turbobearing.cosim.Master; no FMU state get/set.")


def _rewrite_model_description(fmu: Path, edit) -> None:
    """Apply ``edit(root)`` to the modelDescription of ``fmu`` (rewritten in place)."""
    with zipfile.ZipFile(fmu) as z:
        members = [(i, z.read(i.filename)) for i in z.infolist()]
    md = next(data for i, data in members if i.filename == "modelDescription.xml")
    root = ET.fromstring(md)
    edit(root)
    text = ET.tostring(root, encoding="UTF-8", xml_declaration=True)
    tmp = fmu.with_name(fmu.name + ".tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for info, data in members:
            z.writestr(info, text if info.filename == "modelDescription.xml" else data)
    tmp.replace(fmu)
