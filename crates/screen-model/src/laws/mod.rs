//! The laws of the machine, one module each, behind one interface, [`Law`]. Each law holds the
//! whole of itself, as an interaction of a multibody code does:
//!
//! - its *relation*: what it reads of the motion at each of its elements (a penetration and
//!   its rate, a slip velocity, an elongation), where its forces act ([`Stage`]) and how they
//!   enter what the machine solves there ([`Law::enter`]), the reactions, the energy it stores
//!   and the power it dissipates ([`Law::finish`]);
//! - its non-smooth law: the literal law (its `sgn` taken from the sign of a rate), the force
//!   of each mode the integrator holds fixed within a step, the mode's switching functions
//!   (positive while it holds), the transitions between modes, the hold that a switch into a
//!   held mode makes, and the modes at rest.
//!
//! - [`contact`]: the impact law of eq. 12–16;
//! - [`friction`]: Coulomb friction, eq. 17;
//! - [`rope`]: the rope hysteresis, eq. 6;
//! - [`bearing`]: the bearing's resistance, eq. 2g.
//!
//! The machine lists its laws once, in [`crate::modes`]; the modes' bytes, the switching
//! functions' index, the energy accounts, the motion the laws read and every loop over the
//! laws follow from that list. The core assembles and solves what the laws enter and names no
//! law (docs/model.md, "Adding a law").

use std::fmt::Debug;

use nalgebra::Vector4;

use crate::assembly::{Assembly, Forces, Solved, Stage};
use crate::body::Held;
use crate::layout::Coordinates;
use crate::model::Model;

pub mod bearing;
pub mod contact;
#[cfg(feature = "damper")]
pub mod damper;
pub mod friction;
pub mod rope;

pub use bearing::{bearing_moment, Bearing};
pub use contact::{contact, impact_branch, impact_force, Contact};
pub use friction::{friction_force, Friction};
pub use rope::{rope_branch, rope_tension, Rope, RopeMode};

/// The most switching functions one element of a law has.
pub const MAX_FUNCTIONS: usize = 3;

/// A law as the machine applies it at each of its elements: the mode of one element is the
/// value of the implementing type (a law without modes, a smooth one, has `FUNCTIONS = 0`).
pub trait Law: Copy + PartialEq + Debug + 'static {
    /// The law's coefficients at one element, with the hystereses of its switching functions.
    type Coefficients: Copy;
    /// What the law reads of the motion at all its elements.
    type Relation: Copy + Debug;
    /// What it reads at one element: a penetration and its rate, a slip velocity…
    type Local: Copy;
    /// What it enters at its stage that it reads back when it finishes (its forces on the
    /// body, where the solve does not give them back).
    type Entered: Copy + Debug + Default;
    /// What the constraint of a held mode gives, which the law's bounds limit.
    type Reaction: Copy;

    /// Switching functions of one element.
    const FUNCTIONS: usize;
    /// The mode of an element of the machine at rest.
    const REST: Self;
    /// The mode of an element while the rest state is sought ([`crate::rest`]).
    const BALANCE: Self = Self::REST;
    /// Where the law's forces act.
    const STAGE: Stage;

    fn coefficients(model: &Model, element: usize) -> Self::Coefficients;
    fn relation(model: &Model, y: &Coordinates) -> Self::Relation;
    fn local(relation: &Self::Relation, element: usize) -> Self::Local;
    fn reaction(relation: &Self::Relation, solved: &Solved, element: usize) -> Self::Reaction;

    /// Enters the law's forces where they act, under the elements' `modes` (`None`: the
    /// literal law); a held mode's force is left to its constraint.
    fn enter(model: &Model, relation: &Self::Relation, modes: Option<&[Self]>, at: &mut Assembly) -> Self::Entered;
    /// Reads the law's forces back once the accelerations are known, reports what the outputs
    /// show of them, and returns the power it dissipates: its energy account's rate.
    fn finish(
        model: &Model,
        relation: &Self::Relation,
        modes: Option<&[Self]>,
        entered: &Self::Entered,
        solved: &Solved,
        forces: &mut Forces,
    ) -> f64;
    /// The energy the law's springs store, J.
    fn stored(_model: &Model, _relation: &Self::Relation) -> f64 {
        0.0
    }

    /// The mode's byte in the FMU state, and back (`None`: a byte that names no mode).
    fn code(self) -> u8;
    fn from_code(code: u8) -> Option<Self>;

    /// The literal law's force, its branch from the sign of the rate.
    fn literal(k: &Self::Coefficients, at: &Self::Local) -> f64;
    /// The mode's force; `None` where the mode holds a rate at zero and the force is the
    /// constraint's, found with the accelerations.
    fn mode_force(self, k: &Self::Coefficients, at: &Self::Local) -> Option<f64>;
    /// The force of the law's spring where it is engaged (`None`: a law without a spring, an
    /// open gap, a slack rope), under `mode` or, for `None`, the literal law: what the element
    /// stores; the rest of its force dissipates.
    fn spring(_mode: Option<Self>, _k: &Self::Coefficients, _at: &Self::Local) -> Option<f64> {
        None
    }
    /// The force of an element under `mode`, or the literal law's for `None`.
    #[inline(always)]
    fn force(mode: Option<Self>, k: &Self::Coefficients, at: &Self::Local) -> Option<f64> {
        match mode {
            None => Some(Self::literal(k, at)),
            Some(mode) => mode.mode_force(k, at),
        }
    }

    /// The mode holds a rate at zero: forces bound its switching functions.
    fn held(self) -> bool;
    /// Marks the mode's switching functions that forces bound.
    fn bounded_by_force(self, mask: &mut [bool]) {
        mask.fill(self.held());
    }
    /// Writes the mode's switching functions that the motion alone bounds.
    fn switching_by_motion(self, k: &Self::Coefficients, at: &Self::Local, g: &mut [f64]);
    /// A held mode's switching functions: its constraint's reaction within the law's bounds.
    fn switching_by_force(k: &Self::Coefficients, at: &Self::Local, reaction: Self::Reaction, g: &mut [f64]);

    /// The mode after the switching functions marked in `hit` reached zero.
    fn after(self, k: &Self::Coefficients, hit: &[bool]) -> Self;
    /// The mode a state's rates imply, where they rule the present one out.
    fn implied(self, k: &Self::Coefficients, at: &Self::Local) -> Self;
    /// The mode of an element of the machine at rest, given its coefficients.
    fn at_rest(_k: &Self::Coefficients) -> Self {
        Self::REST
    }
    /// Places the law's elements where the machine at rest has them, the body placed.
    fn settle(_model: &Model, _y: &mut Coordinates) {}

    /// Whether a switch into a held mode holds the element's rate as it switches with
    /// [`Law::hold`] (`false`: the held modes constrain the body, [`Law::constrain`], and the
    /// body's rates are projected on the constraints once for all the law's elements).
    const HOLDS_EACH: bool = true;
    /// Sets the rate that a newly held mode of `element` holds to exactly zero, so that the
    /// hystereses of the modes it may switch to next start from zero.
    fn hold(_model: &Model, _y: &mut Coordinates, _modes: &[Self], _element: usize) {}
    /// The constraints the held modes put on the body's motion.
    fn constrain(_model: &Model, _relation: &Self::Relation, _modes: &[Self], _held: &mut Held) {}
    /// Takes the elements that held modes join to the body along with a change `dqd` of its rates.
    fn carry(_model: &Model, _y: &mut Coordinates, _modes: &[Self], _dqd: &Vector4<f64>) {}
}

/// The mode a rate implies where it rules the `present` one out: `positive` above `eps_v`,
/// `negative` below `−eps_v`; within the hysteresis the present mode stays.
pub fn by_rate<T>(present: T, rate: f64, eps_v: f64, positive: T, negative: T) -> T {
    if rate > eps_v {
        positive
    } else if rate < -eps_v {
        negative
    } else {
        present
    }
}

/// `sgn` with `sgn(0) = 0`, as the paper defines it.
pub fn sgn(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// The mode of element `k` under `modes`, `None` for the literal law.
#[inline(always)]
pub fn mode_of<L: Copy>(modes: Option<&[L]>, k: usize) -> Option<L> {
    modes.map(|m| m[k])
}
