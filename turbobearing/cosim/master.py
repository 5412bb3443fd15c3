"""A small fixed-step co-simulation master on FMPy (or on the components in process).

    system = System.from_ssd("tc.ssd")               # or cosim.model_system.system_for_model(...)
    with Master(system, step=1e-5, method="interface") as m:
        t, data = m.run(0.05, record=["rotor.compressor_nose.x", "turbine.ring.speed"])

Communication step methods:

* ``jacobi``: all outputs at t are read, then all inputs set, then every component steps.
* ``gauss-seidel``: components step one after the other (``order``; default: those without direct
  feedthrough first), each with the outputs its predecessors produced in this step.
* ``implicit`` (stabilised): at t, outputs are passed along in feedthrough order (components without
  feedthrough first, then the feedthrough ones, whose outputs then answer the inputs just set), and the
  bearings' linearised stiffness and damping travel with their forces, so the rotor integrates the
  bearing force as F0 − K Δr − C Δv within the step; then every component steps. Connections into
  ``*.stiffness.*``/``*.damping.*`` inputs are used only by this method (the others hold forces).
* ``interface``: Gauss–Seidel with the components that feed through (the bearings) first: each bearing
  integrates journal, film and ring together on the rotor's local journal model (the rotor's
  ``<station>.interface.*`` outputs, ``turbobearing.cosim.interface_model``) and hands the mean force
  of the step (``force_mean.*``) to the rotor, which then holds it over the same step. The local journal
  model is lateral: the axial coordinate is coupled as in the implicit method (connections into
  ``*.stiffness.zz``/``*.damping.zz`` are used).

``inprocess=True`` runs turbobearing's own FMUs as their components in this process (no FMI, same
results); any other FMU of the system (e.g. a housing model) still runs through FMI.

Feedthrough order needs no loop of feedthrough components. A component whose FMU gives no output
dependencies (FMI's "may depend on every input", the default of pythonfmu and other generators) can close
such a loop without feeding through; the loop is then cut before it, so its outputs are passed on
before its inputs are set at a communication point, as in Jacobi. A loop of components that declare
feedthrough is an algebraic loop and an error, except through the interface signals: the rotor's
``interface.*`` outputs depend on the forces it holds, and the interface coupling defines them as read
before the step's new forces are set (the journal model of the step just ended), so a link into
``interface.*`` inputs never orders components.

``coefficients=True`` keeps the coefficient connections for jacobi and gauss-seidel too (a third-party
host running our .ssd, e.g. libcosim, a Jacobi master, uses every connection).

``rollback=True``: the state of every component is saved before each step; if a component refuses the
step (discard/error, e.g. a journal pushed outside its clearance), all are set back and the interval is
retried as two half steps, up to ``max_halvings`` times.

Communication points are t0 + k·h, not a running sum of h: the sum drifts by rounding, and FMPy and the
FMU container (``turbobearing.cosim.container``) count steps as t0 + k·h, so with the same points this
master's Jacobi run equals the container's bit for bit (with the running sum they parted at the 7th step
and reached 5e-10 of the nose amplitude in 200 steps).
"""

from __future__ import annotations

import time as _time

import numpy as np

from turbobearing.cosim.slaves import CosimError, FmuSlave, InprocSlave, has_component
from turbobearing.cosim.system import METHODS, System
from turbobearing.errors import ParameterError, check_range

COEFFICIENT_INPUTS = (".stiffness.", ".damping.")
AXIAL_COEFFICIENTS = (".stiffness.zz", ".damping.zz")


def is_coefficient_input(var: str) -> bool:
    """A linearised stiffness/damping input (used by the implicit coupling only, unless asked for)."""
    return any(k in f".{var}" for k in COEFFICIENT_INPUTS)


def is_axial_coefficient(var: str) -> bool:
    """An axial stiffness/damping input (also used by the interface coupling: its journal model is lateral)."""
    return f".{var}".endswith(AXIAL_COEFFICIENTS)


class _Link:
    """All connections from one component to another, moved in one get and one set call; ``buf`` is the
    link's slice of its destination's input buffer (``_Inputs``)."""

    def __init__(self, src, dst, pairs, buf):
        self.src, self.dst = src, dst
        self.buf = buf
        self.src_vrs = [src.vr(a) for a, _ in pairs]
        self.read = src.reader(self.src_vrs, self.buf)
        self.write = dst.writer([dst.vr(b) for _, b in pairs], self.buf)
        self.interface = any(b.startswith("interface.") for _, b in pairs)
        self.from_feedthrough = any(a in src.feedthrough for a, b in pairs if not b.startswith("interface."))


class _Inputs:
    """Every link into one component: their buffers are slices of one, set in one call (``write``)."""

    def __init__(self, src_dst_pairs, slaves, dst):
        n = sum(len(p) for _, p in src_dst_pairs)
        self.buf = np.zeros(n)
        self.links, k = [], 0
        for src, pairs in src_dst_pairs:
            self.links.append(_Link(slaves[src], slaves[dst], pairs, self.buf[k:k + len(pairs)]))
            k += len(pairs)
        vrs = [slaves[dst].vr(b) for _, pairs in src_dst_pairs for _, b in pairs]
        self.write = slaves[dst].writer(vrs, self.buf) if vrs else (lambda: None)


def _merged_read(links):
    """One read of the links' common source for all of them (one getReal through FMI)."""
    if len(links) == 1:
        return links[0].read
    src = links[0].src
    buf = np.zeros(sum(len(l.src_vrs) for l in links))
    read = src.reader([vr for l in links for vr in l.src_vrs], buf)
    parts, k = [], 0
    for l in links:
        parts.append((l.buf, buf[k:k + l.buf.size]))
        k += l.buf.size

    def move():
        read()
        for dst, part in parts:
            dst[:] = part
    return move


class Master:
    def __init__(self, system: System, step=None, method=None, order=None, inprocess=False,
                 rollback=False, max_halvings=4, logging=True, profile=False, coefficients=None):
        self.system = system
        self.step_size = check_range("step", step or system.step or float("nan"), 0.0, lo_inclusive=False, unit=" s")
        self.method = (method or system.method).lower()
        if self.method not in METHODS:
            raise ParameterError(f"coupling method {self.method!r} is not one of {', '.join(METHODS)}")
        self.rollback = rollback
        self.max_halvings = int(max_halvings)
        self.slaves = {}
        try:
            for n, c in system.components.items():
                inproc = inprocess and has_component(c.source)
                self.slaves[n] = InprocSlave(n, c.source) if inproc else FmuSlave(n, c.source, logging)
            self._wire(system, order, coefficients)
        except Exception:
            self.close()  # the FMUs loaded so far (unknown variable, algebraic loop, a bad FMU)
            raise
        self.time = system.start_time
        self._anchor, self._k = self.time, 0  # communication point = _anchor + _k * step_size
        self.profile = {"exchange": 0.0, "do_step": {n: 0.0 for n in self.slaves}, "steps": 0} if profile else None
        self._initialized = False
        self.rejected = 0

    def _wire(self, system, order, coefficients):
        # coefficient connections: by default only for the implicit method; coefficients=True keeps them
        # for jacobi/gauss-seidel too (what a third-party Jacobi host does with our .ssd)
        use_coef = self.method == "implicit" if coefficients is None else bool(coefficients)
        pairs: dict[tuple[str, str], list] = {}
        for c in system.connections:
            for comp, var in ((c.src, c.src_var), (c.dst, c.dst_var)):
                self.slaves[comp].vr(var)  # unknown names fail here, naming them
            if is_coefficient_input(c.dst_var) and not use_coef and not (
                    self.method == "interface" and is_axial_coefficient(c.dst_var)):
                continue
            pairs.setdefault((c.src, c.dst), []).append((c.src_var, c.dst_var))
        self.inputs = {n: _Inputs([(a, p) for (a, b), p in pairs.items() if b == n], self.slaves, n) for n in self.slaves}
        self.links = [l for n in self.slaves for l in self.inputs[n].links]
        self.links_into = {n: self.inputs[n].links for n in self.slaves}
        names = list(self.slaves)
        # a component feeds through in this system if an output it passes on depends on its inputs
        ft = [n for n in names if any(l.from_feedthrough for l in self.links if l.src.name == n)]
        no_ft = [n for n in names if n not in ft]
        self.order = list(order or system.order or (ft + no_ft if self.method == "interface" else no_ft + ft))
        self._resolve_links = self._feedthrough_order()
        self._sequential_plan = self._plan_sequential()
        self._jacobi_reads = [_merged_read([l for l in self.links if l.src is s]) for s in self.slaves.values()
                              if any(l.src is s for l in self.links)]

    def _plan_sequential(self):
        """Gauss-Seidel/interface steps as (reads, inputs, name) per component in ``order``: the reads its
        inputs need, merged into an earlier read of the same source while that source neither stepped
        nor had inputs set in between (its outputs cannot have changed: one getReal where there were
        two), then its inputs set in one call."""
        batches: dict[str, list] = {}  # source -> links of the read still open for it
        plan = []
        for n in self.order:
            reads = []
            for l in self.links_into[n]:
                if l.src.name in batches:
                    batches[l.src.name].append(l)
                else:
                    batches[l.src.name] = [l]
                    reads.append(batches[l.src.name])
            batches.pop(n, None)  # its inputs are set and it steps: later reads from it are new
            plan.append((reads, self.inputs[n], n))
        # the read functions are built once the batches are complete
        return [([_merged_read(b) for b in reads], inp, n) for reads, inp, n in plan]

    def _feedthrough_order(self):
        """Links ordered so that a feedthrough component's outputs are read after its inputs were set."""
        links = [l for l in self.links if not l.from_feedthrough]
        ft = [n for n in self.slaves if any(l.from_feedthrough for l in self.links if l.src.name == n)]
        done: set[str] = set()
        while ft:
            ready = [n for n in ft if all(l.src.name in done or not l.from_feedthrough or l.src.name == n
                                          for l in self.links_into[n])]
            if not ready:  # a loop: cut it before a component that only may feed through (module docstring)
                ready = [n for n in ft if not self.slaves[n].declares_feedthrough][:1]
            if not ready:
                raise CosimError(f"algebraic loop between feedthrough components {', '.join(ft)}")
            for n in ready:
                links += [l for l in self.links if l.src.name == n and l.from_feedthrough]
                done.add(n)
                ft.remove(n)
        return links

    # ---------------------------------------------------------------- lifecycle
    def initialize(self, start_time=None, stop_time=None):
        t0 = self.system.start_time if start_time is None else start_time
        stop = self.system.stop_time if stop_time is None else stop_time
        for n, s in self.slaves.items():
            s.setup(t0, stop)
            s.set_start(self.system.components[n].start_values)
            s.enter_init()
        for _ in range(2):  # initial="exact" outputs (start values) to the inputs
            for l in self.links:
                l.read()
                l.write()
        for s in self.slaves.values():
            s.exit_init()
        self.resolve()  # the outputs after initialisation, in feedthrough order
        self.time = t0
        self._anchor, self._k = t0, 0
        self._initialized = True

    def resolve(self):
        """Pass outputs to inputs in feedthrough order (consistent values at the current time)."""
        for l in self._resolve_links:
            l.read()
            l.write()

    def _step_all(self, t, h):
        p = self.profile
        if self.method in ("gauss-seidel", "interface"):
            for reads, inputs, n in self._sequential_plan:
                if p:
                    t1 = _time.perf_counter()
                for read in reads:
                    read()
                inputs.write()
                if p:
                    p["exchange"] += _time.perf_counter() - t1
                self._do_step(n, t, h)
            return
        if p:
            t1 = _time.perf_counter()
        if self.method == "jacobi":
            for read in self._jacobi_reads:
                read()
            for inp in self.inputs.values():
                inp.write()
        else:
            self.resolve()
        if p:
            p["exchange"] += _time.perf_counter() - t1
        for n in self.order:
            self._do_step(n, t, h)

    def _do_step(self, n, t, h):
        if self.profile:
            t1 = _time.perf_counter()
            self.slaves[n].do_step(t, h)
            self.profile["do_step"][n] += _time.perf_counter() - t1
        else:
            self.slaves[n].do_step(t, h)

    def do_step(self, h=None):
        h = self.step_size if h is None else h
        t = self.time
        if not self.rollback:
            self._step_all(t, h)
        else:
            self._step_with_rollback(t, h, 0)
        if h == self.step_size:
            self._k += 1
            self.time = self._anchor + self._k * h
        else:  # a step of another size: the regular points count from its end
            self.time = self._anchor = t + h
            self._k = 0
        if self.profile:
            self.profile["steps"] += 1

    def _step_with_rollback(self, t, h, depth):
        saved = self.get_state()
        try:
            self._step_all(t, h)
        except CosimError:
            if depth >= self.max_halvings:
                raise
            self.set_state(saved)
            self.rejected += 1
            self._step_with_rollback(t, 0.5 * h, depth + 1)
            self._step_with_rollback(t + 0.5 * h, 0.5 * h, depth + 1)
        finally:
            self.free_state(saved)

    def recorder(self, record):
        """A function returning the current values of ``record`` ("component.variable") as an array."""
        groups: dict[str, list] = {}
        for i, r in enumerate(record):
            comp, _, var = r.partition(".")
            if comp not in self.slaves:
                raise CosimError(f"record: unknown component {comp!r} in {r!r}")
            groups.setdefault(comp, []).append((i, self.slaves[comp].vr(var)))
        readers = []
        for comp, items in groups.items():
            buf = np.zeros(len(items))
            readers.append((self.slaves[comp].reader([vr for _, vr in items], buf), buf, np.array([i for i, _ in items])))
        out = np.zeros(len(record))

        def rec():
            for read, buf, idx in readers:
                read()
                out[idx] = buf
            return out.copy()
        return rec

    def run(self, stop_time, record=(), every=1, sink=None):
        """Step to ``stop_time``; returns (time, data) of ``record`` at every ``every``-th communication
        point, read as the coupling left them (recording never changes what a component sees).
        ``sink(t, rows)`` instead receives blocks of records as the run goes."""
        if not self._initialized:
            self.initialize(stop_time=stop_time)
        rec = self.recorder(list(record))
        n = int(round((stop_time - self.time) / self.step_size))
        ts, rows = [], []
        for i in range(n + 1):
            if i % every == 0 or i == n:
                ts.append(self.time)
                rows.append(rec())
                if sink is not None and len(ts) >= 256:
                    sink(np.array(ts), np.array(rows))
                    ts, rows = [], []
            if i < n:
                self.do_step()
        if sink is not None:
            if ts:
                sink(np.array(ts), np.array(rows))
            return np.zeros(0), np.zeros((0, len(record)))
        return np.array(ts), np.array(rows).reshape(len(ts), len(record))

    # ---------------------------------------------------------------- states
    def get_state(self):
        return self.time, (self._anchor, self._k), {n: s.get_state() for n, s in self.slaves.items()}

    def set_state(self, state):
        self.time, (self._anchor, self._k), states = state
        for n, st in states.items():
            self.slaves[n].set_state(st)

    def free_state(self, state):
        for n, st in state[-1].items():
            self.slaves[n].free_state(st)

    def close(self):
        for s in self.slaves.values():
            s.close()
        self.slaves = {}

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
