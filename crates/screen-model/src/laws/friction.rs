//! Coulomb friction at an interface (eq. 17): the sieve under layer 1, or two layers. Its
//! relation (the slip of each layer against what is below it, the traction on the layers'
//! stack), its modes, their switching functions, their transitions and the hold of an
//! interface that sticks.

use nalgebra::Vector4;

use super::{mode_of, sgn, Law};
use crate::assembly::{Assembly, Forces, Solved, Stage};
use crate::layout::{xd_layer, Coordinates, ALPHA, LAYERS, RATE, X};
use crate::model::Model;

/// Mode of one friction interface (level 0: sieve–layer 1; level i: layer i–layer i+1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Friction {
    /// The upper body slips in the negative direction relative to the lower.
    SlipNegative = 0,
    /// No slip; the force is the constraint's.
    Stick = 1,
    SlipPositive = 2,
}

/// The literal law on the upper body: `T = −mu·F·branch`, `branch` the `sgn` of its slip
/// velocity against the lower body, `F` the normal force.
pub fn friction_force(mu: f64, normal: f64, branch: f64) -> f64 {
    -mu * normal * branch
}

impl Friction {
    /// The `sgn` of the slip a slipping mode holds; `None` when sticking (the force is the
    /// constraint's, found with the accelerations).
    pub fn branch(self) -> Option<f64> {
        match self {
            Friction::SlipNegative => Some(-1.0),
            Friction::Stick => None,
            Friction::SlipPositive => Some(1.0),
        }
    }

    /// A slipping mode's switching functions from the slip velocity alone; `None` when
    /// sticking (bounded by the force).
    pub fn switching_by_motion(self, slip: f64, eps_v: f64) -> Option<(f64, f64)> {
        match self {
            Friction::SlipPositive => Some((slip + eps_v, f64::MAX)),
            Friction::SlipNegative => Some((eps_v - slip, f64::MAX)),
            Friction::Stick => None,
        }
    }

    /// A sticking interface's switching functions: the traction `t` stays within `±mu·normal`.
    pub fn switching_by_force(t: f64, normal: f64, mu: f64, eps_f: f64) -> (f64, f64) {
        let bound = mu * normal;
        (bound - t + eps_f, bound + t + eps_f)
    }

    /// The mode after switching function 0 (`first`) or 1 reached zero.
    pub fn next(self, first: bool) -> Friction {
        match (self, first) {
            (Friction::Stick, true) => Friction::SlipNegative,
            (Friction::Stick, false) => Friction::SlipPositive,
            _ => Friction::Stick,
        }
    }

    /// The mode a slip velocity implies where it rules the present one out.
    pub fn from_rates(self, slip: f64, eps_v: f64) -> Friction {
        super::by_rate(self, slip, eps_v, Friction::SlipPositive, Friction::SlipNegative)
    }
}

/// Coulomb's law at one interface: the coefficient `mu` and the hystereses of its switching
/// functions.
#[derive(Clone, Copy, Debug)]
pub struct Coulomb {
    pub mu: f64,
    pub eps_v: f64,
    pub eps_f: f64,
}

/// A sticking interface's traction on the layer above and the normal load it carries.
#[derive(Clone, Copy, Debug)]
pub struct Traction {
    pub t: f64,
    pub normal: f64,
}

/// The rate along the riddle of what is below layer `c`: the sieve point under the layers
/// (`xd − w·alphad`) for layer 0, else the layer below.
#[inline(always)]
fn below_rate(model: &Model, y: &Coordinates, c: usize) -> f64 {
    if c == 0 {
        y[X + RATE] - model.p.w * y[ALPHA + RATE]
    } else {
        y[xd_layer(c - 1)]
    }
}

/// The interfaces are numbered by the layer above them. The force of a mode is the traction
/// per unit of the interface's normal load, which the accelerations give.
impl Law for Friction {
    type Coefficients = Coulomb;
    /// The slip velocity of each layer against what is below it.
    type Relation = [f64; LAYERS];
    type Local = f64;
    type Entered = ();
    type Reaction = Traction;
    const FUNCTIONS: usize = 2;
    const REST: Self = Friction::Stick;
    const STAGE: Stage = Stage::Along;

    #[inline(always)]
    fn coefficients(model: &Model, _: usize) -> Coulomb {
        Coulomb { mu: model.p.mu, eps_v: model.eps_v, eps_f: model.eps_f }
    }
    #[inline(always)]
    fn relation(model: &Model, y: &Coordinates) -> [f64; LAYERS] {
        let mut slip = [0.0; LAYERS];
        let mut lower = below_rate(model, y, 0);
        for (c, v) in slip.iter_mut().enumerate() {
            *v = y[xd_layer(c)] - lower;
            lower = y[xd_layer(c)];
        }
        slip
    }
    #[inline(always)]
    fn local(slip: &[f64; LAYERS], element: usize) -> f64 {
        slip[element]
    }
    #[inline(always)]
    fn reaction(_: &[f64; LAYERS], solved: &Solved, c: usize) -> Traction {
        Traction { t: solved.traction[c], normal: solved.normal_at(c) }
    }

    #[inline(always)]
    fn enter(model: &Model, slip: &[f64; LAYERS], modes: Option<&[Self]>, at: &mut Assembly) {
        for c in 0..LAYERS {
            match Self::force(mode_of(modes, c), &Self::coefficients(model, c), &slip[c]) {
                Some(per_load) => at.interfaces.free[c] = at.normal[c] * per_load,
                None => at.interfaces.held[c] = true,
            }
        }
    }
    /// What the friction dissipates: each traction against its slip.
    #[inline(always)]
    fn finish(_: &Model, slip: &[f64; LAYERS], _: Option<&[Self]>, _: &(), solved: &Solved, _: &mut Forces) -> f64 {
        let mut friction_loss = 0.0;
        for c in 0..LAYERS {
            friction_loss -= solved.traction[c] * slip[c];
        }
        friction_loss
    }

    fn code(self) -> u8 {
        self as u8
    }
    fn from_code(code: u8) -> Option<Self> {
        [Friction::SlipNegative, Friction::Stick, Friction::SlipPositive].get(usize::from(code)).copied()
    }

    #[inline(always)]
    fn literal(k: &Coulomb, slip: &f64) -> f64 {
        -k.mu * sgn(*slip)
    }
    #[inline(always)]
    fn mode_force(self, k: &Coulomb, _: &f64) -> Option<f64> {
        self.branch().map(|branch| -k.mu * branch)
    }

    #[inline(always)]
    fn held(self) -> bool {
        self == Friction::Stick
    }
    #[inline(always)]
    fn switching_by_motion(self, k: &Coulomb, slip: &f64, g: &mut [f64]) {
        if let Some((a, b)) = self.switching_by_motion(*slip, k.eps_v) {
            (g[0], g[1]) = (a, b);
        }
    }
    #[inline(always)]
    fn switching_by_force(k: &Coulomb, _: &f64, r: Traction, g: &mut [f64]) {
        (g[0], g[1]) = Friction::switching_by_force(r.t, r.normal, k.mu, k.eps_f);
    }

    fn after(self, _: &Coulomb, hit: &[bool]) -> Self {
        self.next(hit[0])
    }
    fn implied(self, k: &Coulomb, slip: &f64) -> Self {
        self.from_rates(*slip, k.eps_v)
    }

    /// Gives the layers above the interface the rate along the riddle of what is below them.
    fn hold(model: &Model, y: &mut Coordinates, modes: &[Self], c: usize) {
        let delta = below_rate(model, y, c) - y[xd_layer(c)];
        for i in c..LAYERS {
            if i > c && modes[i] != Friction::Stick {
                break;
            }
            y[xd_layer(i)] += delta;
        }
    }

    /// The layers sticking to the sieve take its rate change along the riddle.
    fn carry(model: &Model, y: &mut Coordinates, modes: &[Self], dqd: &Vector4<f64>) {
        for c in 0..LAYERS {
            if modes[c] != Friction::Stick {
                break;
            }
            y[xd_layer(c)] += dqd[0] - model.p.w * dqd[2];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn friction_opposes_the_slip_in_proportion_to_the_load() {
        assert_eq!(friction_force(0.4, 100.0, 1.0), -40.0);
        assert_eq!(friction_force(0.4, 100.0, -1.0), 40.0);
        assert_eq!(friction_force(0.4, 250.0, 1.0), 2.5 * friction_force(0.4, 100.0, 1.0));
        assert_eq!(friction_force(0.4, 100.0, 0.0), 0.0);
    }

    #[test]
    fn sticking_ends_at_the_friction_cone() {
        let (mu, n) = (0.4, 100.0);
        let (a, b) = Friction::switching_by_force(39.0, n, mu, 0.0);
        assert!(a > 0.0 && b > 0.0);
        // Past +mu·N the upper body is pulled forward by the lower: it slips backwards.
        let (a, _) = Friction::switching_by_force(41.0, n, mu, 0.0);
        assert!(a < 0.0);
        assert_eq!(Friction::Stick.next(true), Friction::SlipNegative);
        let (_, b) = Friction::switching_by_force(-41.0, n, mu, 0.0);
        assert!(b < 0.0);
        assert_eq!(Friction::Stick.next(false), Friction::SlipPositive);
        // Slipping ends when the slip velocity reaches zero.
        assert!(Friction::SlipPositive.switching_by_motion(-1e-3, 1e-10).unwrap().0 < 0.0);
        assert_eq!(Friction::SlipPositive.next(true), Friction::Stick);
    }
}
