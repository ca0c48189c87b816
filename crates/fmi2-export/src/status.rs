//! `fmi2Status`, ordered by severity: comparing two statuses picks the worse.

use crate::c_types::Fmi2Status;

/// The statuses this layer returns. `fmi2Pending` is absent: `fmi2DoStep` is synchronous.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

impl Status {
    /// The value the C API returns.
    pub fn code(self) -> Fmi2Status {
        self as Fmi2Status
    }
}
