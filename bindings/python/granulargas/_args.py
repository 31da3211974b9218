# SPDX-License-Identifier: GPL-3.0-or-later
"""Strict conversion of arguments before they reach ctypes, which would
otherwise truncate floats to integers, wrap integers modulo 2^64, accept
strings as numbers and cut paths at an embedded NUL. Each refusal is a
TypeError or ValueError (and a GranularGasError) naming the argument."""
import enum
import numbers
import operator
import os
from typing import Any, Optional, Tuple, Type, TypeVar, Union

import numpy as np

from ._errors import ArgumentTypeError, ArrayLengthError, InvalidArgumentError, OutOfRangeError, Status

INT32 = (-(1 << 31), (1 << 31) - 1)
INT64 = (-(1 << 63), (1 << 63) - 1)
UINT64 = (0, (1 << 64) - 1)

E = TypeVar("E", bound=enum.IntEnum)
PathArg = Union[str, bytes, "os.PathLike[str]", "os.PathLike[bytes]"]


def type_error(name: str, wanted: str, value: Any) -> ArgumentTypeError:
    return ArgumentTypeError(Status.ERR_INVALID_ARGUMENT,
                             f"{name} must be {wanted}, not {type(value).__name__} {value!r:.60}")


def integer(value: Any, name: str, bounds: Tuple[int, int] = INT64) -> int:
    """An exact integer (int, numpy integer, anything with __index__; not a
    bool, not a float) within bounds (default: int64)."""
    if type(value) is int and bounds[0] <= value <= bounds[1]:  # the common case, fast
        return value
    if isinstance(value, (bool, np.bool_)):
        raise type_error(name, "an integer", value)
    try:
        v = operator.index(value)
    except TypeError:
        raise type_error(name, "an integer", value) from None
    lo, hi = bounds
    if not lo <= v <= hi:
        raise OutOfRangeError(Status.ERR_OUT_OF_RANGE,
                              f"{name} = {v} is outside [{lo}, {hi}], the range of its C type")
    return v


def real(value: Any, name: str) -> float:
    """A real number as a float (int, float, numpy real; not a bool, not a
    string). NaN and infinities pass: the library refuses them by name."""
    if type(value) is float:  # the common case, fast
        return value
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise type_error(name, "a real number", value)
    try:
        return float(value)
    except OverflowError:
        raise OutOfRangeError(Status.ERR_OUT_OF_RANGE,
                              f"{name} = {str(value)[:24]}... is beyond the range of a double") from None


def optional_real(value: Any, name: str) -> Optional[float]:
    return None if value is None else real(value, name)


def member(value: Any, kind: Type[E], name: str) -> E:
    """A member of an IntEnum, from the member, its integer value or its
    name (case-insensitive)."""
    if isinstance(value, kind):
        return value
    if isinstance(value, str):
        try:
            return kind[value.upper()]
        except KeyError:
            pass
    else:
        v = integer(value, name, INT32)
        try:
            return kind(v)
        except ValueError:
            pass
    choices = ", ".join(f"{m.name}={m.value}" for m in kind)
    raise OutOfRangeError(Status.ERR_OUT_OF_RANGE, f"{name} = {value!r} is not a {kind.__name__} ({choices})")


def path(value: Any, name: str = "path") -> bytes:
    """A file system path as the bytes C receives; an embedded NUL, which C
    would take for the end of the string, is refused."""
    try:
        p = os.fsencode(value)
    except TypeError:
        raise type_error(name, "a str, bytes or os.PathLike path", value) from None
    if b"\0" in p:
        raise InvalidArgumentError(Status.ERR_INVALID_ARGUMENT,
                                   f"{name} {p!r:.80} contains a NUL byte, which would cut it short")
    return p


def text(value: Any, name: str) -> bytes:
    """A str for C (UTF-8), refused with an embedded NUL."""
    if not isinstance(value, str):
        raise type_error(name, "a str", value)
    if "\0" in value:
        raise InvalidArgumentError(Status.ERR_INVALID_ARGUMENT, f"{name} {value!r:.80} contains a NUL byte")
    return value.encode()


def _numeric(value: Any, name: str, kinds: str, wanted: str) -> np.ndarray:
    a = np.asarray(value)
    if a.dtype.kind not in kinds and not (a.size == 0 and a.dtype.kind == "f"):
        raise ArgumentTypeError(Status.ERR_INVALID_ARGUMENT,
                                f"{name} must be {wanted}, not an array of dtype {a.dtype}")
    return a


def vectors(value: Any, name: str, n: int) -> np.ndarray:
    """n 2D vectors as a C-contiguous float64 array of 2n values, from an
    (n, 2) array or a flat one of 2n values (x0, y0, x1, y1, ...)."""
    a = _numeric(value, name, "fiu", "real numbers")
    if a.shape not in ((n, 2), (2 * n,)):
        raise ArrayLengthError(Status.ERR_ARRAY_LENGTH,
                               f"{name} has shape {a.shape}; the simulation needs shape ({n}, 2) "
                               f"(one row per disk) or ({2 * n},)")
    return np.ascontiguousarray(a, dtype=np.float64).reshape(-1)


def reals(value: Any, name: str, length: Optional[int] = None) -> np.ndarray:
    """A 1-D C-contiguous float64 array (optionally of a given length)."""
    a = _numeric(value, name, "fiu", "real numbers")
    if a.ndim != 1:
        raise ArrayLengthError(Status.ERR_ARRAY_LENGTH, f"{name} must be one-dimensional, not of shape {a.shape}")
    if length is not None and a.size != length:
        raise ArrayLengthError(Status.ERR_ARRAY_LENGTH, f"{name} has {a.size} values, {length} needed")
    return np.ascontiguousarray(a, dtype=np.float64)


def indices(value: Any, name: str) -> np.ndarray:
    """A 1-D C-contiguous int64 array of exact integers."""
    a = np.asarray(value)
    if a.dtype == object and a.ndim == 1:   # Python ints beyond int64, or a mixed list
        a = np.array([integer(x, f"{name}[{k}]") for k, x in enumerate(a)], dtype=np.int64)
    a = _numeric(a, name, "iu", "integers (disk indices)")
    if a.ndim != 1:
        raise ArrayLengthError(Status.ERR_ARRAY_LENGTH, f"{name} must be one-dimensional, not of shape {a.shape}")
    if a.dtype.kind == "u" and a.size and a.max() > INT64[1]:
        raise OutOfRangeError(Status.ERR_OUT_OF_RANGE, f"{name} holds {a.max()}, beyond the int64 range")
    return np.ascontiguousarray(a, dtype=np.int64)


def records(value: Any, name: str, dtype: np.dtype) -> np.ndarray:
    """A 1-D C-contiguous array of event records of exactly `dtype`."""
    a = np.asarray(value)
    if a.dtype != dtype:
        raise ArgumentTypeError(Status.ERR_INVALID_ARGUMENT,
                                f"{name} must be an array of records of dtype {dtype.names}, not {a.dtype}")
    return np.ascontiguousarray(a.reshape(-1))


def out_array(out: Any, name: str, shape: Tuple[int, ...]) -> np.ndarray:
    """A caller's array to fill in place: float64, C-contiguous, writeable, of `shape`."""
    if not isinstance(out, np.ndarray) or out.dtype != np.float64:
        raise ArgumentTypeError(Status.ERR_INVALID_ARGUMENT,
                                f"{name} must be a numpy float64 array, not {type(out).__name__}"
                                + (f" of dtype {out.dtype}" if isinstance(out, np.ndarray) else ""))
    if out.shape != shape or not out.flags.c_contiguous or not out.flags.writeable:
        raise ArrayLengthError(Status.ERR_ARRAY_LENGTH,
                               f"{name} must be a writeable C-contiguous array of shape {shape}; it has shape "
                               f"{out.shape}, c_contiguous={out.flags.c_contiguous}, "
                               f"writeable={out.flags.writeable}")
    return out
