# SPDX-License-Identifier: GPL-3.0-or-later
"""Sim: one simulation."""
import ctypes
import math
from ctypes import byref, c_double, c_int64, sizeof
from typing import TYPE_CHECKING, Any, Callable, Dict, List, Optional, Tuple, Union

import numpy as np

from . import _args
from . import _capi as C
from ._capi import collision_detail_dtype, collision_dtype, collision_record_dtype, kick_dtype, lib, wall_dtype
from ._config import CollisionModel, Config, Frame, Kind, RestitutionLaw, RotationPolicy, Sample, Stats, as_config
from ._errors import ArgumentTypeError, OutOfRangeError, Status, check
from ._handle import Handle
from ._interrupt import Guard
from ._interrupt import wanted as interrupt_wanted
from ._law import LawMethods
from ._observers import Recorder, batch_trampoline, sample_trampoline
from ._species import SpeciesMethods

if TYPE_CHECKING:
    from ._measure import Measure

ObserverFn = Callable[[np.ndarray], Any]


def _dptr(a: np.ndarray) -> Any:
    return a.ctypes.data_as(ctypes.POINTER(c_double))


class Core:
    """What the observers' trampolines and the measurements hold of a
    simulation: the handle and the state of its calls, never the Sim."""

    __slots__ = ("handle", "n", "callbacks", "retired", "pending", "depth", "version", "cache", "law",
                 "__weakref__")

    def __init__(self, ptr: int) -> None:
        self.handle = Handle(ptr, "simulation", lib.gg_sim_destroy)
        s = C.gg_stats()
        st = lib.gg_stats_init(byref(s), sizeof(s))
        st = st or lib.gg_sim_get_stats(ptr, byref(s))
        if st != C.GG_OK:
            self.handle.close_quietly()
            check(st)
        self.n: int = s.n_particles
        self.callbacks: Dict[int, Any] = {}  # observer id -> ctypes thunk, alive while registered
        self.retired: List[Any] = []         # thunks removed during a callback, freed after the advance
        self.pending: Optional[BaseException] = None  # raised by an observer, re-raised by the advance
        self.depth = 0                       # advance calls running (observers may be running)
        self.version = 0                     # changes whenever the state may have changed
        self.cache: Dict[Any, Tuple[int, np.ndarray]] = {}
        self.law: Any = None                 # the host restitution law's thunk, alive while set

    def close(self) -> None:
        self.handle.close("Sim.close")
        self.callbacks.clear()
        self.retired.clear()
        self.cache.clear()
        self.law = None


class Sim(SpeciesMethods, LawMethods):
    """One simulation of the driven granular gas.

        with gg.Sim(mass=2.0, seed=7) as sim:      # gg_config fields, or Sim(config)
            sim.advance_time(20.0)
            xy = sim.positions()                    # (N, 2), read-only

    A context manager; close() (or leaving the `with` block, or dropping the
    last reference) destroys it. Copies (copy.copy, copy.deepcopy, pickle)
    are new simulations in the same state, through a checkpoint: they run on
    bitwise the same course; observers and measurements are not copied.

    Threads: calls from several threads are safe (a call while another
    thread is inside one on this simulation raises BusyError); close() waits
    for a call another thread is making (request_stop() ends an advance
    sooner). Ctrl-C during an advance on the main thread raises
    KeyboardInterrupt within milliseconds, the state consistent.

    Observers are Python callables called during the advances: batches of
    events as numpy structured arrays (copies), samples as Sample. They
    return None (or CONTINUE) to go on, STOP (or True) to stop the run (the
    advance then returns False). An exception in an observer stops the run
    and is raised by the advance. From inside an observer the getters work;
    the calls that change the simulation raise InCallbackError."""

    __slots__ = ("_core", "__weakref__")

    def __init__(self, config: Optional[Config] = None, **fields: Any) -> None:
        cfg = as_config(config, fields)
        handle = ctypes.c_void_p()
        check(lib.gg_sim_create(byref(cfg._raw), byref(handle)))
        self._core = Core(handle.value)

    @classmethod
    def _wrap(cls, ptr: int) -> "Sim":
        sim = cls.__new__(cls)
        sim._core = Core(ptr)
        return sim

    @classmethod
    def load(cls, path: _args.PathArg) -> "Sim":
        """A simulation from a checkpoint file written by save()."""
        p = _args.path(path)
        handle = ctypes.c_void_p()
        check(lib.gg_sim_create_from_file(p, byref(handle)))
        return cls._wrap(handle.value)

    @classmethod
    def from_checkpoint(cls, data: Union[bytes, bytearray, memoryview]) -> "Sim":
        """A simulation from checkpoint bytes (checkpoint())."""
        if not isinstance(data, (bytes, bytearray, memoryview)):
            raise ArgumentTypeError(Status.ERR_INVALID_ARGUMENT,
                                    f"data must be bytes, not {type(data).__name__}")
        data = bytes(data)
        handle = ctypes.c_void_p()
        check(lib.gg_sim_create_from_buffer(data, len(data), byref(handle)))
        return cls._wrap(handle.value)

    # -- life cycle
    def close(self) -> None:
        """Destroys the simulation; attached measurements keep their results.
        Waits for a call another thread is making on it; from inside one of
        its observers: InCallbackError. Idempotent."""
        self._core.close()

    @property
    def closed(self) -> bool:
        """Whether close() has destroyed the simulation."""
        return self._core.handle.closed

    def __enter__(self) -> "Sim":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:
        core = getattr(self, "_core", None)
        if core is not None:
            core.handle.close_quietly()

    def __reduce__(self) -> Tuple[Any, Tuple[bytes]]:
        return (Sim.from_checkpoint, (self.checkpoint(),))

    @property
    def handle(self) -> int:
        """The raw gg_sim* (an int), for the _capi layer; valid until close()."""
        ptr = self._core.handle.ptr
        if ptr is None:
            return self._core.handle.enter("Sim.handle")  # raises ClosedError
        return ptr

    def _call(self, fn: str, f: Callable[..., int], *args: Any) -> None:
        h = self._core.handle
        ptr = h.enter(fn)
        try:
            st = f(ptr, *args)
        finally:
            h.leave()
        check(st)

    def last_error(self) -> str:
        """The message of the last failing call on this simulation."""
        h = self._core.handle
        ptr = h.enter("gg_sim_last_error")
        try:
            return lib.gg_sim_last_error(ptr).decode(errors="replace")
        finally:
            h.leave()

    def request_stop(self) -> None:
        """Asks the advance running on this simulation (on any thread) to
        return False before its next event; made while none runs, it stops
        the next one. Thread-safe, also while close() waits for that advance."""
        h = self._core.handle
        ptr = h.enter("gg_sim_request_stop", while_closing=True)
        try:
            lib.gg_sim_request_stop(ptr)
        finally:
            h.leave()

    # -- stepping
    def _advance(self, name: str, f: Callable[[int, Any], int], arg: Any) -> bool:
        core = self._core
        ptr = core.handle.enter(name)
        guard = Guard(ptr) if interrupt_wanted() else None
        try:
            core.depth += 1
            try:
                if guard is None:
                    st = f(ptr, arg)
                else:
                    with guard:
                        st = f(ptr, arg)
            finally:
                core.depth -= 1
                core.version += 1
                if core.depth == 0:
                    core.retired.clear()
        finally:
            core.handle.leave()
        pending, core.pending = core.pending, None
        if guard is not None and guard.interrupted:
            raise pending if isinstance(pending, KeyboardInterrupt) else KeyboardInterrupt()
        if pending is not None:
            raise pending
        if st == C.GG_STOPPED:
            return False
        check(st)
        return True

    def advance_until(self, t_end: float) -> bool:
        """Runs until simulated time `t_end` (every event at a time <= t_end
        is processed). True when done, False if an observer or
        request_stop() stopped it. Ctrl-C raises KeyboardInterrupt with the
        state consistent; a run continued from there is bitwise the one that
        was never stopped."""
        return self._advance("gg_sim_advance_until", lib.gg_sim_advance_until, _args.real(t_end, "t_end"))

    def advance_time(self, duration: float) -> bool:
        """Runs for `duration` (>= 0) more time units; as advance_until()
        (True when done, False when stopped, KeyboardInterrupt on Ctrl-C)."""
        return self._advance("gg_sim_advance_time", lib.gg_sim_advance_time, _args.real(duration, "duration"))

    def advance_collisions(self, count: int) -> bool:
        """Runs until `count` (an integer >= 0) more collisions have
        happened; as advance_until(). A count that can never be reached
        ends with NoEventsError."""
        return self._advance("gg_sim_advance_collisions", lib.gg_sim_advance_collisions,
                             _args.integer(count, "count"))

    def advance_events(self, count: int) -> bool:
        """Runs until `count` more events (collisions plus kicks) have
        happened; as advance_collisions()."""
        return self._advance("gg_sim_advance_events", lib.gg_sim_advance_events, _args.integer(count, "count"))

    # -- reading
    def stats(self) -> Stats:
        """Counters and energies now (a Stats): time, collisions, kicks,
        kinetic energies (lab and centre-of-mass frame), energy injected
        and dissipated so far. O(N)."""
        s = C.gg_stats()
        check(lib.gg_stats_init(byref(s), sizeof(s)))
        self._call("gg_sim_get_stats", lib.gg_sim_get_stats, byref(s))
        return Stats(*(getattr(s, f) for f in Stats._fields))

    @property
    def time(self) -> float:
        """The current simulated time."""
        return self.stats().time

    @property
    def n_particles(self) -> int:
        """N, the number of disks."""
        return self._core.n

    def config(self) -> Config:
        """The effective configuration (diameter and area fraction both filled in)."""
        c = Config()
        self._call("gg_sim_get_config", lib.gg_sim_get_config, byref(c._raw))
        return c

    def _state(self, key: Any, fn: str, fill: Callable[..., int], extra: Tuple[Any, ...],
               out: Optional[np.ndarray]) -> np.ndarray:
        core = self._core
        if out is not None:
            out = _args.out_array(out, "out", (core.n, 2))
            self._call(fn, fill, *extra, _dptr(out), out.size)
            return out
        cached = core.cache.get(key)
        if cached is not None and cached[0] == core.version and core.depth == 0:
            return cached[1]
        version = core.version
        a = np.empty((core.n, 2))
        self._call(fn, fill, *extra, _dptr(a), a.size)
        a.flags.writeable = False
        if core.depth == 0:
            core.cache[key] = (version, a)
        return a

    def positions(self, out: Optional[np.ndarray] = None) -> np.ndarray:
        """Positions now, an (N, 2) array wrapped into [0, L). Without `out`:
        a read-only snapshot, the same array for every call until the state
        changes (an advance, set_positions()), so repeated reads cost
        nothing; it keeps its values afterwards. With `out` (a writeable
        C-contiguous float64 (N, 2) array): filled in place and returned."""
        return self._state("positions", "gg_sim_get_positions", lib.gg_sim_get_positions, (), out)

    def velocities(self, frame: Frame = Frame.LAB, out: Optional[np.ndarray] = None) -> np.ndarray:
        """Velocities now, an (N, 2) array, in the lab frame or the
        centre-of-mass frame (Frame.COM); snapshots and `out` as for
        positions()."""
        fr = int(_args.member(frame, Frame, "frame"))
        return self._state(("velocities", fr), "gg_sim_get_velocities", lib.gg_sim_get_velocities, (fr,), out)

    def disks(self, first: int, count: int, frame: Frame = Frame.LAB) -> Tuple[np.ndarray, np.ndarray]:
        """Positions and velocities ((count, 2) arrays) of disks first, ...,
        first + count - 1 only: O(count) in the lab frame."""
        first, count = _args.integer(first, "first"), _args.integer(count, "count")
        fr = int(_args.member(frame, Frame, "frame"))
        n = self._core.n
        if first < 0 or count < 0 or first > n or count > n - first:
            raise OutOfRangeError(Status.ERR_OUT_OF_RANGE,
                                  f"disks [{first}, {first} + {count}) are not within the {n} disks")
        xy, v = np.empty((count, 2)), np.empty((count, 2))
        self._call("gg_sim_get_disks", lib.gg_sim_get_disks, first, count, fr, _dptr(xy), _dptr(v), 2 * count)
        return xy, v

    def validate(self) -> float:
        """Checks the state (finite, inside the box, no overlap); returns the
        worst relative overlap 1 - d / sigma (0 if none). O(N)."""
        worst = c_double(0.0)
        self._call("gg_sim_validate", lib.gg_sim_validate, byref(worst))
        return worst.value

    # -- changing
    def _set_state(self, fn: str, f: Callable[..., int], value: Any, name: str) -> None:
        a = _args.vectors(value, name, self._core.n)
        self._core.version += 1
        self._call(fn, f, _dptr(a), a.size)

    def set_positions(self, xy: Any) -> None:
        """Replaces all positions: an (N, 2) array (or 2N values x0, y0, ...),
        each in [0, L), no two disks overlapping. On any error nothing changes."""
        self._set_state("gg_sim_set_positions", lib.gg_sim_set_positions, xy, "positions")

    def set_velocities(self, v: Any) -> None:
        """Replaces all velocities, as given (no centre-of-mass removal): an
        (N, 2) array (or 2N values). Resets the energy totals. On any error
        nothing changes."""
        self._set_state("gg_sim_set_velocities", lib.gg_sim_set_velocities, v, "velocities")

    def collision_model(self) -> CollisionModel:
        """The collision rule now (restitution, rotation, TC model, roughness,
        restitution law)."""
        m = C.gg_collision_model()
        check(lib.gg_collision_model_default(byref(m), sizeof(m)))
        self._call("gg_sim_get_collision_model", lib.gg_sim_get_collision_model, byref(m))
        return CollisionModel(m.restitution, m.rotation_max, RotationPolicy(m.rotation_policy), m.tc_time,
                              m.tangential_restitution, RestitutionLaw(m.restitution_law), m.viscoelastic_delta)

    def set_collision_model(self, model: Optional[CollisionModel] = None, **fields: Any) -> None:
        """Changes the collision rule for the rest of the run: a
        CollisionModel, or the fields to change (restitution, rotation_max,
        rotation_policy, tc_time, tangential_restitution, restitution_law,
        viscoelastic_delta)."""
        if model is not None and not isinstance(model, CollisionModel):
            raise ArgumentTypeError(Status.ERR_INVALID_ARGUMENT,
                                    f"model must be a CollisionModel, not {type(model).__name__}")
        values = vars(model if model is not None else self.collision_model()).copy()
        for k, v in fields.items():
            if k not in values:
                raise ArgumentTypeError(Status.ERR_INVALID_ARGUMENT,
                                        f"gg_collision_model has no field {k!r}; it has {', '.join(values)}")
            values[k] = v
        m = C.gg_collision_model()
        check(lib.gg_collision_model_default(byref(m), sizeof(m)))
        m.restitution = _args.real(values["restitution"], "restitution")
        m.rotation_max = _args.real(values["rotation_max"], "rotation_max")
        m.rotation_policy = _args.member(values["rotation_policy"], RotationPolicy, "rotation_policy")
        m.tc_time = _args.real(values["tc_time"], "tc_time")
        m.tangential_restitution = _args.real(values["tangential_restitution"], "tangential_restitution")
        m.restitution_law = _args.member(values["restitution_law"], RestitutionLaw, "restitution_law")
        m.viscoelastic_delta = _args.real(values["viscoelastic_delta"], "viscoelastic_delta")
        self._call("gg_sim_set_collision_model", lib.gg_sim_set_collision_model, byref(m))

    def set_threads(self, threads: int) -> None:
        """Runs this simulation's kicks on `threads` threads from now on (1 to
        GG_MAX_THREADS = 256; gg_sim_set_threads): the trajectory is the one
        thread's bit for bit, only the speed changes. A simulation loaded from
        a checkpoint runs on 1 until this is called. Not during an advance."""
        self._call("gg_sim_set_threads", lib.gg_sim_set_threads, _args.integer(threads, "threads", _args.INT32))

    # -- checkpoints
    def save(self, path: _args.PathArg) -> None:
        """Writes a checkpoint file, atomically (observers and measurements
        are not saved). A path with a NUL byte is refused."""
        self._call("gg_sim_save_file", lib.gg_sim_save_file, _args.path(path))

    def checkpoint(self) -> bytes:
        """The checkpoint as bytes (Sim.from_checkpoint() resumes it)."""
        h = self._core.handle
        ptr = h.enter("gg_sim_save_buffer")
        try:
            size = c_int64()
            check(lib.gg_sim_checkpoint_size(ptr, byref(size)))
            buf = ctypes.create_string_buffer(size.value)
            written = c_int64()
            check(lib.gg_sim_save_buffer(ptr, buf, size.value, byref(written)))
        finally:
            h.leave()
        return buf.raw[:written.value]

    # -- observers
    def _register(self, fn: str, register: Callable[..., int], callback_type: Any, trampoline: Any,
                  d: Any) -> int:
        thunk = callback_type(trampoline)
        oid = c_int64()
        self._call(fn, register, byref(d), thunk, byref(oid))
        self._core.callbacks[oid.value] = thunk
        return oid.value

    @staticmethod
    def _def(batch_size: Any, interval: Any = None, start: Any = None) -> Any:
        d = C.gg_observer_def()
        check(lib.gg_observer_def_default(byref(d), sizeof(d)))
        d.batch_size = _args.integer(batch_size, "batch_size")
        if interval is not None:
            d.sample_interval = _args.real(interval, "interval")
        d.sample_start = math.nan if start is None else _args.real(start, "start")
        return d

    def _batch(self, fn: ObserverFn, batch_size: int, dtype: np.dtype, name: str, register: Any,
               callback_type: Any) -> int:
        if not callable(fn):
            raise ArgumentTypeError(Status.ERR_INVALID_ARGUMENT, f"fn must be callable, not {type(fn).__name__}")
        d = self._def(batch_size)
        return self._register(name, register, callback_type, batch_trampoline(self._core, fn, dtype), d)

    def observe_collisions(self, fn: ObserverFn, batch_size: int = 64) -> int:
        """Calls fn(events) with collisions (a structured array of
        collision_dtype), `batch_size` per call; returns the observer id."""
        return self._batch(fn, batch_size, collision_dtype, "gg_sim_observe_collisions",
                           lib.gg_sim_observe_collisions, C.gg_collision_callback)

    def observe_collision_details(self, fn: ObserverFn, batch_size: int = 64) -> int:
        """Calls fn(records) with detailed collision records (a structured
        array of collision_detail_dtype); returns the observer id."""
        return self._batch(fn, batch_size, collision_detail_dtype, "gg_sim_observe_collision_details",
                           lib.gg_sim_observe_collision_details, C.gg_collision_detail_callback)

    def observe_collision_records(self, fn: ObserverFn, batch_size: int = 64) -> int:
        """Calls fn(records) with collision records (a structured array of
        collision_record_dtype: the detailed record, the species, the spins
        before and after, the tangential restitution applied); returns the
        observer id."""
        def register(ptr: int, d: Any, thunk: Any, oid: Any) -> int:
            return lib.gg_sim_observe_collision_records(ptr, d, collision_record_dtype.itemsize, thunk, oid)
        return self._batch(fn, batch_size, collision_record_dtype, "gg_sim_observe_collision_records", register,
                           C.gg_collision_record_callback)

    def observe_wall_collisions(self, fn: ObserverFn, batch_size: int = 64) -> int:
        """Calls fn(events) with the disks' wall collisions (wall_dtype: time,
        disk, wall, flags, centre, normal and tangential velocities, spins,
        restitutions, energy dissipated, the wall's work); one record per
        collision stats().wall_collisions counts. Returns the observer id."""
        def register(ptr: int, d: Any, thunk: Any, oid: Any) -> int:
            return lib.gg_sim_observe_wall_collisions(ptr, d, wall_dtype.itemsize, thunk, oid)
        return self._batch(fn, batch_size, wall_dtype, "gg_sim_observe_wall_collisions", register,
                           C.gg_wall_callback)

    def observe_kicks(self, fn: ObserverFn, batch_size: int = 64) -> int:
        """Calls fn(events) with kicks (a structured array of kick_dtype);
        returns the observer id."""
        return self._batch(fn, batch_size, kick_dtype, "gg_sim_observe_kicks", lib.gg_sim_observe_kicks,
                           C.gg_kick_callback)

    def observe_samples(self, fn: Callable[[Sample], Any], interval: float,
                        start: Optional[float] = None) -> int:
        """Calls fn(sample) at t0, t0 + interval, ... (t0 = start, or now);
        the state read during the call is that at sample.time. Returns the
        observer id."""
        if not callable(fn):
            raise ArgumentTypeError(Status.ERR_INVALID_ARGUMENT, f"fn must be callable, not {type(fn).__name__}")
        d = self._def(1, interval, start)
        return self._register("gg_sim_observe_samples", lib.gg_sim_observe_samples, C.gg_sample_callback,
                              sample_trampoline(self._core, fn), d)

    def remove_observer(self, observer_id: int) -> None:
        """Unregisters an observer (also from inside a callback, also itself)."""
        oid = _args.integer(observer_id, "observer_id")
        self._call("gg_sim_remove_observer", lib.gg_sim_remove_observer, oid)
        thunk = self._core.callbacks.pop(oid, None)
        if self._core.depth > 0:
            self._core.retired.append(thunk)  # it may be running right now

    def record(self, collisions: bool = True, details: bool = False, kicks: bool = False,
               batch_size: int = 4096, records: bool = False, walls: bool = False) -> Recorder:
        """A Recorder, started, collecting the chosen records as structured
        arrays until it is stopped (use it as a context manager): collisions,
        detailed collisions, kicks, collision records (species and spins),
        wall collisions (wall_dtype)."""
        return Recorder(self, bool(collisions), bool(details), bool(kicks), batch_size, bool(records), bool(walls))

    # -- measurements
    def measure(self, kind: Kind, **params: Any) -> "Measure":
        """A built-in measurement attached to this simulation: `kind` a Kind,
        `params` the fields of gg_measure_def (see Measure)."""
        from ._measure import Measure
        return Measure._attached(self._core, _args.member(kind, Kind, "kind"), params)

    def __repr__(self) -> str:
        core = self._core
        if core.handle.closed:
            return f"<granulargas.Sim N={core.n} (closed)>"
        try:
            s = self.stats()
        except Exception:  # noqa: BLE001 - busy on another thread: say so
            return f"<granulargas.Sim N={core.n} (in use)>"
        return (f"<granulargas.Sim N={core.n} t={s.time:.6g} collisions={s.collisions} kicks={s.kicks} "
                f"observers={len(core.callbacks)}>")

