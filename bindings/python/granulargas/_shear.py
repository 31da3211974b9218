# SPDX-License-Identifier: GPL-3.0-or-later
"""A sheared gas (gg_config::shear_rate > 0, Lees-Edwards boundaries; see
docs/shear.md): the Sim methods for its stress and its velocity profile
(a base class of Sim)."""
import ctypes
from ctypes import byref, c_double, c_int64, sizeof
from typing import TYPE_CHECKING, Any, Callable, NamedTuple, Tuple

import numpy as np

from . import _args
from . import _capi as C
from ._capi import lib
from ._errors import check


class ShearStress(NamedTuple):
    """gg_shear_stress: the stress of a sheared gas. Stresses (mass /
    time^2) are 2 x 2 arrays [[xx, xy], [yx, yy]], x the flow and y the
    gradient; the pressure tensor is kinetic + collisional (P_yx < 0 under
    shear)."""
    time: float
    shear_rate: float    # gamma_dot, 1 / time
    offset: float        # the shift of the image above the box, in [0, L)
    temperature: float   # peculiar temperature now, sum m |v - u(y)|^2 / (2 N)
    kinetic: np.ndarray  # the kinetic stress now
    collisional: np.ndarray  # the collisional stress averaged over [since, time]
    since: float         # start of the collisional average
    collisions: int      # collisions in it
    work: float          # the boundary's work so far (Stats.energy_injected_shear)

    @property
    def pressure(self) -> np.ndarray:
        """P = kinetic + collisional, a 2 x 2 array."""
        return self.kinetic + self.collisional


class ShearMethods:
    """Shear of a Sim; needs its _core and _call."""

    __slots__ = ()

    if TYPE_CHECKING:
        _core: Any

        def _call(self, fn: str, f: Callable[..., int], *args: Any) -> None: ...

    def shear_stress(self) -> ShearStress:
        """The stress, temperature and boundary work now (a ShearStress;
        gg_sim_get_shear_stress). O(N). InvalidArgumentError for a scene
        without shear."""
        s = C.gg_shear_stress()
        check(lib.gg_shear_stress_init(byref(s), sizeof(s)))
        self._call("gg_sim_get_shear_stress", lib.gg_sim_get_shear_stress, byref(s))
        return ShearStress(s.time, s.shear_rate, s.offset, s.temperature,
                           np.array(s.kinetic[:]).reshape(2, 2), np.array(s.collisional[:]).reshape(2, 2),
                           s.since, s.collisions, s.work)

    def reset_shear_stress(self) -> None:
        """Starts a new collisional average now (ShearStress.since)."""
        self._call("gg_sim_reset_shear_stress", lib.gg_sim_reset_shear_stress)

    def velocity_profile(self, bins: int) -> Tuple[np.ndarray, np.ndarray]:
        """The mean lab-frame velocity of the disks in each of `bins` equal
        slabs of y, from y = 0 up: a (bins, 2) array (NaN for an empty
        slab) and the disks per slab (gg_sim_get_velocity_profile). With
        shear, u_x is about shear_rate (y - L/2)."""
        b = _args.integer(bins, "bins", _args.INT32)
        u = np.empty((max(b, 0), 2))
        counts = np.empty(max(b, 0), dtype=np.int64)
        self._call("gg_sim_get_velocity_profile", lib.gg_sim_get_velocity_profile, b,
                   u.ctypes.data_as(ctypes.POINTER(c_double)), counts.ctypes.data_as(ctypes.POINTER(c_int64)),
                   u.size)
        return u, counts
