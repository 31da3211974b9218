# SPDX-License-Identifier: GPL-3.0-or-later
"""Mixtures and rough disks: the Sim methods for species, pair restitutions
and spins (a base class of Sim)."""
import ctypes
from ctypes import byref, c_double, c_int32, sizeof
from typing import Any, List, NamedTuple, Optional, Tuple

import numpy as np

from . import _args
from . import _capi as C
from ._capi import lib
from ._config import as_config
from ._errors import ArrayLengthError, OutOfRangeError, Status, check


class Species(NamedTuple):
    """gg_species_info: one species, absolute (the configuration's units applied)."""
    count: int
    diameter: float
    mass: float
    inertia: float
    kick_amplitude: float


def _species_ids(value: Any, name: str) -> np.ndarray:
    a = _args.indices(value, name)
    if a.size and (a.min() < np.iinfo(np.int32).min or a.max() > np.iinfo(np.int32).max):
        raise OutOfRangeError(Status.ERR_OUT_OF_RANGE, f"{name} holds values beyond the int32 range")
    return np.ascontiguousarray(a, dtype=np.int32)


def _ptr(a: Optional[np.ndarray], ctype: Any) -> Any:
    return None if a is None else a.ctypes.data_as(ctypes.POINTER(ctype))


def mixture_struct(counts: Any, species: Any, diameters: Any, masses: Any, inertia: Any,
                   kick_amplitudes: Any, restitution: Any) -> Tuple[Any, List[np.ndarray]]:
    """A gg_mixture of the given arrays, each checked, and the arrays it
    points to (keep them alive for the call). S is the length of the first
    per-species array given (counts, diameters, ...), else 1."""
    m = C.gg_mixture()
    check(lib.gg_mixture_default(byref(m), sizeof(m)))
    keep: List[np.ndarray] = []
    per_species = {"diameters": diameters, "masses": masses, "inertia": inertia,
                   "kick_amplitudes": kick_amplitudes}
    s_count = None
    if counts is not None:
        c = _args.indices(counts, "counts")
        s_count = c.size
        m.counts = _ptr(c, ctypes.c_int64)
        keep.append(c)
    for name, value in per_species.items():
        if value is None:
            continue
        a = _args.reals(value, name, s_count)
        s_count = a.size if s_count is None else s_count
        setattr(m, name, _ptr(a, c_double))
        keep.append(a)
    if restitution is not None:
        r = np.asarray(restitution)
        r = _args.reals(r.reshape(-1) if r.ndim == 2 else r, "restitution")
        if s_count is None:
            s_count = int(round(np.sqrt(r.size)))
        if r.size != s_count * s_count:
            raise ArrayLengthError(Status.ERR_ARRAY_LENGTH,
                                   f"restitution has {r.size} values; {s_count} species need {s_count}^2")
        m.restitution = _ptr(r, c_double)
        keep.append(r)
    if species is not None:
        sp = _species_ids(species, "species")
        m.species = _ptr(sp, c_int32)
        keep.append(sp)
        if s_count is None:
            s_count = int(sp.max()) + 1 if sp.size else 1
    m.species_count = _args.integer(s_count if s_count is not None else 1, "species_count",
                                    (-2 ** 31, 2 ** 31 - 1))
    return m, keep


class SpeciesMethods:
    """The Sim methods of mixtures and rough disks."""

    __slots__ = ()

    @classmethod
    def mixture(cls, counts: Any = None, *, species: Any = None, diameters: Any = None, masses: Any = None,
                inertia: Any = None, kick_amplitudes: Any = None, pair_restitution: Any = None,
                config: Any = None, **fields: Any) -> Any:
        """A simulation of a mixture (gg_sim_create_mixture): `counts` disks
        of each species (or `species`, each disk's species), with relative
        `diameters` (units of sigma) and `masses` (units of mass), moments of
        inertia q = I / (m r^2), kick amplitudes, and an S x S symmetric
        `pair_restitution` table (gg_mixture's restitution; NaN: the pair
        follows the configuration's restitution); None for an array gives
        the library's default. The
        rest as for Sim(config, **fields). Dense mixtures want
        init_positions=InitPositions.COMPRESSED."""
        cfg = as_config(config, fields)
        m, keep = mixture_struct(counts, species, diameters, masses, inertia, kick_amplitudes, pair_restitution)
        handle = ctypes.c_void_p()
        st = lib.gg_sim_create_mixture(byref(cfg._raw), byref(m), byref(handle))
        del keep  # copied by the library
        check(st)
        return cls._wrap(handle.value)  # type: ignore[attr-defined]

    @property
    def species_count(self) -> int:
        """S, the number of species (1 for a Sim made by Sim())."""
        n = c_int32(0)
        self._call("gg_sim_get_species_count", lib.gg_sim_get_species_count, byref(n))  # type: ignore
        return n.value

    def species(self) -> np.ndarray:
        """The species of every disk, an int32 array of N values."""
        a = np.empty(self._core.n, dtype=np.int32)  # type: ignore[attr-defined]
        self._call("gg_sim_get_species", lib.gg_sim_get_species, _ptr(a, c_int32), a.size)  # type: ignore
        return a

    def species_info(self, s: int) -> Species:
        """Species `s`'s count, diameter, mass, inertia and kick amplitude."""
        s = _args.integer(s, "s", (-2 ** 31, 2 ** 31 - 1))
        info = C.gg_species_info()
        check(lib.gg_species_info_init(byref(info), sizeof(info)))
        self._call("gg_sim_get_species_info", lib.gg_sim_get_species_info, s, byref(info))  # type: ignore
        return Species(info.count, info.diameter, info.mass, info.inertia, info.kick_amplitude)

    def pair_restitution(self, a: int, b: int) -> float:
        """The normal restitution of collisions between species a and b."""
        r = c_double(0.0)
        self._call("gg_sim_get_pair_restitution", lib.gg_sim_get_pair_restitution,  # type: ignore
                   _args.integer(a, "a", (-2 ** 31, 2 ** 31 - 1)), _args.integer(b, "b", (-2 ** 31, 2 ** 31 - 1)),
                   byref(r))
        return r.value

    def set_pair_restitution(self, a: int, b: int, restitution: float) -> None:
        """Sets the restitution of the pair (a, b) (and (b, a)) for the rest
        of the run; NaN makes the pair follow the collision model's."""
        self._call("gg_sim_set_pair_restitution", lib.gg_sim_set_pair_restitution,  # type: ignore
                   _args.integer(a, "a", (-2 ** 31, 2 ** 31 - 1)), _args.integer(b, "b", (-2 ** 31, 2 ** 31 - 1)),
                   _args.real(restitution, "restitution"))

    def angular_velocities(self) -> np.ndarray:
        """The spin w of every disk (radians per time unit), N values; 0 for
        smooth disks."""
        w = np.empty(self._core.n)  # type: ignore[attr-defined]
        self._call("gg_sim_get_angular_velocities", lib.gg_sim_get_angular_velocities,  # type: ignore
                   _ptr(w, c_double), w.size)
        return w

    def set_angular_velocities(self, w: Any) -> None:
        """Replaces every disk's spin (N values); resets the energy totals.
        On any error nothing changes."""
        a = _args.reals(w, "angular_velocities", self._core.n)  # type: ignore[attr-defined]
        self._core.version += 1  # type: ignore[attr-defined]
        self._call("gg_sim_set_angular_velocities", lib.gg_sim_set_angular_velocities,  # type: ignore
                   _ptr(a, c_double), a.size)
