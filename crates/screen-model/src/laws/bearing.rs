//! The bearing's resistance (eq. 2g): its relation (the vibrator's speed relative to the
//! body, the moment between them), its modes (the sign of the relative speed, free at rest, or
//! held), their switching functions, their transitions, and the constraint of a held bearing:
//! the vibrator tied to the body.

use super::{mode_of, sgn, Law};
use crate::assembly::{Assembly, Forces, Solved, Stage};
use crate::body::Held;
use crate::layout::{Coordinates, ALPHA, PHI, RATE};
use crate::model::Model;

/// Mode of the bearing: the `sgn(phid − alphad)` it holds, or the relative speed held at zero.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(i8)]
pub enum Bearing {
    Negative = -1,
    /// At relative rest without a constant resistance (`M_r = 0`): `M_o = 0`, as `sgn(0) = 0`.
    Rest = 0,
    Positive = 1,
    /// Relative speed held at zero by a constant resistance (`M_r > 0`): the moment is the
    /// constraint's, within `±(c·phid² + M_r)`. The sliding mode of eq. 2g at standstill.
    Held = 2,
}

/// The literal law with a constant part: `M_o = (c·phid² + M_r)·branch`, `branch` the `sgn`
/// of `phid − alphad`.
pub fn bearing_moment(c: f64, m_r: f64, phid: f64, branch: f64) -> f64 {
    (c * phid * phid + m_r) * branch
}

impl Bearing {
    /// The `sgn` of the relative speed the mode holds; `None` when held (the moment is the
    /// constraint's, found with the accelerations).
    pub fn branch(self) -> Option<f64> {
        match self {
            Bearing::Negative => Some(-1.0),
            Bearing::Rest => Some(0.0),
            Bearing::Positive => Some(1.0),
            Bearing::Held => None,
        }
    }

    /// The mode's two switching functions from the relative speed `rel` alone; `None` when
    /// held (bounded by the moment). Function 0 ends in the positive sense, 1 in the negative.
    pub fn switching_by_motion(self, rel: f64, eps_v: f64) -> Option<(f64, f64)> {
        match self {
            Bearing::Negative => Some((eps_v - rel, f64::MAX)),
            Bearing::Rest => Some((eps_v - rel, eps_v + rel)),
            Bearing::Positive => Some((rel + eps_v, f64::MAX)),
            Bearing::Held => None,
        }
    }

    /// A held bearing's switching functions: its moment `m_o` stays within `±bound`, the
    /// resistance `c·phid² + M_r` of eq. 2g.
    pub fn switching_by_force(m_o: f64, bound: f64, eps: f64) -> (f64, f64) {
        (bound - m_o + eps, bound + m_o + eps)
    }

    /// The mode after switching function 0 (`first`) or 1 reached zero: a turning bearing
    /// comes to rest, held if it has a constant resistance (`can_hold`); a bearing at rest
    /// turns the way the function says.
    pub fn next(self, first: bool, can_hold: bool) -> Bearing {
        match (self, first) {
            (Bearing::Rest | Bearing::Held, true) => Bearing::Positive,
            (Bearing::Rest | Bearing::Held, false) => Bearing::Negative,
            _ if can_hold => Bearing::Held,
            _ => Bearing::Rest,
        }
    }

    /// The mode a relative speed implies where it rules the present one out.
    pub fn from_rates(self, rel: f64, eps_v: f64) -> Bearing {
        super::by_rate(self, rel, eps_v, Bearing::Positive, Bearing::Negative)
    }
}

/// The bearing's resistance `c·phid² + M_r` and the hystereses of its switching functions.
#[derive(Clone, Copy, Debug)]
pub struct Resistance {
    pub c: f64,
    pub m_r: f64,
    pub eps_v: f64,
    pub eps_moment: f64,
}

/// The vibrator's speed `phid` and its speed relative to the body, `phid − alphad`.
#[derive(Clone, Copy, Debug)]
pub struct Turning {
    pub phid: f64,
    pub rel: f64,
}

impl Resistance {
    /// `c·phid² + M_r`: the moment's magnitude while the bearing turns, the bound of a held one.
    #[inline(always)]
    pub fn at(&self, phid: f64) -> f64 {
        bearing_moment(self.c, self.m_r, phid, 1.0)
    }
}

/// The moment acts on the body with `+` and on the vibrator with `−`.
impl Law for Bearing {
    type Coefficients = Resistance;
    type Relation = Turning;
    type Local = Turning;
    /// The moment entered, a held bearing's `0.0`.
    type Entered = f64;
    /// The held bearing's moment `M_o`.
    type Reaction = f64;
    const FUNCTIONS: usize = 2;
    const REST: Self = Bearing::Rest;
    const STAGE: Stage = Stage::Body;

    #[inline(always)]
    fn coefficients(model: &Model, _: usize) -> Resistance {
        Resistance { c: model.p.c, m_r: model.p.m_r, eps_v: model.eps_v, eps_moment: model.eps_moment }
    }
    #[inline(always)]
    fn relation(_: &Model, y: &Coordinates) -> Turning {
        let phid = y[PHI + RATE];
        Turning { phid, rel: phid - y[ALPHA + RATE] }
    }
    #[inline(always)]
    fn local(at: &Turning, _: usize) -> Turning {
        *at
    }
    #[inline(always)]
    fn reaction(_: &Turning, solved: &Solved, _: usize) -> f64 {
        solved.tie_moment
    }

    #[inline(always)]
    fn enter(model: &Model, at: &Turning, modes: Option<&[Self]>, to: &mut Assembly) -> f64 {
        let m_o = Self::force(mode_of(modes, 0), &Self::coefficients(model, 0), at).unwrap_or(0.0);
        to.b[2] += m_o;
        to.b[3] -= m_o;
        m_o
    }
    /// What the bearing dissipates: its moment times the relative speed.
    #[inline(always)]
    fn finish(_: &Model, at: &Turning, modes: Option<&[Self]>, m_o: &f64, solved: &Solved, forces: &mut Forces) -> f64 {
        let m_o = if modes.is_some_and(|m| m[0].held()) { solved.tie_moment } else { *m_o };
        forces.bearing_moment = m_o;
        m_o * at.rel
    }

    fn code(self) -> u8 {
        self as i8 as u8
    }
    fn from_code(code: u8) -> Option<Self> {
        match code as i8 {
            -1 => Some(Bearing::Negative),
            0 => Some(Bearing::Rest),
            1 => Some(Bearing::Positive),
            2 => Some(Bearing::Held),
            _ => None,
        }
    }

    #[inline(always)]
    fn literal(k: &Resistance, at: &Turning) -> f64 {
        k.at(at.phid) * sgn(at.rel)
    }
    #[inline(always)]
    fn mode_force(self, k: &Resistance, at: &Turning) -> Option<f64> {
        self.branch().map(|branch| k.at(at.phid) * branch)
    }

    #[inline(always)]
    fn held(self) -> bool {
        self == Bearing::Held
    }
    #[inline(always)]
    fn switching_by_motion(self, k: &Resistance, at: &Turning, g: &mut [f64]) {
        if let Some((a, b)) = self.switching_by_motion(at.rel, k.eps_v) {
            (g[0], g[1]) = (a, b);
        }
    }
    #[inline(always)]
    fn switching_by_force(k: &Resistance, at: &Turning, m_o: f64, g: &mut [f64]) {
        (g[0], g[1]) = Bearing::switching_by_force(m_o, k.at(at.phid), k.eps_moment);
    }

    fn after(self, k: &Resistance, hit: &[bool]) -> Self {
        self.next(hit[0], k.m_r > 0.0)
    }
    fn implied(self, k: &Resistance, at: &Turning) -> Self {
        self.from_rates(at.rel, k.eps_v)
    }
    /// A bearing with a constant resistance holds the vibrator at rest.
    fn at_rest(k: &Resistance) -> Self {
        if k.m_r > 0.0 {
            Bearing::Held
        } else {
            Bearing::Rest
        }
    }

    /// The vibrator takes the body's rate: the relative speed is held from zero.
    fn hold(_: &Model, y: &mut Coordinates, _: &[Self], _: usize) {
        y[PHI + RATE] = y[ALPHA + RATE];
    }
    /// A held bearing ties the vibrator to the body.
    fn constrain(_: &Model, _: &Turning, modes: &[Self], held: &mut Held) {
        held.tie |= modes[0].held();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resistance_grows_with_the_square_of_the_speed_against_the_motion() {
        let (c, m_r) = (1e-4, 0.2);
        assert_eq!(bearing_moment(c, 0.0, -100.0, -1.0), -1.0);
        assert!((bearing_moment(c, m_r, 200.0, 1.0) - (4.0 + m_r)).abs() < 1e-12);
        assert_eq!(bearing_moment(c, m_r, 50.0, 0.0), 0.0);
        let ev = 1e-10;
        assert!(Bearing::Positive.switching_by_motion(-1e-3, ev).unwrap().0 < 0.0);
        assert!(Bearing::Positive.switching_by_motion(1e-3, ev).unwrap().0 > 0.0);
        assert_eq!(Bearing::Positive.next(true, false), Bearing::Rest);
        assert_eq!(Bearing::Positive.next(true, true), Bearing::Held);
        let (up, down) = Bearing::Rest.switching_by_motion(-1e-3, ev).unwrap();
        assert!(up > 0.0 && down < 0.0);
        assert_eq!(Bearing::Rest.next(false, true), Bearing::Negative);
    }

    #[test]
    fn a_held_bearing_breaks_away_where_the_moment_needed_exceeds_its_resistance() {
        let bound = 0.3;
        let (a, b) = Bearing::switching_by_force(0.29, bound, 0.0);
        assert!(a > 0.0 && b > 0.0);
        // Holding needs more resistance than the bearing has: it turns the way it is pushed.
        assert!(Bearing::switching_by_force(0.31, bound, 0.0).0 < 0.0);
        assert_eq!(Bearing::Held.next(true, true), Bearing::Positive);
        assert!(Bearing::switching_by_force(-0.31, bound, 0.0).1 < 0.0);
        assert_eq!(Bearing::Held.next(false, true), Bearing::Negative);
    }
}
