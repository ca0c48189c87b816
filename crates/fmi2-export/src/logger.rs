//! Messages to the importer's logger, by category, honouring `fmi2SetDebugLogging`.

use crate::c_types::{Fmi2CallbackLogger, Fmi2ComponentEnvironment};
use crate::status::Status;
use std::ffi::{CStr, CString};
use std::fmt::{self, Write};

/// The log categories; a modelDescription declares exactly these (the code generator checks).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Events,
    StatusError,
    StatusFatal,
    Calls,
}

impl Category {
    pub const ALL: [Category; 4] = [Category::Events, Category::StatusError, Category::StatusFatal, Category::Calls];

    pub fn name(self) -> &'static CStr {
        match self {
            Category::Events => c"logEvents",
            Category::StatusError => c"logStatusError",
            Category::StatusFatal => c"logStatusFatal",
            Category::Calls => c"logCalls",
        }
    }

    /// On before any `fmi2SetDebugLogging`: failures are reported even without debug logging.
    fn on_by_default(self, logging_on: bool) -> bool {
        match self {
            Category::StatusError | Category::StatusFatal => true,
            Category::Events | Category::Calls => logging_on,
        }
    }
}

/// A category name that the modelDescription does not declare.
#[derive(Debug, PartialEq, Eq)]
pub struct UnknownCategory(pub String);

/// The logger of one instance. Messages are formatted into a buffer kept between calls, so
/// that logging does not allocate once the buffer has grown to the longest message.
pub struct Logger {
    callback: Fmi2CallbackLogger,
    environment: Fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: [bool; Category::ALL.len()],
    message: String,
}

impl Logger {
    pub fn new(
        callback: Fmi2CallbackLogger,
        environment: Fmi2ComponentEnvironment,
        instance_name: &CStr,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback,
            environment,
            instance_name: instance_name.to_owned(),
            enabled: Category::ALL.map(|c| c.on_by_default(logging_on)),
            message: String::with_capacity(256),
        }
    }

    pub fn is_enabled(&self, category: Category) -> bool {
        self.enabled[category as usize]
    }

    /// `fmi2SetDebugLogging`: no names means every category. Nothing changes on an unknown name.
    pub fn set_debug_logging(&mut self, on: bool, names: &[&CStr]) -> Result<(), UnknownCategory> {
        if names.is_empty() {
            self.enabled = [on; Category::ALL.len()];
            return Ok(());
        }
        let mut enabled = self.enabled;
        for name in names {
            let category = Category::ALL.iter().find(|c| c.name() == *name);
            let category = category.ok_or_else(|| UnknownCategory(name.to_string_lossy().into_owned()))?;
            enabled[*category as usize] = on;
        }
        self.enabled = enabled;
        Ok(())
    }

    /// Sends a message if its category is enabled.
    pub fn log(&mut self, category: Category, status: Status, message: fmt::Arguments) {
        if !self.is_enabled(category) {
            return;
        }
        self.message.clear();
        // Writing into a String cannot fail.
        let _ = self.message.write_fmt(message);
        self.message.push('\0');
        // SAFETY: the callback is the importer's logger, checked non-NULL at instantiation. Every
        // pointer is a NUL-terminated string that outlives the call, and the message is passed
        // as the argument of "%s", so no `%` in it is read as a conversion.
        unsafe {
            (self.callback)(
                self.environment,
                self.instance_name.as_ptr(),
                status.code(),
                category.name().as_ptr(),
                c"%s".as_ptr(),
                self.message.as_ptr(),
            );
        }
    }
}
