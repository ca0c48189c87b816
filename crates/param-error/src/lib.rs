//! A parameter that cannot describe a model: its name, value and why. The machine's parameters
//! (`screen-model`) and the drives' (`drives`) are checked apart, and each crate stands alone,
//! but a rejected value reads the same from either: one error type for both.
#![forbid(unsafe_code)]

use std::borrow::Cow;

/// A parameter that cannot describe a model: its name (the paper's symbol), value and why.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("parameter {name} = {value} {reason}")]
pub struct ParamError {
    pub name: &'static str,
    pub value: f64,
    /// Why, with the bound it breaks where that is a number of its own (`atan(mu)`, `t_on`).
    pub reason: Cow<'static, str>,
}
