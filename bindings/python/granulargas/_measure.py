# SPDX-License-Identifier: GPL-3.0-or-later
"""Measure: the built-in measurements, and fits over runs."""
import ctypes
from ctypes import byref, c_char_p, c_double, c_int64, sizeof
from typing import TYPE_CHECKING, Any, Callable, Dict, List, Optional, Tuple

import numpy as np

from . import _args
from . import _capi as C
from ._capi import collision_dtype, kick_dtype, lib
from ._config import Config, Fit, Frame, Kind, Window
from ._errors import (ArgumentTypeError, FieldError, FitFailedError, NotEnoughDataError, Status, check)
from ._handle import Handle

if TYPE_CHECKING:
    from ._sim import Core

_ENUMS = {"frame": Frame, "window": Window}
_INTEGERS = {"bins", "segment_length", "capacity", "blocks", "particle_count"}
_INT32 = {"axis"}  # the profile's axis: 0 = x, 1 = y, -1 the scene's own
_FIELDS = [f for f, _ in C.gg_measure_def._fields_ if f not in ("struct_size", "kind")]


def _dptr(a: np.ndarray) -> Any:
    return a.ctypes.data_as(ctypes.POINTER(c_double))


def _measure_def(kind: Kind, params: Dict[str, Any]) -> Tuple[Any, Optional[np.ndarray]]:
    """A gg_measure_def of kind's defaults with `params` set, each checked;
    and the particle array it points to (keep it alive for the call)."""
    d = C.gg_measure_def()
    check(lib.gg_measure_def_default(byref(d), int(kind), sizeof(d)))
    keep = None
    for k, v in params.items():
        if k == "particles":
            keep = _args.indices(v, "particles")
            d.particles = keep.ctypes.data_as(ctypes.POINTER(c_int64))
            d.particle_count = keep.size
        elif k in _ENUMS:
            setattr(d, k, int(_args.member(v, _ENUMS[k], k)))
        elif k in _INT32:
            setattr(d, k, _args.integer(v, k, _args.INT32))
        elif k in _INTEGERS:
            setattr(d, k, _args.integer(v, k))
        elif k in _FIELDS:
            setattr(d, k, _args.real(v, k))
        else:
            raise FieldError(Status.ERR_INVALID_ARGUMENT,
                             f"gg_measure_def has no field {k!r}; its fields are {', '.join(_FIELDS)}")
    return d, keep


class Results(dict):
    """A measurement's results: name -> numpy float64 array (also as
    attributes, results.tau), and in `missing` the names that cannot be
    computed yet, with the reason (too few data, a fit that failed)."""

    def __init__(self, values: Dict[str, np.ndarray], missing: Dict[str, str]) -> None:
        super().__init__(values)
        self.missing = missing

    def __getattr__(self, name: str) -> np.ndarray:
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None


def _destroy(ptr: int, sim: List[Optional["Core"]]) -> int:
    """gg_measure_destroy, inside a call on the simulation if still attached
    (it unregisters the measurement's observers there)."""
    core = sim[0]
    if core is not None and core.handle.enter_if_open("gg_measure_destroy"):
        try:
            return lib.gg_measure_destroy(ptr)
        finally:
            core.handle.leave()
    return lib.gg_measure_destroy(ptr)


class Measure:
    """A built-in measurement (gg_measure): sim.measure(Kind.ENERGY,
    interval=0.05), or Measure.detached(config, kind, ...) to be fed
    recorded data. Keyword parameters are gg_measure_def's fields
    (`particles` a sequence of disk indices). Results by name as numpy
    arrays: m.get("energy"), m.scalar("tau"), m["tau"], m.names(), or all at
    once: m.results(). A context manager; closing the simulation first
    leaves the results readable. Cannot be copied or pickled (it is not part
    of a checkpoint): read its results instead."""

    __slots__ = ("_handle", "_sim", "_kind", "_names", "__weakref__")

    def __init__(self) -> None:
        """Not to be called: use Sim.measure() or Measure.detached()."""
        raise TypeError("use Sim.measure() or Measure.detached()")

    @classmethod
    def _wrap(cls, ptr: int, kind: Kind, sim: List[Optional["Core"]]) -> "Measure":
        m = cls.__new__(cls)
        m._sim = sim
        m._kind = kind
        m._names = None
        m._handle = Handle(ptr, "measurement", lambda p: _destroy(p, sim))
        return m

    @classmethod
    def _attached(cls, core: "Core", kind: Kind, params: Dict[str, Any]) -> "Measure":
        d, keep = _measure_def(kind, params)
        handle = ctypes.c_void_p()
        ptr = core.handle.enter("gg_measure_create")
        try:
            st = lib.gg_measure_create(ptr, byref(d), byref(handle))
        finally:
            core.handle.leave()
        del keep  # copied by the library
        check(st)
        return cls._wrap(handle.value, kind, [core])

    @classmethod
    def detached(cls, config: Config, kind: Kind, **params: Any) -> "Measure":
        """A measurement that observes no simulation and is fed with the
        feed_*() calls; `config` the system the data come from."""
        if not isinstance(config, Config):
            raise ArgumentTypeError(Status.ERR_INVALID_ARGUMENT,
                                    f"config must be a granulargas.Config, not {type(config).__name__}")
        kind = _args.member(kind, Kind, "kind")
        d, keep = _measure_def(kind, params)
        handle = ctypes.c_void_p()
        check(lib.gg_measure_create_detached(byref(config._raw), byref(d), byref(handle)))
        del keep
        return cls._wrap(handle.value, kind, [None])

    def _call(self, fn: str, f: Callable[..., int], *args: Any) -> None:
        ptr = self._handle.enter(fn)
        try:
            core = self._sim[0]
            inside = core is not None and core.handle.enter_if_open(fn)
            if core is not None and not inside:
                self._sim[0] = None   # its simulation is closed: it observes nothing any more
            try:
                st = f(ptr, *args)
            finally:
                if inside:
                    core.handle.leave()
        finally:
            self._handle.leave()
        check(st)

    @property
    def kind(self) -> Kind:
        """The kind of measurement."""
        return self._kind

    @property
    def closed(self) -> bool:
        """Whether close() has destroyed the measurement."""
        return self._handle.closed

    def close(self) -> None:
        """Detaches and destroys the measurement. Idempotent."""
        self._handle.close("Measure.close")
        self._sim[0] = None

    def __enter__(self) -> "Measure":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:
        h = getattr(self, "_handle", None)
        if h is not None:
            h.close_quietly()

    def _no_copy(self, *args: Any) -> Any:
        raise TypeError("a granulargas.Measure cannot be copied or pickled (measurements are not part of "
                        "checkpoints); copy its results: m.results()")

    __copy__ = __deepcopy__ = __reduce__ = __reduce_ex__ = _no_copy

    def detach(self) -> None:
        """Stops observing; the results so far stay readable."""
        self._call("gg_measure_detach", lib.gg_measure_detach)
        self._sim[0] = None

    def reset(self) -> None:
        """Discards everything recorded so far (a transient), keeps observing."""
        self._call("gg_measure_reset", lib.gg_measure_reset)

    def names(self) -> List[str]:
        """The names of the results this kind gives."""
        if self._names is None:
            n = c_int64()
            self._call("gg_measure_result_count", lib.gg_measure_result_count, byref(n))
            names = []
            for k in range(n.value):
                p = c_char_p()
                self._call("gg_measure_get_result_name", lib.gg_measure_get_result_name, k, byref(p))
                names.append(p.value.decode())
            self._names = names
        return list(self._names)

    def get(self, name: str) -> np.ndarray:
        """The result `name` as a float64 array, computed from the data so
        far (fits included): NotFoundError (a LookupError) for a name this
        kind does not give."""
        key = _args.text(name, "name")
        n = c_int64()
        self._call("gg_measure_get", lib.gg_measure_get, key, None, 0, byref(n))
        out = np.empty(n.value)
        self._call("gg_measure_get", lib.gg_measure_get, key, _dptr(out), out.size, byref(n))
        return out[:n.value]

    def scalar(self, name: str) -> float:
        """A result of length 1 as a float."""
        v = c_double()
        self._call("gg_measure_get_scalar", lib.gg_measure_get_scalar, _args.text(name, "name"), byref(v))
        return v.value

    def __getitem__(self, name: str) -> Any:
        a = self.get(name)
        return float(a[0]) if a.size == 1 else a

    def results(self) -> Results:
        """Every result at once, as a Results dict of arrays; the names that
        cannot be computed yet are in its `missing`, with the reason."""
        values, missing = {}, {}
        for name in self.names():
            try:
                values[name] = self.get(name)
            except (NotEnoughDataError, FitFailedError) as e:
                missing[name] = e.message
        return Results(values, missing)

    def feed_collisions(self, events: np.ndarray) -> None:
        """Feeds collisions (an array of collision_dtype, in time order) to a
        detached measurement."""
        a = _args.records(events, "events", collision_dtype)
        self._call("gg_measure_feed_collisions", lib.gg_measure_feed_collisions, a.ctypes.data, a.size)

    def feed_kicks(self, events: np.ndarray) -> None:
        """Feeds kicks (an array of kick_dtype, in time order)."""
        a = _args.records(events, "events", kick_dtype)
        self._call("gg_measure_feed_kicks", lib.gg_measure_feed_kicks, a.ctypes.data, a.size)

    def feed_sample(self, time: float, positions: Any, velocities: Any) -> None:
        """Feeds one sample of the state: positions and velocities, (N, 2)
        arrays or 2N values each, velocities in the frame the kind wants."""
        p = _args.reals(np.asarray(positions).reshape(-1), "positions")
        v = _args.reals(np.asarray(velocities).reshape(-1), "velocities", p.size)
        self._call("gg_measure_feed_sample", lib.gg_measure_feed_sample, _args.real(time, "time"), _dptr(p),
                   _dptr(v), p.size)

    def set_baseline(self, baseline: Optional["Measure"]) -> None:
        """Subtracts another structure-factor measurement's S(k) (None removes it)."""
        if baseline is not None and not isinstance(baseline, Measure):
            raise ArgumentTypeError(Status.ERR_INVALID_ARGUMENT,
                                    f"baseline must be a Measure or None, not {type(baseline).__name__}")
        if baseline is None:
            self._call("gg_measure_set_baseline", lib.gg_measure_set_baseline, None)
            return
        bptr = baseline._handle.enter("gg_measure_set_baseline")
        try:
            self._call("gg_measure_set_baseline", lib.gg_measure_set_baseline, bptr)
        finally:
            baseline._handle.leave()

    def __repr__(self) -> str:
        if self._handle.closed:
            state = "closed"
        elif self._sim[0] is None or self._sim[0].handle.closed:
            state = "detached"
        else:
            state = "attached"
        return f"<granulargas.Measure {self._kind.name} ({state})>"


def _fit(call: Callable[..., int], x: Any, y: Any, y_err: Any, names: Tuple[str, str, str]) -> Fit:
    x = _args.reals(x, names[0])
    y = _args.reals(y, names[1], x.size)
    e = None if y_err is None else _args.reals(y_err, names[2], x.size)
    out = C.gg_fit()
    check(lib.gg_fit_init(byref(out), sizeof(out)))
    check(call(_dptr(x), _dptr(y), None if e is None else _dptr(e), x.size, byref(out)))
    n = max(0, min(4, out.n_params))
    return Fit(np.array(out.params[:n]), np.array(out.errors[:n]), out.chi2_dof, out.dof)


def fit_power_law(x: Any, y: Any, y_err: Any = None) -> Fit:
    """Fits y = c0 x^lambda (T_g against zeta, the paper's eq. 9) by
    weighted least squares on the logarithms: params [c0, lambda]."""
    return _fit(lib.gg_fit_power_law, x, y, y_err, ("x", "y", "y_err"))


def fit_collision_rate(eps: Any, gamma: Any, gamma_err: Any = None) -> Fit:
    """Fits gamma(eps) = gamma0 + gamma1 / (1 - eps)^c (the paper's eq. 8):
    params [gamma0, gamma1, c]."""
    return _fit(lib.gg_fit_collision_rate, eps, gamma, gamma_err, ("eps", "gamma", "gamma_err"))
