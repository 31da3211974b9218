# SPDX-License-Identifier: GPL-3.0-or-later
"""Status codes and the exceptions that report them.

Every failure is a GranularGasError with `status` and `message`, and also the
standard exception a Python programmer expects for it (ValueError for a bad
value, TypeError for a wrong type, MemoryError, OSError, LookupError,
RuntimeError), so that `except ValueError:` works as with any library."""
import enum
from typing import Dict, Type

from . import _capi as C
from ._capi import lib


class Status(enum.IntEnum):
    """The C library's status codes (gg_status_code)."""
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


def status_string(status: int) -> str:
    """The library's short English description of a status code."""
    return lib.gg_status_string(int(status)).decode()


class GranularGasError(Exception):
    """A failed call: `status` (a Status, or the raw int of a code this
    version does not know) and `message` (the library's, naming the call and
    the argument). Every subclass is also a standard exception."""

    def __init__(self, status: int, message: str) -> None:
        try:
            status = Status(status)
        except ValueError:
            pass
        self.status = status
        self.message = message
        super().__init__(f"{status_string(status)}: {message}")

    def __str__(self) -> str:
        return f"{status_string(self.status)}: {self.message}"

    def __reduce__(self):
        return (type(self), (int(self.status), self.message))


class ClosedError(GranularGasError, ValueError):
    """A call on a closed Sim or Measure."""


class NullPointerError(GranularGasError, ValueError):
    """A required argument was missing (GG_ERR_NULL_POINTER)."""


class StructSizeError(GranularGasError, RuntimeError):
    """The library does not know a struct size."""


class NotFiniteError(GranularGasError, ValueError):
    """A value is NaN or infinite."""


class OutOfRangeError(GranularGasError, ValueError):
    """A value lies outside its documented range."""


class InvalidArgumentError(GranularGasError, ValueError):
    """Values inconsistent with each other."""


class ArgumentTypeError(GranularGasError, TypeError):
    """An argument of the wrong type (refused before the library is called)."""

    def __str__(self) -> str:
        return self.message


class FieldError(GranularGasError, AttributeError, TypeError):
    """A configuration or measurement field that does not exist."""


class ArrayLengthError(GranularGasError, ValueError):
    """An array of the wrong length or shape."""


class OverlapError(GranularGasError, ValueError):
    """Two disks overlap."""


class OutsideBoxError(GranularGasError, ValueError):
    """A position lies outside the box."""


class PlacementFailedError(GranularGasError, ValueError):
    """Random placement could not fit the disks (use a lattice)."""


class OutOfMemoryError(GranularGasError, MemoryError):
    """An allocation failed."""


class InCallbackError(GranularGasError, RuntimeError):
    """A call not allowed from an observer."""


class NotFoundError(GranularGasError, LookupError):
    """No such observer, or no result of that name."""


class CallbackFailedError(GranularGasError, RuntimeError):
    """An observer returned an error value."""


class InternalError(GranularGasError, RuntimeError):
    """A bug in granulargas: please report it."""


class NoEventsError(GranularGasError, RuntimeError):
    """The requested count of events is never reached."""


class CollapseError(GranularGasError, RuntimeError):
    """Inelastic collapse, or a clock that cannot advance."""


class CheckpointError(GranularGasError, ValueError):
    """A damaged, truncated or foreign checkpoint."""


class FileError(GranularGasError, OSError):
    """A file could not be opened, read or written."""


class NotEnoughDataError(GranularGasError, RuntimeError):
    """A result needs more data than recorded."""


class FitFailedError(GranularGasError, RuntimeError):
    """A fit did not converge or is degenerate."""


class BusyError(GranularGasError, RuntimeError):
    """The handle is in use by another thread at this moment."""


_BY_STATUS: Dict[int, Type[GranularGasError]] = {
    Status.ERR_NULL_POINTER: NullPointerError, Status.ERR_STRUCT_SIZE: StructSizeError,
    Status.ERR_NOT_FINITE: NotFiniteError, Status.ERR_OUT_OF_RANGE: OutOfRangeError,
    Status.ERR_INVALID_ARGUMENT: InvalidArgumentError, Status.ERR_ARRAY_LENGTH: ArrayLengthError,
    Status.ERR_OVERLAP: OverlapError, Status.ERR_OUTSIDE_BOX: OutsideBoxError,
    Status.ERR_PLACEMENT_FAILED: PlacementFailedError, Status.ERR_OUT_OF_MEMORY: OutOfMemoryError,
    Status.ERR_IN_CALLBACK: InCallbackError, Status.ERR_NOT_FOUND: NotFoundError,
    Status.ERR_CALLBACK_FAILED: CallbackFailedError, Status.ERR_INTERNAL: InternalError,
    Status.ERR_NO_EVENTS: NoEventsError, Status.ERR_COLLAPSE: CollapseError,
    Status.ERR_CHECKPOINT: CheckpointError, Status.ERR_IO: FileError,
    Status.ERR_NOT_ENOUGH_DATA: NotEnoughDataError, Status.ERR_FIT_FAILED: FitFailedError,
    Status.ERR_BUSY: BusyError,
}

ERROR_CLASSES = tuple(_BY_STATUS.values()) + (ClosedError, ArgumentTypeError, FieldError)


def error_for(status: int, message: str) -> GranularGasError:
    """The exception for a status code: the subclass of GranularGasError (and
    of the matching standard exception) that reports it."""
    return _BY_STATUS.get(int(status), GranularGasError)(status, message)


def check(status: int) -> None:
    """Raises the exception of a failed call with this thread's message
    (gg_last_error(), which every failing call writes, also GG_ERR_BUSY);
    GG_OK passes."""
    if status != C.GG_OK:
        raise error_for(status, lib.gg_last_error().decode(errors="replace"))
