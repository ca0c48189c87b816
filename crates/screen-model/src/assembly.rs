//! What the laws act on and what they read back (docs/model.md, "Adding a law"): the feed's
//! stacks normal to the riddle and along it ([`crate::feed`]) and the body's system
//! ([`crate::body`]), each assembled from the forces the laws enter at their [`Stage`], then
//! solved; and the solution, [`Solved`], from which each law reads its reactions and power.

use nalgebra::{Matrix4, Vector4};

use crate::body::{Held, ROWS};
use crate::feed::Lin;
use crate::layout::{COLUMNS, LAYERS};

/// Where a law's forces act, in the order the evaluation assembles them: each stage is
/// solved before the next, which depends on it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// On the feed's columns, normal to the riddle: the forces at each level of a column.
    Normal,
    /// On the feed's layers, along the riddle: the tractions at each interface, affine in the
    /// accelerations through the normal load it carries.
    Along,
    /// On the body and the vibrator: generalized forces on `(x, y, alpha, phi)`.
    Body,
}

/// The joints of a stack, from the sieve up: which are held (their force the constraint's)
/// and the force of each of the others.
#[derive(Clone, Copy, Debug)]
pub struct Joints<T> {
    pub held: [bool; LAYERS],
    pub free: [T; LAYERS],
}

/// What the laws enter, stage by stage.
#[derive(Clone, Copy, Debug)]
pub struct Assembly {
    /// Each column's contacts.
    pub columns: [Joints<f64>; COLUMNS],
    /// The normal load each interface carries, affine in `(ydd, alphadd)`: known, from the
    /// solved columns, before the interfaces' stage.
    pub normal: [Lin; LAYERS],
    /// The interfaces' tractions, affine in the body's accelerations.
    pub interfaces: Joints<Lin>,
    /// The body's system `a·qdd = b` (eq. 2a–2f) as far as it is assembled.
    pub a: Matrix4<f64>,
    pub b: Vector4<f64>,
    /// The constraints of held modes on the body.
    pub held: Held,
}

impl Assembly {
    /// The assembly begun with the body's system `a·qdd = b` before the laws' loads.
    #[inline(always)]
    pub fn new(a: Matrix4<f64>, b: Vector4<f64>) -> Self {
        Assembly {
            columns: [Joints { held: [false; LAYERS], free: [0.0; LAYERS] }; COLUMNS],
            normal: [Lin::ZERO; LAYERS],
            interfaces: Joints { held: [false; LAYERS], free: [Lin::ZERO; LAYERS] },
            a,
            b,
            held: Held::default(),
        }
    }
}

/// What the evaluation solved, for the laws to read their forces from.
#[derive(Clone, Copy, Debug)]
pub struct Solved<'a> {
    /// `(xdd, ydd, alphadd, phidd)`.
    pub qdd: Vector4<f64>,
    /// The force at each level of each column on the element above it, `[column][level]`, N.
    pub normal_force: [[f64; LAYERS]; COLUMNS],
    /// The normal load of each interface, affine in the accelerations.
    pub normal: &'a [Lin; LAYERS],
    /// The traction of each interface on the layer above it, N.
    pub traction: [f64; LAYERS],
    /// The multipliers of the body's held rows ([`Held::rows`]): their forces.
    pub multipliers: [f64; ROWS],
    /// The moment that holds a tied vibrator to the body ([`Held::tie`]), N·m.
    pub tie_moment: f64,
}

impl Solved<'_> {
    /// The normal load of interface `c`, N.
    #[inline(always)]
    pub fn normal_at(&self, c: usize) -> f64 {
        self.normal[c].at(self.qdd[0], self.qdd[1], self.qdd[2])
    }
}

/// Forces of one evaluation that the outputs show.
#[derive(Clone, Copy, Debug, Default)]
pub struct Forces {
    /// `(xdd, ydd, alphadd, phidd)`.
    pub qdd: Vector4<f64>,
    /// `S1`, `S2`: rope tensions, N.
    pub s: [f64; 2],
    /// `M_o`: bearing resistance moment, N·m.
    pub bearing_moment: f64,
    /// `ΣF0_j`: normal force of the feed on the sieve, N.
    pub sieve_normal: f64,
}
