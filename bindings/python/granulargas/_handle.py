# SPDX-License-Identifier: GPL-3.0-or-later
"""The life of a C handle shared by Python threads.

The C library refuses a call on a handle another thread is inside (BUSY),
but it cannot protect a call that starts while the handle is destroyed: that
is a use after free. So every call counts itself in (`enter`) and out
(`leave`), and `close` first refuses new calls, then waits until none is
running, then destroys. A thread that is itself inside a call (an observer
closing its own simulation) is refused instead of waiting for itself."""
import threading
from threading import get_ident
from typing import Callable, Dict, Optional

from ._errors import ClosedError, InCallbackError, Status, check


class Handle:
    """A C pointer (`ptr`, an int) with the enter/leave/close protocol."""

    __slots__ = ("ptr", "what", "_destroy", "_lock", "_cond", "_users", "_closing", "__weakref__")

    def __init__(self, ptr: int, what: str, destroy: Callable[[int], int]) -> None:
        self.ptr: Optional[int] = ptr
        self.what = what
        self._destroy = destroy
        # The calls take the plain lock (its `with` is C code, fast); close()
        # waits on a condition over the same lock.
        self._lock = threading.Lock()
        self._cond = threading.Condition(self._lock)
        self._users: Dict[int, int] = {}   # thread ident -> calls it is inside
        self._closing = False

    @property
    def closed(self) -> bool:
        return self.ptr is None

    def enter(self, fn: str, while_closing: bool = False) -> int:
        """Counts a call in; returns the pointer, or raises ClosedError. A
        close() in progress refuses new calls, except `while_closing` ones
        (a stop request, which lets the close go on sooner)."""
        me = get_ident()
        with self._lock:
            if self.ptr is None or (self._closing and not while_closing and me not in self._users):
                raise ClosedError(Status.ERR_NULL_POINTER, f"{fn}: the {self.what} is closed")
            self._users[me] = self._users.get(me, 0) + 1
            return self.ptr

    def leave(self) -> None:
        me = get_ident()
        with self._lock:
            n = self._users[me] - 1
            if n:
                self._users[me] = n
            else:
                del self._users[me]
                if self._closing and not self._users:
                    self._cond.notify_all()

    def enter_if_open(self, fn: str) -> bool:
        """Counts a call in if the handle is open; after a close (waiting for
        one in progress) returns False and counts nothing."""
        with self._cond:
            while self._closing and threading.get_ident() not in self._users:
                self._cond.wait()
            if self.ptr is None:
                return False
        try:
            self.enter(fn)
        except ClosedError:
            return False
        return True

    def close(self, fn: str = "close") -> None:
        """Destroys the handle once no other thread is inside a call on it
        (waiting for them); idempotent. From inside a call on this thread
        (an observer): InCallbackError, nothing destroyed."""
        me = threading.get_ident()
        with self._cond:
            if me in self._users:
                raise InCallbackError(Status.ERR_IN_CALLBACK,
                                      f"{fn}: the {self.what} cannot be closed from inside a call on it "
                                      "(an observer callback); close it after the advance returns")
            while self._closing:
                self._cond.wait()
            if self.ptr is None:
                return
            self._closing = True
            while self._users:
                self._cond.wait()
            ptr = self.ptr
            try:
                check(self._destroy(ptr))
                self.ptr = None
            finally:
                self._closing = False
                self._cond.notify_all()

    def close_quietly(self) -> None:
        """close() for finalizers: never raises."""
        try:
            self.close()
        except Exception:  # noqa: BLE001 - a finalizer has no one to report to
            pass
