//! Status codes and the error report: what was wrong and with which parameter.

use core::ffi::{CStr, c_char};

use gvf_core::GvfError as CoreError;

/// What a call returns: `GVF_STATUS_OK`, or why it refused (nothing else was written then,
/// apart from the `GvfError` report).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GvfStatus {
    /// Success.
    GvfStatusOk = 0,
    /// A required pointer is null or misaligned, or an array pointer is null with a nonzero
    /// length.
    GvfStatusBadPointer = 1,
    /// The law storage was not filled by a successful `gvf_*_init`.
    GvfStatusNotInitialised = 2,
    /// A parameter is NaN or infinite.
    GvfStatusNonFinite = 3,
    /// A parameter must be greater than zero.
    GvfStatusNotPositive = 4,
    /// A parameter must not be negative.
    GvfStatusNegative = 5,
    /// An obstacle's repulsive radius is not below its reactive radius (`R1 > R2 > 0`).
    GvfStatusRadiiOrder = 6,
    /// The vehicle is not faster than the target relative to the air, `u <= |w - v_T|`.
    GvfStatusSlowerThanTarget = 7,
    /// The vehicle is not faster than an obstacle relative to the air, `u <= |w - v_i|`.
    GvfStatusSlowerThanObstacle = 8,
    /// The direction `s` is not `+1` or `-1`.
    GvfStatusDirection = 9,
    /// An enumerated field (path kind, circulation, an obstacle state) holds an unknown value.
    GvfStatusUnknownValue = 10,
    /// More obstacles than `GVF_MAX_OBSTACLES`.
    GvfStatusTooManyObstacles = 11,
    /// An array is shorter than the law's number of obstacles.
    GvfStatusTooShort = 12,
    /// A parameter the core rejected for a reason this ABI version does not know.
    GvfStatusOther = 13,
    /// The law storage carries the tag of a successful `gvf_*_init` but its checksum does not
    /// match its contents: a partial copy, or a word changed after init.
    GvfStatusBadStorage = 14,
    /// A length (path parameter, position, radius) beyond the magnitude the precision can
    /// evaluate finitely: `GVF_MAX_LENGTH_F32` / `GVF_MAX_LENGTH_F64` m.
    GvfStatusOutOfRange = 15,
    /// A parameter out of order with another: a trefoil's lobe amplitude not below its radius,
    /// a 3-D ellipse's lowest altitude above its highest.
    GvfStatusOrder = 16,
    /// A parametric curve that is not finite or stalls (`f'_xy = 0` somewhere, two consecutive
    /// spline waypoints equal): the law divides by `|f'_xy|`.
    GvfStatusNotRegular = 17,
    /// A parameter must be smaller than 1 (the parametric law's `delta`).
    GvfStatusNotBelowOne = 18,
    /// A number of entries outside the supported range (a spline's `n_waypoints`).
    GvfStatusCapacity = 19,
}

/// Length of `GvfError::parameter`, the terminating NUL included.
pub const GVF_PARAMETER_LEN: usize = 48;

/// What was wrong, written by every call that takes a `GvfError *` (which may be `NULL`).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GvfError {
    /// The status the call returned.
    pub status: GvfStatus,
    /// Index of the offending obstacle (or obstacle state), -1 when the parameter is not one
    /// obstacle's.
    pub obstacle: i32,
    /// The offending parameter as a NUL-terminated path into the caller's structs, e.g.
    /// `"obstacles[1].repulsive_radius"`, `"path.radius"`, `"speed"`; empty on success.
    pub parameter: [c_char; GVF_PARAMETER_LEN],
}

/// A refusal, before it is written into the caller's `GvfError`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Fault {
    status: GvfStatus,
    /// The array or struct the parameter belongs to (`"obstacles"`, `"path"`), or `""`.
    scope: &'static str,
    index: Option<usize>,
    name: &'static str,
}

impl Fault {
    /// A refusal of the top-level parameter `name`.
    pub(crate) fn new(status: GvfStatus, name: &'static str) -> Self {
        Self {
            status,
            scope: "",
            index: None,
            name,
        }
    }

    /// The same refusal about field `name` of `scope` (`"path"`, `"gains"`).
    pub(crate) fn within(mut self, scope: &'static str) -> Self {
        self.scope = scope;
        self
    }

    /// The same refusal about entry `index` of the array `scope`.
    pub(crate) fn at(mut self, scope: &'static str, index: usize) -> Self {
        self.scope = scope;
        self.index = Some(index);
        self
    }

    /// The core's error about the parameter the core names.
    pub(crate) fn core(e: CoreError) -> Self {
        Self::named(e, e.parameter())
    }

    /// The core's error, reported against the caller's field `name`.
    pub(crate) fn named(e: CoreError, name: &'static str) -> Self {
        let status = match e {
            CoreError::NonFinite(_) => GvfStatus::GvfStatusNonFinite,
            CoreError::NotPositive(_) => GvfStatus::GvfStatusNotPositive,
            CoreError::Negative(_) => GvfStatus::GvfStatusNegative,
            CoreError::RadiiOrder => GvfStatus::GvfStatusRadiiOrder,
            CoreError::SlowerThanTarget => GvfStatus::GvfStatusSlowerThanTarget,
            CoreError::SlowerThanObstacle => GvfStatus::GvfStatusSlowerThanObstacle,
            CoreError::Direction => GvfStatus::GvfStatusDirection,
            // A value of a feature this build was made without: unknown to it.
            CoreError::Unsupported(_) => GvfStatus::GvfStatusUnknownValue,
            CoreError::OutOfRange(_) => GvfStatus::GvfStatusOutOfRange,
            _ => GvfStatus::GvfStatusOther,
        };
        Self::new(status, name)
    }

    /// The report: `scope[index].name`, cut to fit.
    #[inline]
    fn report(self) -> GvfError {
        let mut report = GvfError {
            status: self.status,
            obstacle: self.index.and_then(|i| i32::try_from(i).ok()).unwrap_or(-1),
            parameter: [0; GVF_PARAMETER_LEN],
        };
        let mut digits = [0u8; 20];
        let index: &[u8] = match self.index {
            Some(i) => decimal(i, &mut digits),
            None => &[],
        };
        let parts: [&[u8]; 6] = [
            self.scope.as_bytes(),
            if index.is_empty() { b"" } else { b"[" },
            index,
            if index.is_empty() { b"" } else { b"]" },
            if self.scope.is_empty() { b"" } else { b"." },
            self.name.as_bytes(),
        ];
        // The last byte stays 0: the terminating NUL.
        let room = &mut report.parameter[..GVF_PARAMETER_LEN - 1];
        for (slot, &b) in room.iter_mut().zip(parts.iter().flat_map(|p| p.iter())) {
            *slot = b as c_char;
        }
        report
    }
}

/// `i` in decimal, in `buf` (20 digits hold any `u64`).
fn decimal(mut i: usize, buf: &mut [u8; 20]) -> &[u8] {
    let mut digits = 0;
    for slot in buf.iter_mut().rev() {
        *slot = b'0' + (i % 10) as u8;
        i /= 10;
        digits += 1;
        if i == 0 {
            break;
        }
    }
    buf.get(buf.len() - digits..).unwrap_or(&[])
}

/// Writes the outcome into `error` (when not null) and returns its status. Inlined into each
/// entry point, so that success costs a test of `error` and a refusal a call.
///
/// # Safety
/// `error` is null or points to writable memory for one `GvfError`.
#[inline(always)]
pub(crate) unsafe fn finish(result: Result<(), Fault>, error: *mut GvfError) -> GvfStatus {
    match result {
        Ok(()) => {
            let report = GvfError {
                status: GvfStatus::GvfStatusOk,
                obstacle: -1,
                parameter: [0; GVF_PARAMETER_LEN],
            };
            // SAFETY: as for `write_report`.
            unsafe { write_report(report, error) }
        }
        Err(f) => {
            // SAFETY: as for `write_report`.
            unsafe { refuse(f, error) }
        }
    }
}

/// Writes the report of a refusal into `error` (when not null); out of line, refusals are rare.
///
/// # Safety
/// As for `finish`.
#[cold]
#[inline(never)]
unsafe fn refuse(f: Fault, error: *mut GvfError) -> GvfStatus {
    // SAFETY: forwarded contract.
    unsafe { write_report(f.report(), error) }
}

/// Writes `report` into `error` (when not null and aligned) and returns its status.
///
/// # Safety
/// As for `finish`.
#[inline(always)]
unsafe fn write_report(report: GvfError, error: *mut GvfError) -> GvfStatus {
    if !error.is_null() && error.is_aligned() {
        // SAFETY: non-null and aligned, and by the caller's contract valid for one write;
        // `write` does not read (or drop) what was there, which may be uninitialised.
        unsafe { error.write(report) };
    }
    report.status
}

/// A one-line English description of a status code (a static NUL-terminated string; "unknown
/// status" for a value that is no `GvfStatus`).
#[unsafe(no_mangle)]
pub extern "C" fn gvf_status_message(status: i32) -> *const c_char {
    let text: &CStr = match status {
        0 => c"ok",
        1 => c"a required pointer is null or misaligned",
        2 => c"the law was not initialised by a successful gvf_*_init",
        3 => c"must be a finite number",
        4 => c"must be greater than zero",
        5 => c"must not be negative",
        6 => c"must be smaller than reactive_radius (R1 > R2 > 0)",
        7 => c"the vehicle must be faster than the target relative to the air (u > |w - v_T|)",
        8 => c"the vehicle must be faster than every obstacle relative to the air (u > |w - v_i|)",
        9 => c"must be +1 or -1",
        10 => c"unknown value for this enumerated field",
        11 => c"more obstacles than GVF_MAX_OBSTACLES",
        12 => c"fewer entries than the law has obstacles",
        13 => c"rejected by the core",
        14 => c"the law storage does not match its seal or checksum (a partial copy or a changed word)",
        15 => c"beyond the largest magnitude this precision evaluates (GVF_MAX_LENGTH_F32/F64)",
        // The parametric law's refusals: a firmware without it links none of their text.
        #[cfg(feature = "parametric")]
        16 => c"out of order with its pair (amplitude < radius, z_low <= z_high)",
        #[cfg(feature = "parametric")]
        17 => c"must give a finite, regular curve (no stall where f'(w) = 0, no repeated point)",
        #[cfg(feature = "parametric")]
        18 => c"must be smaller than 1",
        #[cfg(feature = "parametric")]
        19 => c"has a number of entries outside the supported range",
        _ => c"unknown status",
    };
    text.as_ptr()
}
