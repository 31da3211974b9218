# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python layer over the C interface: Config, Sim, Measure, fits."""
import ctypes
import enum
import math
from ctypes import byref, c_char_p, c_double, c_int64, sizeof
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from . import _capi as C
from ._capi import collision_detail_dtype, collision_dtype, kick_dtype, lib

# ---- enums ---------------------------------------------------------------------


class Status(enum.IntEnum):
    """gg_status_code."""
    OK = 0
    STOPPED = 1
    ERR_NULL_POINTER = 2
    ERR_STRUCT_SIZE = 3
    ERR_NOT_FINITE = 4
    ERR_OUT_OF_RANGE = 5
    ERR_INVALID_ARGUMENT = 6
    ERR_ARRAY_LENGTH = 7
    ERR_OVERLAP = 8
    ERR_OUTSIDE_BOX = 9
    ERR_PLACEMENT_FAILED = 10
    ERR_OUT_OF_MEMORY = 11
    ERR_IN_CALLBACK = 12
    ERR_NOT_FOUND = 13
    ERR_CALLBACK_FAILED = 14
    ERR_INTERNAL = 15
    ERR_NO_EVENTS = 16
    ERR_COLLAPSE = 17
    ERR_CHECKPOINT = 18
    ERR_IO = 19
    ERR_NOT_ENOUGH_DATA = 20
    ERR_FIT_FAILED = 21
    ERR_BUSY = 22


class RotationPolicy(enum.IntEnum):
    ROTATE_ANYWAY = 0
    RESAMPLE = 1
    SKIP = 2


class Drive(enum.IntEnum):
    NONE = 0
    PERIODIC = 1
    POISSON = 2


class KickDistribution(enum.IntEnum):
    UNIFORM = 0
    GAUSSIAN = 1


class ComPolicy(enum.IntEnum):
    SUBTRACT = 0
    FREE = 1


class InitPositions(enum.IntEnum):
    RANDOM = 0
    SQUARE_LATTICE = 1
    HEX_LATTICE = 2


class InitVelocities(enum.IntEnum):
    MAXWELL = 0
    AT_REST = 1


class Frame(enum.IntEnum):
    LAB = 0
    COM = 1


class Window(enum.IntEnum):
    HANN = 0
    RECTANGULAR = 1


class Kind(enum.IntEnum):
    """gg_measure_kind: one built-in measurement per figure of the paper."""
    ENERGY = 1
    COLLISION_RATE = 2
    SNAPSHOTS = 3
    DISSIPATION_PLACES = 4
    VELOCITY = 5
    CORRELATIONS = 6
    STRUCTURE = 7
    DISSIPATED_ENERGY = 8
    TRACERS = 9


class CollisionFlags(enum.IntFlag):
    REPEAT = 1
    LEAVES_APPROACHING = 2
    TC_ELASTIC = 4
    ANGLE_REDRAWN = 8


CONTINUE = C.GG_CONTINUE
STOP = C.GG_STOP

# ---- errors ------------------------------------------------------------------


class GranularGasError(Exception):
    """A failed call: `status` (a Status) and the library's `message`."""

    def __init__(self, status, message):
        try:
            status = Status(status)
        except ValueError:
            pass
        self.status = status
        self.message = message
        super().__init__(f"{status_string(status)}: {message}")


def status_string(status):
    """The library's short description of a status code."""
    return lib.gg_status_string(int(status)).decode()


def version():
    """The loaded library's version string."""
    return lib.gg_version_string().decode()


def _check(st):
    if st != C.GG_OK:
        raise GranularGasError(st, lib.gg_last_error().decode(errors="replace"))


def _length_error(message):
    return GranularGasError(Status.ERR_ARRAY_LENGTH, message)


def _doubles(values, name, length=None):
    """A C-contiguous float64 copy of `values` (flattened), checked for length."""
    a = np.ascontiguousarray(values, dtype=np.float64).reshape(-1)
    if length is not None and a.size != length:
        raise _length_error(f"{name} has {a.size} values, {length} needed")
    return a


def _dptr(a):
    return a.ctypes.data_as(ctypes.POINTER(c_double))


# ---- configuration ---------------------------------------------------------------

_CONFIG_ENUMS = {"rotation_policy": RotationPolicy, "drive": Drive, "kick_distribution": KickDistribution,
                 "com_policy": ComPolicy, "init_positions": InitPositions, "init_velocities": InitVelocities}
_CONFIG_FIELDS = [f for f, _ in C.gg_config._fields_ if f not in ("struct_size", "reserved0")]


class Config:
    """A configuration from the library's defaults (the paper's Fig. 1 system
    with m = 1); every gg_config field is an attribute, enums as IntEnums:

        cfg = Config(mass=2.0, seed=7, rotation_policy=RotationPolicy.RESAMPLE)

    Setting `diameter` zeroes `area_fraction` and the other way round (exactly
    one of them is given). The library checks the values in Sim().
    """

    __slots__ = ("_raw",)

    def __init__(self, **fields):
        raw = C.gg_config()
        _check(lib.gg_config_default(byref(raw), sizeof(raw)))
        object.__setattr__(self, "_raw", raw)
        for k, v in fields.items():
            setattr(self, k, v)

    @classmethod
    def _from_raw(cls, raw):
        c = cls()
        ctypes.memmove(byref(c._raw), byref(raw), sizeof(raw))
        return c

    def __getattr__(self, name):
        if name not in _CONFIG_FIELDS:
            raise AttributeError(f"gg_config has no field {name!r}")
        value = getattr(self._raw, name)
        enum_type = _CONFIG_ENUMS.get(name)
        if enum_type is not None:
            try:
                return enum_type(value)
            except ValueError:
                return value
        return value

    def __setattr__(self, name, value):
        if name not in _CONFIG_FIELDS:
            raise AttributeError(f"gg_config has no field {name!r}")
        setattr(self._raw, name, int(value) if name in _CONFIG_ENUMS else value)
        if name == "diameter" and value:
            self._raw.area_fraction = 0.0
        elif name == "area_fraction" and value:
            self._raw.diameter = 0.0

    def as_dict(self):
        return {f: getattr(self, f) for f in _CONFIG_FIELDS}

    def __repr__(self):
        return "Config(" + ", ".join(f"{k}={v!r}" for k, v in self.as_dict().items()) + ")"


class Stats(NamedTuple):
    """gg_stats: counters and energies."""
    time: float
    n_particles: int
    collisions: int
    kicks: int
    events: int
    cell_crossings: int
    stale_events: int
    kinetic_energy: float
    kinetic_energy_com: float
    energy_injected: float
    energy_dissipated: float
    initial_kinetic_energy: float
    roundoff_contacts: int
    repeat_collisions: int


class Sample(NamedTuple):
    """gg_sample_event: the sample time and its index k (t = t0 + k dt)."""
    time: float
    index: int


@dataclass
class CollisionModel:
    """gg_collision_model: the collision rule of a live simulation."""
    restitution: float
    rotation_max: float
    rotation_policy: RotationPolicy
    tc_time: float


@dataclass
class Fit:
    """A fit's parameters and standard errors."""
    params: np.ndarray
    errors: np.ndarray
    chi2_dof: float
    dof: int


# ---- the simulation -------------------------------------------------------------


def _continue_or_stop(result):
    if result is None or result is False or result == CONTINUE:
        return C.GG_CONTINUE
    if result is True or result == STOP:
        return C.GG_STOP
    raise TypeError(f"an observer returned {result!r}: return None, CONTINUE or STOP")


class Sim:
    """One simulation; a context manager (`with Sim(...) as sim:`) that
    destroys it on exit. Use it from one thread at a time.

    Observers are Python callables called during the advance calls. Batch
    observers get a numpy structured array of events (a copy: keep it if you
    want); sample observers get a Sample. Return None (or CONTINUE) to go on,
    STOP (or True) to stop the run (the advance call then returns False).
    An exception raised in an observer stops the run and is re-raised from
    the advance call. From inside an observer the simulation's getters
    (time, stats, positions, velocities, disks, validate, config) work; the
    calls that change it raise GranularGasError(ERR_IN_CALLBACK).
    """

    def __init__(self, config=None, **fields):
        cfg = config if config is not None else Config()
        if fields:
            cfg = Config._from_raw(cfg._raw)
            for k, v in fields.items():
                setattr(cfg, k, v)
        self._handle = None
        self._init_state()
        handle = ctypes.c_void_p()
        _check(lib.gg_sim_create(byref(cfg._raw), byref(handle)))
        self._handle = handle.value

    def _init_state(self):
        self._callbacks = {}   # observer id -> ctypes thunk (kept alive while registered)
        self._retired = []     # thunks removed during a callback, freed after the advance call
        self._pending = None   # exception raised by an observer, re-raised by the advance call
        self._depth = 0        # advance calls running (callbacks may run)
        self._n = None

    @classmethod
    def _wrap(cls, handle):
        sim = cls.__new__(cls)
        sim._handle = None
        sim._init_state()
        sim._handle = handle
        return sim

    @classmethod
    def load(cls, path):
        """A simulation from a checkpoint file (Sim.save)."""
        handle = ctypes.c_void_p()
        _check(lib.gg_sim_create_from_file(str(path).encode(), byref(handle)))
        return cls._wrap(handle.value)

    @classmethod
    def from_checkpoint(cls, data):
        """A simulation from checkpoint bytes (Sim.checkpoint)."""
        data = bytes(data)
        handle = ctypes.c_void_p()
        _check(lib.gg_sim_create_from_buffer(data, len(data), byref(handle)))
        return cls._wrap(handle.value)

    # -- life cycle
    def close(self):
        """Destroys the simulation (attached measurements keep their results)."""
        if self._handle is not None:
            _check(lib.gg_sim_destroy(self._handle))
            self._handle = None
            self._callbacks.clear()
            self._retired.clear()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __del__(self):
        if getattr(self, "_handle", None) is not None:
            lib.gg_sim_destroy(self._handle)

    @property
    def handle(self):
        """The raw gg_sim* (an int), for the _capi layer."""
        if self._handle is None:
            raise GranularGasError(Status.ERR_NULL_POINTER, "the simulation is closed")
        return self._handle

    def last_error(self):
        return lib.gg_sim_last_error(self.handle).decode(errors="replace")

    # -- stepping
    def _advance(self, fn, arg):
        h = self.handle
        self._depth += 1
        try:
            st = fn(h, arg)
        finally:
            self._depth -= 1
            if self._depth == 0:
                self._retired.clear()
        pending, self._pending = self._pending, None
        if pending is not None:
            raise pending
        if st == C.GG_STOPPED:
            return False
        _check(st)
        return True

    def advance_until(self, t_end):
        """Runs to time t_end; True when done, False if an observer stopped it."""
        return self._advance(lib.gg_sim_advance_until, float(t_end))

    def advance_time(self, duration):
        return self._advance(lib.gg_sim_advance_time, float(duration))

    def advance_collisions(self, count):
        return self._advance(lib.gg_sim_advance_collisions, int(count))

    def advance_events(self, count):
        return self._advance(lib.gg_sim_advance_events, int(count))

    # -- reading
    def stats(self):
        s = C.gg_stats()
        _check(lib.gg_stats_init(byref(s), sizeof(s)))
        _check(lib.gg_sim_get_stats(self.handle, byref(s)))
        return Stats(*(getattr(s, f) for f in Stats._fields))

    @property
    def time(self):
        return self.stats().time

    @property
    def n_particles(self):
        if self._n is None:
            self._n = self.stats().n_particles
        return self._n

    def config(self):
        c = Config()
        _check(lib.gg_sim_get_config(self.handle, byref(c._raw)))
        return c

    def positions(self):
        """Positions as an (N, 2) array, wrapped into [0, L)."""
        out = np.empty((self.n_particles, 2))
        _check(lib.gg_sim_get_positions(self.handle, _dptr(out), out.size))
        return out

    def velocities(self, frame=Frame.LAB):
        """Velocities as an (N, 2) array in the lab or centre-of-mass frame."""
        out = np.empty((self.n_particles, 2))
        _check(lib.gg_sim_get_velocities(self.handle, int(frame), _dptr(out), out.size))
        return out

    def disks(self, first, count, frame=Frame.LAB):
        """Positions and velocities ((count, 2) arrays) of disks first .. first + count - 1."""
        first, count = int(first), int(count)
        if count < 0 or first < 0 or first + count > self.n_particles:
            raise GranularGasError(Status.ERR_OUT_OF_RANGE,
                                   f"disks {first} .. {first} + {count} are not within {self.n_particles}")
        xy, v = np.empty((count, 2)), np.empty((count, 2))
        _check(lib.gg_sim_get_disks(self.handle, first, count, int(frame), _dptr(xy), _dptr(v), 2 * count))
        return xy, v

    def validate(self):
        """Checks the state; returns the worst relative overlap (0 if none)."""
        worst = c_double(0.0)
        _check(lib.gg_sim_validate(self.handle, byref(worst)))
        return worst.value

    # -- changing
    def set_positions(self, xy):
        a = _doubles(xy, "positions", 2 * self.n_particles)
        _check(lib.gg_sim_set_positions(self.handle, _dptr(a), a.size))

    def set_velocities(self, v):
        a = _doubles(v, "velocities", 2 * self.n_particles)
        _check(lib.gg_sim_set_velocities(self.handle, _dptr(a), a.size))

    def collision_model(self):
        m = C.gg_collision_model()
        _check(lib.gg_collision_model_default(byref(m), sizeof(m)))
        _check(lib.gg_sim_get_collision_model(self.handle, byref(m)))
        return CollisionModel(m.restitution, m.rotation_max, RotationPolicy(m.rotation_policy), m.tc_time)

    def set_collision_model(self, model=None, **fields):
        """Changes the collision rule: a CollisionModel, or fields to change."""
        model = model if model is not None else self.collision_model()
        for k, v in fields.items():
            if not hasattr(model, k):
                raise AttributeError(f"gg_collision_model has no field {k!r}")
            setattr(model, k, v)
        m = C.gg_collision_model()
        _check(lib.gg_collision_model_default(byref(m), sizeof(m)))
        m.restitution, m.rotation_max = model.restitution, model.rotation_max
        m.rotation_policy, m.tc_time = int(model.rotation_policy), model.tc_time
        _check(lib.gg_sim_set_collision_model(self.handle, byref(m)))

    # -- checkpoints
    def save(self, path):
        """Writes a checkpoint file atomically (observers and measurements are not saved)."""
        _check(lib.gg_sim_save_file(self.handle, str(path).encode()))

    def checkpoint(self):
        """The checkpoint as bytes."""
        size = c_int64()
        _check(lib.gg_sim_checkpoint_size(self.handle, byref(size)))
        buf = ctypes.create_string_buffer(size.value)
        written = c_int64()
        _check(lib.gg_sim_save_buffer(self.handle, buf, size.value, byref(written)))
        return buf.raw[:written.value]

    # -- observers
    def _def(self, batch_size, interval=None, start=None):
        d = C.gg_observer_def()
        _check(lib.gg_observer_def_default(byref(d), sizeof(d)))
        d.batch_size = int(batch_size)
        if interval is not None:
            d.sample_interval = float(interval)
        d.sample_start = math.nan if start is None else float(start)
        return d

    def _guarded(self, body):
        """Runs an observer body; an exception is kept for the advance call."""
        try:
            return _continue_or_stop(body())
        except BaseException as e:  # noqa: B036 - re-raised from the advance call
            if self._pending is None:
                self._pending = e
            return C.GG_STOP

    def _register(self, register, callback_type, trampoline, d):
        thunk = callback_type(trampoline)
        oid = c_int64()
        _check(register(self.handle, byref(d), thunk, byref(oid)))
        self._callbacks[oid.value] = thunk
        return oid.value

    def _batch_observer(self, fn, batch_size, dtype, register, callback_type):
        itemsize = dtype.itemsize

        def trampoline(_user, _sim, events, count):
            return self._guarded(lambda: fn(np.frombuffer(ctypes.string_at(events, count * itemsize),
                                                          dtype=dtype)))
        return self._register(register, callback_type, trampoline, self._def(batch_size))

    def observe_collisions(self, fn, batch_size=64):
        """fn(events) with a structured array of collision_dtype; returns the observer id."""
        return self._batch_observer(fn, batch_size, collision_dtype, lib.gg_sim_observe_collisions,
                                    C.gg_collision_callback)

    def observe_collision_details(self, fn, batch_size=64):
        """fn(records) with a structured array of collision_detail_dtype."""
        return self._batch_observer(fn, batch_size, collision_detail_dtype,
                                    lib.gg_sim_observe_collision_details, C.gg_collision_detail_callback)

    def observe_kicks(self, fn, batch_size=64):
        """fn(events) with a structured array of kick_dtype."""
        return self._batch_observer(fn, batch_size, kick_dtype, lib.gg_sim_observe_kicks, C.gg_kick_callback)

    def observe_samples(self, fn, interval, start=None):
        """fn(sample) at t0, t0 + interval, ... (t0 = start, or now); the state
        read from the simulation during the call is that at sample.time."""
        def trampoline(_user, _sim, sample):
            s = sample.contents
            return self._guarded(lambda: fn(Sample(s.time, s.index)))
        return self._register(lib.gg_sim_observe_samples, C.gg_sample_callback, trampoline,
                              self._def(1, interval, start))

    def remove_observer(self, observer_id):
        """Unregisters an observer (also from inside a callback)."""
        _check(lib.gg_sim_remove_observer(self.handle, int(observer_id)))
        thunk = self._callbacks.pop(int(observer_id), None)
        if self._depth > 0:
            self._retired.append(thunk)  # it may be running right now

    # -- measurements
    def measure(self, kind, **params):
        """A built-in measurement attached to this simulation (see Measure)."""
        return Measure._create(self, Kind(kind), params)


# ---- measurements ----------------------------------------------------------------

_MEASURE_ENUMS = {"frame": Frame, "window": Window}
_MEASURE_FIELDS = [f for f, _ in C.gg_measure_def._fields_ if f not in ("struct_size", "kind", "particles")]


def _measure_def(kind, params):
    d = C.gg_measure_def()
    _check(lib.gg_measure_def_default(byref(d), int(kind), sizeof(d)))
    keep = None
    for k, v in params.items():
        if k == "particles":
            keep = np.ascontiguousarray(v, dtype=np.int64).reshape(-1)
            d.particles = keep.ctypes.data_as(ctypes.POINTER(c_int64))
            d.particle_count = keep.size
        elif k in _MEASURE_FIELDS:
            setattr(d, k, int(v) if k in _MEASURE_ENUMS else v)
        else:
            raise AttributeError(f"gg_measure_def has no field {k!r}")
    return d, keep


class Measure:
    """A built-in measurement (gg_measure): sim.measure(Kind.ENERGY,
    interval=0.05), or Measure.detached(config, kind, ...) to be fed data.
    Keyword parameters are gg_measure_def's fields (`particles` a sequence of
    disk indices). Results by name as numpy arrays: m.get("energy"),
    m.scalar("tau"), m["tau"], m.names(). A context manager.
    """

    def __init__(self):
        raise TypeError("use Sim.measure() or Measure.detached()")

    @classmethod
    def _wrap(cls, handle, sim):
        m = cls.__new__(cls)
        m._handle = handle
        m._sim = sim
        return m

    @classmethod
    def _create(cls, sim, kind, params):
        d, keep = _measure_def(kind, params)
        handle = ctypes.c_void_p()
        _check(lib.gg_measure_create(sim.handle, byref(d), byref(handle)))
        del keep  # copied by the library
        return cls._wrap(handle.value, sim)

    @classmethod
    def detached(cls, config, kind, **params):
        """A measurement that observes nothing and is fed with feed_*()."""
        d, keep = _measure_def(Kind(kind), params)
        handle = ctypes.c_void_p()
        _check(lib.gg_measure_create_detached(byref(config._raw), byref(d), byref(handle)))
        del keep
        return cls._wrap(handle.value, None)

    @property
    def handle(self):
        if self._handle is None:
            raise GranularGasError(Status.ERR_NULL_POINTER, "the measurement is closed")
        return self._handle

    def close(self):
        if self._handle is not None:
            _check(lib.gg_measure_destroy(self._handle))
            self._handle = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __del__(self):
        if getattr(self, "_handle", None) is not None:
            lib.gg_measure_destroy(self._handle)

    def detach(self):
        _check(lib.gg_measure_detach(self.handle))

    def reset(self):
        _check(lib.gg_measure_reset(self.handle))

    def names(self):
        n = c_int64()
        _check(lib.gg_measure_result_count(self.handle, byref(n)))
        out = []
        for k in range(n.value):
            p = c_char_p()
            _check(lib.gg_measure_get_result_name(self.handle, k, byref(p)))
            out.append(p.value.decode())
        return out

    def get(self, name):
        """A result array (float64), computed now."""
        key = name.encode()
        n = c_int64()
        _check(lib.gg_measure_get(self.handle, key, None, 0, byref(n)))
        out = np.empty(n.value)
        _check(lib.gg_measure_get(self.handle, key, _dptr(out), out.size, byref(n)))
        return out[:n.value]

    def scalar(self, name):
        v = c_double()
        _check(lib.gg_measure_get_scalar(self.handle, name.encode(), byref(v)))
        return v.value

    def __getitem__(self, name):
        a = self.get(name)
        return float(a[0]) if a.size == 1 else a

    def feed_collisions(self, events):
        a = np.ascontiguousarray(events, dtype=collision_dtype).reshape(-1)
        _check(lib.gg_measure_feed_collisions(self.handle, a.ctypes.data, a.size))

    def feed_kicks(self, events):
        a = np.ascontiguousarray(events, dtype=kick_dtype).reshape(-1)
        _check(lib.gg_measure_feed_kicks(self.handle, a.ctypes.data, a.size))

    def feed_sample(self, time, positions, velocities):
        p = _doubles(positions, "positions")
        v = _doubles(velocities, "velocities", p.size)
        _check(lib.gg_measure_feed_sample(self.handle, float(time), _dptr(p), _dptr(v), p.size))

    def set_baseline(self, baseline):
        """Subtracts another structure-factor measurement's S(k) (None removes it)."""
        _check(lib.gg_measure_set_baseline(self.handle, None if baseline is None else baseline.handle))


# ---- fits ----------------------------------------------------------------------------


def _fit(call, x, y, y_err):
    x = _doubles(x, "x")
    y = _doubles(y, "y", x.size)
    e = None if y_err is None else _doubles(y_err, "y_err", x.size)
    out = C.gg_fit()
    _check(lib.gg_fit_init(byref(out), sizeof(out)))
    _check(call(_dptr(x), _dptr(y), None if e is None else _dptr(e), x.size, byref(out)))
    n = max(0, min(4, out.n_params))
    return Fit(np.array(out.params[:n]), np.array(out.errors[:n]), out.chi2_dof, out.dof)


def fit_power_law(x, y, y_err=None):
    """y = c0 x^lambda (T_g against zeta, eq. 9): params [c0, lambda]."""
    return _fit(lib.gg_fit_power_law, x, y, y_err)


def fit_collision_rate(eps, gamma, gamma_err=None):
    """gamma(eps) = gamma0 + gamma1 / (1 - eps)^c (eq. 8): params [gamma0, gamma1, c]."""
    return _fit(lib.gg_fit_collision_rate, eps, gamma, gamma_err)
