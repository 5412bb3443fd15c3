"""SSP 1.0 system structure files (.ssd) for co-simulation systems: written for other hosts, read back.

* Components with Connectors typed from each FMU's modelDescription (with units, defined in ssd:Units
  from the FMUs' UnitDefinitions), Connections, start values as
  ParameterBindings to ``<component>_start.ssv`` files (inline ParameterValues are valid SSP but
  segfault libcosim 0.0.6), ``ssd:DefaultExperiment``.
* Master settings (method, order, step) go to a system annotation ``org.turbobearing.cosim`` (SSP 1.0 has
  no element for them); the step also as the OSP ``FixedStepAlgorithm`` annotation, the only place
  libcosim reads it from (without it ``CosimExecution.from_ssp_file`` segfaults).
* ``write_ssp`` zips the .ssd and the FMUs (``resources/``) into an .ssp archive.
* What a host reproduces: an SSP 1.0 host steps the connections as its own master does (libcosim: fixed
  step Jacobi). The file's ``description`` says which coupling it was written for and whether such a host
  reproduces it (``COUPLING_NOTE``): the Jacobi coupling yes (libcosim equals our master to 1e-10,
  tests/test_cosim_hosts.py); the interface, Gauss-Seidel and implicit couplings no, their step order
  lives only in the annotation.
"""

from __future__ import annotations

import os
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from fmpy import read_model_description

from turbobearing.cosim.system import Component, Connection, System
from turbobearing.errors import TurbobearingError

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "tb": "urn:turbobearing:cosim",  # our annotation namespace
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",  # libcosim reads the step here
}
ANNOTATION_TYPE = "org.turbobearing.cosim"
for _p, _u in NS.items():
    ET.register_namespace(_p, _u)


COUPLING_NOTE = {
    "jacobi": "Jacobi coupling: every connection is used, all outputs are read at the communication point, then all "
              "inputs set, then every FMU steps. A fixed-step Jacobi host (libcosim) reproduces turbobearing's run.",
    "gauss-seidel": "Gauss-Seidel coupling: the FMUs step one after the other in the order of the annotation "
                    "org.turbobearing.cosim, which SSP 1.0 cannot express; a Jacobi host (libcosim) runs these "
                    "connections as a Jacobi step instead and does not reproduce turbobearing's run.",
    "implicit": "implicit coupling: outputs passed on in feedthrough order and the bearings' stiffness and damping "
                "connections used within the step (annotation org.turbobearing.cosim); a Jacobi host (libcosim) "
                "runs these connections as a Jacobi step and does not reproduce turbobearing's run.",
    "interface": "interface coupling (turbobearing's default): the bearings step first on the rotor's journal model "
                 "(the interface.* connections) and the rotor then holds their step-mean forces (force_mean.*); the "
                 "order is in the annotation org.turbobearing.cosim, which SSP 1.0 cannot express. A Jacobi host "
                 "(libcosim) runs these connections as a Jacobi step and does not reproduce turbobearing's run "
                 "(measured 3.5 percent off on the nose y after 10 ms); for such a host write the file with "
                 "--coupling jacobi.",
}


def _q(prefix, tag):
    return f"{{{NS[prefix]}}}{tag}"


def _fmu_connectors(fmu, units: dict):
    """The FMU's connectors (name, causality, type, unit); its unit definitions go into ``units``."""
    md = read_model_description(fmu, validate=False)
    for u in md.unitDefinitions:
        units.setdefault(u.name, u.baseUnit)
    return [(v.name, v.causality, v.type, v.unit) for v in md.modelVariables
            if v.causality in ("input", "output", "parameter")]


_BASE_UNIT_ATTRS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad", "factor", "offset")


def _units_element(units: dict) -> ET.Element:
    """ssd:Units: every unit a connector names, with its SI base units (SSP 1.0 §5.4, the FMI 2 form)."""
    el = ET.Element(_q("ssd", "Units"))
    for name in sorted(units):
        base = units[name]
        attrs = {}
        for a in _BASE_UNIT_ATTRS:
            value = getattr(base, a, None) if base is not None else None
            default = 1.0 if a == "factor" else 0.0
            if value is not None and float(value) != default:
                attrs[a] = repr(float(value)) if a in ("factor", "offset") else str(int(float(value)))
        ET.SubElement(ET.SubElement(el, _q("ssc", "Unit"), {"name": name}), _q("ssc", "BaseUnit"), attrs)
    return el


def write_ssd(system: System, path, fmu_dir=None, inline_parameters=False):
    """Write SSP 1.0 SystemStructure.ssd; start values go to <component>_start.ssv files
    next to it (or inline with ``inline_parameters=True``)."""
    path = Path(path)
    root = ET.Element(_q("ssd", "SystemStructureDescription"), {
        "version": "1.0", "name": system.name, "generationTool": "turbobearing", "author": "turbobearing developers",
        "license": "MIT", "description": f"Written for the {COUPLING_NOTE.get(system.method, system.method)}"})
    sysel = ET.SubElement(root, _q("ssd", "System"), {"name": system.name})
    elements = ET.SubElement(sysel, _q("ssd", "Elements"))
    units: dict = {}  # unit name -> base unit, from the FMUs' UnitDefinitions
    used: set[str] = set()
    for comp in system.components.values():
        fmu = Path(comp.source)
        ce = ET.SubElement(elements, _q("ssd", "Component"), {
            "name": comp.name, "type": "application/x-fmu-sharedlibrary",
            # fmu_dir: folder name the FMUs will be in (SSP archive: "resources");
            # None: path of the FMU relative to the .ssd's folder (sources resolve against it)
            "source": f"{fmu_dir}/{fmu.name}" if fmu_dir else
                      Path(os.path.relpath(fmu.resolve(), path.resolve().parent)).as_posix()})
        conns = ET.SubElement(ce, _q("ssd", "Connectors"))
        connectors = _fmu_connectors(fmu, units)
        types = {name: typ for name, _, typ, _ in connectors}
        for name, causality, typ, unit in connectors:
            if unit:
                used.add(unit)
            c = ET.SubElement(conns, _q("ssd", "Connector"), {"name": name, "kind": causality})
            ET.SubElement(c, _q("ssc", typ), {"unit": unit} if unit else {})
        if comp.start_values:
            pbs = ET.SubElement(ce, _q("ssd", "ParameterBindings"))
            ps = ET.Element(_q("ssv", "ParameterSet"), {"version": "1.0", "name": f"{comp.name}_start"})
            pars = ET.SubElement(ps, _q("ssv", "Parameters"))
            for k, v in comp.start_values.items():
                p = ET.SubElement(pars, _q("ssv", "Parameter"), {"name": k})
                if types.get(k) == "Integer":
                    ET.SubElement(p, _q("ssv", "Integer"), {"value": str(int(v))})
                else:
                    ET.SubElement(p, _q("ssv", "Real"), {"value": repr(float(v))})
            if inline_parameters:
                pb = ET.SubElement(pbs, _q("ssd", "ParameterBinding"))
                ET.SubElement(pb, _q("ssd", "ParameterValues")).append(ps)
            else:
                # libcosim 0.0.6 segfaults on inline ParameterValues; an external .ssv works
                ssv = f"{comp.name}_start.ssv"
                ET.SubElement(pbs, _q("ssd", "ParameterBinding"), {"source": ssv})
                ET.indent(ps)
                ET.ElementTree(ps).write(path.parent / ssv, encoding="UTF-8", xml_declaration=True)
    cons = ET.SubElement(sysel, _q("ssd", "Connections"))
    for c in system.connections:
        ET.SubElement(cons, _q("ssd", "Connection"), {
            "startElement": c.src, "startConnector": c.src_var, "endElement": c.dst, "endConnector": c.dst_var})
    # master settings: SSP 1.0 has no standard element for them -> system-level annotation
    ann = ET.SubElement(ET.SubElement(sysel, _q("ssd", "Annotations")), _q("ssc", "Annotation"),
                        {"type": ANNOTATION_TYPE})
    attrs = {"method": system.method}
    if system.step is not None:
        attrs["stepSize"] = repr(system.step)
    if system.order:
        attrs["order"] = " ".join(system.order)
    ET.SubElement(ann, _q("tb", "Master"), attrs)
    if used:
        root.append(_units_element({u: units.get(u) for u in used}))
    de = {"startTime": repr(system.start_time)}
    if system.stop_time is not None:
        de["stopTime"] = repr(system.stop_time)
    dee = ET.SubElement(root, _q("ssd", "DefaultExperiment"), de)
    if system.step is not None:
        # libcosim's SSP loader takes the step only from this annotation (and segfaults
        # in cosim_ssp_execution_create when there is none)
        a = ET.SubElement(ET.SubElement(dee, _q("ssd", "Annotations")), _q("ssc", "Annotation"),
                          {"type": "com.opensimulationplatform"})
        ET.SubElement(ET.SubElement(a, _q("osp", "Algorithm")), _q("osp", "FixedStepAlgorithm"),
                      {"baseStepSize": repr(system.step)})
    ET.indent(root)
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)
    return path


def read_ssd(path) -> System:
    path = Path(path)
    root = ET.parse(path).getroot()
    if root.tag != _q("ssd", "SystemStructureDescription"):
        raise TurbobearingError(f"{path}: not an SSP 1.0 SystemStructureDescription")
    sysel = root.find("ssd:System", NS)
    system = System(name=sysel.get("name", root.get("name", "system")))
    for ce in sysel.findall("ssd:Elements/ssd:Component", NS):
        src = ce.get("source")
        if "://" not in src and not Path(src).is_absolute():
            src = str((path.parent / src).resolve())
        sv = {}
        for pb in ce.findall("ssd:ParameterBindings/ssd:ParameterBinding", NS):
            if pb.get("source"):
                pset = ET.parse(path.parent / pb.get("source")).getroot()
            else:
                pset = pb.find("ssd:ParameterValues/ssv:ParameterSet", NS)
            prefix = pb.get("prefix", "")
            for p in pset.findall("ssv:Parameters/ssv:Parameter", NS):
                r = p.find("ssv:Real", NS)
                if r is None:
                    r = p.find("ssv:Integer", NS)
                if r is not None:
                    name = p.get("name")
                    sv[name[len(prefix):] if prefix and name.startswith(prefix) else name] = float(r.get("value"))
        system.components[ce.get("name")] = Component(ce.get("name"), src, sv)
    for c in sysel.findall("ssd:Connections/ssd:Connection", NS):
        system.connections.append(Connection(c.get("startElement"), c.get("startConnector"),
                                             c.get("endElement"), c.get("endConnector")))
    m = sysel.find(f"ssd:Annotations/ssc:Annotation[@type='{ANNOTATION_TYPE}']/tb:Master", NS)
    if m is not None:
        system.method = m.get("method", system.method)
        if m.get("stepSize"):
            system.step = float(m.get("stepSize"))
        if m.get("order"):
            system.order = m.get("order").split()
    de = root.find("ssd:DefaultExperiment", NS)
    if de is not None:
        system.start_time = float(de.get("startTime", 0.0))
        if de.get("stopTime"):
            system.stop_time = float(de.get("stopTime"))
    return system


def write_ssp(system: System, path):
    """SSP archive: SystemStructure.ssd + resources/<fmu> (readable by fmpy.ssp.simulate_ssp)."""
    path = Path(path)
    with tempfile.TemporaryDirectory() as d:
        write_ssd(system, Path(d) / "SystemStructure.ssd", fmu_dir="resources", inline_parameters=True)
        with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
            z.write(Path(d) / "SystemStructure.ssd", "SystemStructure.ssd")
            for comp in system.components.values():
                z.write(comp.source, f"resources/{Path(comp.source).name}")
    return path
