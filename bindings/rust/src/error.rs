// SPDX-License-Identifier: GPL-3.0-or-later
// Status codes, errors, and the small helpers every call uses.

use crate::sys;
use std::ffi::{CStr, CString};
use std::fmt;

// ---------------------------------------------------------------------------
// Errors

/// A status code of the C interface (`gg_status_code`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Status {
    NullPointer,
    StructSize,
    NotFinite,
    OutOfRange,
    InvalidArgument,
    ArrayLength,
    Overlap,
    OutsideBox,
    PlacementFailed,
    OutOfMemory,
    InCallback,
    NotFound,
    CallbackFailed,
    Internal,
    NoEvents,
    Collapse,
    Checkpoint,
    Io,
    NotEnoughData,
    FitFailed,
    Busy,
    /// A code this version of the bindings does not know (a newer library).
    Other(i32),
}

impl Status {
    /// The status of a C error code (GG_OK and GG_STOPPED are not errors).
    pub fn from_code(code: i32) -> Status {
        use Status::*;
        match code {
            2 => NullPointer,
            3 => StructSize,
            4 => NotFinite,
            5 => OutOfRange,
            6 => InvalidArgument,
            7 => ArrayLength,
            8 => Overlap,
            9 => OutsideBox,
            10 => PlacementFailed,
            11 => OutOfMemory,
            12 => InCallback,
            13 => NotFound,
            14 => CallbackFailed,
            15 => Internal,
            16 => NoEvents,
            17 => Collapse,
            18 => Checkpoint,
            19 => Io,
            20 => NotEnoughData,
            21 => FitFailed,
            22 => Busy,
            c => Other(c),
        }
    }

    /// The C code.
    pub fn code(self) -> i32 {
        use Status::*;
        match self {
            NullPointer => 2,
            StructSize => 3,
            NotFinite => 4,
            OutOfRange => 5,
            InvalidArgument => 6,
            ArrayLength => 7,
            Overlap => 8,
            OutsideBox => 9,
            PlacementFailed => 10,
            OutOfMemory => 11,
            InCallback => 12,
            NotFound => 13,
            CallbackFailed => 14,
            Internal => 15,
            NoEvents => 16,
            Collapse => 17,
            Checkpoint => 18,
            Io => 19,
            NotEnoughData => 20,
            FitFailed => 21,
            Busy => 22,
            Other(c) => c,
        }
    }
}

/// A failed call: the status and the library's message (or, for a check
/// these bindings make before calling C, theirs).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    pub status: Status,
    pub message: String,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // SAFETY: gg_status_string accepts any value and returns a static string.
        let name = unsafe { CStr::from_ptr(sys::gg_status_string(self.status.code())) };
        write!(f, "{}: {}", name.to_string_lossy(), self.message)
    }
}

impl std::error::Error for Error {}

pub type Result<T> = std::result::Result<T, Error>;

pub(crate) fn error(status: Status, message: impl Into<String>) -> Error {
    Error { status, message: message.into() }
}

pub(crate) fn last_error() -> String {
    // SAFETY: never NULL, thread-local, valid until the next failing call.
    unsafe { CStr::from_ptr(sys::gg_last_error()) }.to_string_lossy().into_owned()
}

/// Ok for GG_OK; Err with the thread's message otherwise (GG_STOPPED is
/// handled by the advance calls, which are the only ones returning it).
pub(crate) fn check(status: sys::gg_status) -> Result<()> {
    if status == sys::GG_OK {
        Ok(())
    } else {
        Err(error(Status::from_code(status), last_error()))
    }
}

pub(crate) fn cstring(s: &str, what: &str) -> Result<CString> {
    CString::new(s).map_err(|_| error(Status::InvalidArgument, format!("{what} contains a NUL byte")))
}

pub(crate) fn len_i64(n: usize) -> i64 {
    // Slices never exceed isize::MAX elements.
    n as i64
}

pub(crate) fn size_of_u32<T>() -> u32 {
    std::mem::size_of::<T>() as u32
}

/// The library's run-time version string, e.g. "0.3.0".
pub fn version() -> String {
    // SAFETY: a static string.
    unsafe { CStr::from_ptr(sys::gg_version_string()) }.to_string_lossy().into_owned()
}

/// The library's run-time version number, MAJOR * 10000 + MINOR * 100 + PATCH.
pub fn version_number() -> u32 {
    // SAFETY: no arguments, cannot fail.
    unsafe { sys::gg_version() }
}

/// The library's short description of a status.
pub fn status_string(status: Status) -> String {
    // SAFETY: any value is accepted; a static string comes back.
    unsafe { CStr::from_ptr(sys::gg_status_string(status.code())) }.to_string_lossy().into_owned()
}
