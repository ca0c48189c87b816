//! Integrators for a hybrid system: a smooth vector field within each mode, and switching
//! functions that say when a mode ends. The integrators own their work buffers, so a step
//! never allocates.

mod dopri5;
mod rk4;
pub mod step_memory;

pub use dopri5::Dopri5;
pub use rk4::Rk4;
pub use step_memory::StepMemory;

/// A vector field with modes held fixed between events.
pub trait Hybrid<const N: usize, const G: usize> {
    /// Hashed to remember the step each combination took ([`StepMemory`]).
    type Modes: Copy + std::hash::Hash;

    /// `dy = f(t, y)` under `modes`, and the switching functions `g` (positive while the
    /// modes hold).
    fn eval(&self, t: f64, y: &[f64; N], modes: &Self::Modes, dy: &mut [f64; N], g: &mut [f64; G]);

    /// Switches modes until they are consistent at `(t, y)`; leaves `dy` and `g` evaluated
    /// under the final modes and returns the number of evaluations. A switch may set a relative
    /// rate that is within the switching hysteresis to zero. `known`: switching functions
    /// already evaluated at `y`, whose violated modes are switched first.
    fn resolve(
        &self,
        t: f64,
        y: &mut [f64; N],
        modes: &mut Self::Modes,
        dy: &mut [f64; N],
        g: &mut [f64; G],
        known: Option<&[f64; G]>,
    ) -> Result<u64, Failure>;

    /// The switching functions that the state alone determines, at `(t, y)`, written into `g`;
    /// those bounded by forces (which need [`Hybrid::eval`]) are left as they are.
    fn switching_of_state(&self, t: f64, y: &[f64; N], modes: &Self::Modes, g: &mut [f64; G]);

    /// Marks the switching functions that are bounded by forces under `modes`.
    fn bounded_by_force(&self, modes: &Self::Modes, mask: &mut [bool; G]);

    /// Absolute error allowed per unit of tolerance, for each component (0: not controlled).
    fn error_scale(&self) -> &[f64; N];
}

/// Why an integration stopped.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum Failure {
    /// The modes kept switching at one instant.
    #[error("the contact and friction modes keep switching at t = {t} s")]
    Inconsistent { t: f64 },
    /// The step size fell below what time can resolve.
    #[error("the integrator's step fell to {h} s at t = {t} s")]
    StepTooSmall { t: f64, h: f64 },
    /// The state or its derivative is not finite.
    #[error("the state became non-finite at t = {t} s")]
    NotFinite { t: f64 },
}

/// Work counters of an integrator.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    pub rhs_evals: u64,
    pub steps: u64,
    pub rejected: u64,
    pub events: u64,
    /// Right-hand sides spent locating events (part of `rhs_evals`).
    pub locating: u64,
    /// Points of the dense output where switching functions were evaluated to locate events,
    /// with the right-hand side (`locating`) or from the state alone.
    pub probes: u64,
}

/// Some switching function is not positive (a NaN is none): the least of them, in a form that
/// vectorizes.
pub(crate) fn first_hit<const G: usize>(g: &[f64; G]) -> bool {
    g.iter().fold(f64::INFINITY, |m, &v| if v < m { v } else { m }) <= 0.0
}

pub(crate) fn all_finite<const N: usize>(v: &[f64; N]) -> bool {
    v.iter().all(|x| x.is_finite())
}
