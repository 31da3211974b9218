# SPDX-License-Identifier: GPL-3.0-or-later
"""The host's restitution law (GG_RESTITUTION_HOST): a Python function
called once per collision, before it happens (a base class of Sim)."""
from typing import Any, Callable, NamedTuple, Optional, Tuple, Union

from . import _capi as C
from ._capi import lib

# What a law answers: e, or (e, beta) for rough disks.
Answer = Union[float, Tuple[float, float]]


class Impact(NamedTuple):
    """gg_impact: one impact, before it happens (vectors as (x, y) tuples)."""
    time: float
    i: int
    j: int
    species_i: int
    species_j: int
    normal_speed: float
    tangential_speed: float
    normal: Tuple[float, float]
    vi: Tuple[float, float]
    vj: Tuple[float, float]
    wi: float
    wj: float


def law_trampoline(core: Any, fn: Callable[[Impact], Answer]) -> Callable[..., int]:
    """The C callback of a law: an exception (or an answer that is not one
    or two real numbers) is kept for the advance to raise, and the law
    fails (non-zero): the collision does not happen."""
    def trampoline(_user: int, impact: Any, normal: Any, tangential: Any) -> int:
        try:
            m = impact.contents
            answer = fn(Impact(m.time, m.i, m.j, m.species_i, m.species_j, m.normal_speed, m.tangential_speed,
                               (m.normal[0], m.normal[1]), (m.vi[0], m.vi[1]), (m.vj[0], m.vj[1]), m.wi, m.wj))
            if isinstance(answer, tuple):
                if len(answer) != 2:
                    raise TypeError(f"a restitution law returned {answer!r}: return e or (e, beta)")
                e, beta = float(answer[0]), float(answer[1])
                tangential[0] = beta
            else:
                e = float(answer)
            normal[0] = e  # the library refuses NaN and values out of range
            return C.GG_CONTINUE
        except BaseException as exc:  # noqa: B036 - raised by the advance call
            if core.pending is None:
                core.pending = exc
            return 1
    return trampoline


class LawMethods:
    """The Sim methods of the host's restitution law."""

    __slots__ = ()

    def set_restitution_law(self, fn: Optional[Callable[[Impact], Answer]]) -> None:
        """Sets the restitution law used under RestitutionLaw.HOST (the
        configuration's or collision model's restitution_law): `fn(impact)`
        (an Impact) returns the normal restitution e in [0, 1], or (e,
        beta) with beta in [-1, 1] for rough disks. Called once per
        collision, inside the advance, on the advancing thread. An
        exception in it is raised by the advance; an answer out of range
        raises CallbackFailedError; either way that collision has not
        happened and the state is valid. None removes the law. Not part
        of checkpoints or copies."""
        core = self._core  # type: ignore[attr-defined]
        # No function: a NULL function pointer.
        thunk = C.gg_restitution_callback() if fn is None else C.gg_restitution_callback(law_trampoline(core, fn))
        self._call("gg_sim_set_restitution_callback", lib.gg_sim_set_restitution_callback,  # type: ignore
                   thunk, None)
        core.law = thunk  # alive while set
