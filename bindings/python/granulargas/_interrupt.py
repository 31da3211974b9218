# SPDX-License-Identifier: GPL-3.0-or-later
"""Ctrl-C during an advance.

While the main thread is inside a ctypes call, Python's SIGINT handler
cannot run: its C-level part only notes the signal and writes the signal's
number to the wakeup fd (signal.set_wakeup_fd). So for the length of an
advance on the main thread, when SIGINT has Python's default handler:
  - a watcher thread reads our wakeup pipe and, on SIGINT, calls
    gg_sim_request_stop() on the handles being advanced (the advance returns
    GG_STOPPED before its next event, the state consistent);
  - our own SIGINT handler only notes the interruption, so that no
    KeyboardInterrupt is raised at an arbitrary point of an observer's
    trampoline (where ctypes would swallow it);
  - afterwards the previous handler and wakeup fd are restored, every byte
    the pipe received is passed on to the previous wakeup fd (asyncio's, if
    any), a request that came after the advance had ended is withdrawn
    (gg_sim_withdraw_stop_request), and the advance raises KeyboardInterrupt.
A program with its own SIGINT handler (asyncio.run has one), SIGINT ignored,
an advance on another thread, or set_interrupt_handling(False): nothing is
touched, and Ctrl-C reaches the program when the advance returns."""
import os
import signal
import threading
from typing import List, Set

try:  # The C functions signal.py wraps: the wrappers' enum conversions cost ~6 us a call.
    import _signal as _sig
except ImportError:  # another Python implementation
    _sig = signal  # type: ignore[assignment]

from ._capi import lib

_SIGINT = int(signal.SIGINT)
_lock = threading.Lock()                 # its `with` is C code: the fast path takes it
_caught_up = threading.Condition(_lock)  # the rare wait for the watcher
_running: List[int] = []     # handles being advanced on the main thread (nested advances too)
_requested: Set[int] = set()  # ... that the watcher asked to stop
_state = {"enabled": True, "depth": 0, "old_handler": None, "old_fd": -1, "pipe": None, "pid": None,
          "handled": 0, "watched": 0}  # SIGINTs seen by our handler, and by the watcher


def set_interrupt_handling(enabled: bool) -> None:
    """Turns Ctrl-C handling during advances on (the default) or off. Off
    saves the few microseconds per advance call that the handling costs
    (docs/bindings_python.md); Ctrl-C then waits for the advance to return."""
    _state["enabled"] = bool(enabled)


def _watch(fd: int) -> None:
    while True:
        try:
            data = os.read(fd, 256)
        except InterruptedError:
            continue
        except OSError:
            return
        if not data:
            return
        with _lock:
            if _SIGINT in data:
                for h in _running:
                    lib.gg_sim_request_stop(h)
                    _requested.add(h)
                _state["watched"] += data.count(_SIGINT)
                _caught_up.notify_all()
            forward = _state["old_fd"]
        if forward >= 0:
            try:
                os.write(forward, data)
            except OSError:
                pass


def _pipe() -> int:
    """The write end of the watcher's pipe (made once per process)."""
    if _state["pid"] != os.getpid():
        r, w = os.pipe()
        os.set_blocking(w, False)
        threading.Thread(target=_watch, args=(r,), name="granulargas-sigint", daemon=True).start()
        _state["pipe"], _state["pid"] = w, os.getpid()
        _state["handled"] = _state["watched"] = 0
    return _state["pipe"]


def wanted() -> bool:
    """Whether an advance starting now on this thread gets Ctrl-C handling
    (cheap: it is asked once per advance call)."""
    return _state["enabled"] and threading.get_ident() == threading.main_thread().ident


def _on_sigint(signum: int, frame: object) -> None:
    _state["handled"] += 1


class Guard:
    """Ctrl-C handling for one advance call on handle `ptr` (a context
    manager); `interrupted` tells afterwards whether Ctrl-C came."""

    __slots__ = ("ptr", "active", "interrupted", "handled")

    def __init__(self, ptr: int) -> None:
        self.ptr = ptr
        self.active = False
        self.interrupted = False
        self.handled = 0

    def __enter__(self) -> "Guard":
        if not wanted():
            return self
        if _state["depth"] == 0:
            if _sig.getsignal(_SIGINT) is not signal.default_int_handler:
                return self
            w = _pipe()
            with _lock:
                _state["old_fd"] = _sig.set_wakeup_fd(w, warn_on_full_buffer=False)
            _state["old_handler"] = _sig.signal(_SIGINT, _on_sigint)
        self.active = True
        self.handled = _state["handled"]
        _state["depth"] += 1
        with _lock:
            _running.append(self.ptr)
        return self

    def __exit__(self, *exc: object) -> None:
        if not self.active:
            return
        with _lock:
            _running.remove(self.ptr)
            requested = self.ptr in _requested
            _requested.discard(self.ptr)
        if requested:
            # Taken by the advance (GG_STOPPED), or still pending: gone either way.
            lib.gg_sim_withdraw_stop_request(self.ptr, None)
        _state["depth"] -= 1
        if _state["depth"] == 0:
            # The handler first: a SIGINT between the two then still reaches
            # the watcher, which counts it.
            _sig.signal(_SIGINT, _state["old_handler"])  # type: ignore[arg-type]
            _state["old_handler"] = None
            with _lock:
                _sig.set_wakeup_fd(_state["old_fd"])
                _state["old_fd"] = -1
            if _state["handled"] != self.handled:
                # Let the watcher read the signal's byte now, not during a later advance.
                with _caught_up:
                    _caught_up.wait_for(lambda: _state["watched"] >= _state["handled"], timeout=1.0)
        self.interrupted = requested or _state["handled"] != self.handled
