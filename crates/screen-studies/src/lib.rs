//! Studies of the suspended screen with its drives, run natively (docs/model.md,
//! "Measurements" and "Drives"): the scenarios ([`scenarios`]), the dq motor inside the
//! screen's integrator ([`coupled`]), where the events of steady operation fall ([`events`]), the paper's reported numbers ([`paper`]), and the runner
//! `screen-run` that prints them.
#![forbid(unsafe_code)]

pub mod coupled;
pub mod events;
pub mod paper;
pub mod scenarios;
