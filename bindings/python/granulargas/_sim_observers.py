# SPDX-License-Identifier: GPL-3.0-or-later
"""The Sim methods that register observers and recorders (a base class of
Sim): batches of events as numpy structured arrays, samples as Sample."""
import math
from ctypes import byref, c_int64, sizeof
from typing import TYPE_CHECKING, Any, Callable, Optional

import numpy as np

from . import _args
from . import _capi as C
from ._capi import collision_detail_dtype, collision_dtype, collision_record_dtype, kick_dtype, lib, wall_dtype
from ._config import Sample
from ._errors import ArgumentTypeError, Status, check
from ._observers import Recorder, batch_trampoline, sample_trampoline

ObserverFn = Callable[[np.ndarray], Any]


class ObserverMethods:
    """Observers of a Sim; needs its _core and _call."""

    __slots__ = ()

    if TYPE_CHECKING:
        _core: Any

        def _call(self, fn: str, f: Callable[..., int], *args: Any) -> None: ...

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
