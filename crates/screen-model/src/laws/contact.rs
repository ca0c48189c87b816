//! The impact law of a normal contact (eq. 12–16, after Michalczyk 2008): its relation (the
//! penetration under each feed element, the force on the column's stack), its modes, their
//! switching functions, their transitions and the hold of a contact that sticks.

use nalgebra::Vector4;

use super::{mode_of, sgn, Law};
use crate::assembly::{Assembly, Forces, Solved, Stage};
use crate::layout::{y_elem, yd_elem, Coordinates, ALPHA, COLUMNS, CONTACTS, LAYERS, RATE, Y};
use crate::model::Model;

/// Mode of one normal contact: under layer 1 (level 0) or between layers (levels 1..3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Contact {
    /// Gap open, no force.
    Free = 0,
    /// `F = kc·d`, penetration growing.
    Compressing = 1,
    /// `F = R²·kc·d`, penetration shrinking.
    Restoring = 2,
    /// Penetration held, force is the constraint's.
    Stuck = 3,
}

/// Penetration of a contact beyond which a closing gap counts as touching, m.
pub const EPS_GAP: f64 = 1e-13;

/// The literal law: `F = kc·d·(1 − (1−R²)/2·(1 − branch))` for a penetration `d > 0`, else 0.
/// `branch` is `sgn` of the penetration rate: +1 compressing, −1 restoring.
pub fn impact_force(d: f64, kc: f64, r: f64, branch: f64) -> f64 {
    if d > 0.0 {
        impact_branch(d, kc, r, branch)
    } else {
        0.0
    }
}

/// The law's force on one branch, extended smoothly to `d ≤ 0`: what a mode that holds the
/// contact closed applies (the mode ends where the gap opens).
pub fn impact_branch(d: f64, kc: f64, r: f64, branch: f64) -> f64 {
    kc * d * (1.0 - 0.5 * (1.0 - r * r) * (1.0 - branch))
}

impl Contact {
    /// The force of the mode at penetration `d`; a stuck contact's is the constraint's, found
    /// with the accelerations (`None`).
    pub fn force(self, d: f64, kc: f64, r: f64) -> Option<f64> {
        match self {
            Contact::Free => Some(0.0),
            Contact::Compressing => Some(impact_branch(d, kc, r, 1.0)),
            Contact::Restoring => Some(impact_branch(d, kc, r, -1.0)),
            Contact::Stuck => None,
        }
    }

    /// The mode's two switching functions from the penetration `d` and its rate `dd` alone
    /// (positive while the mode holds); `None` for the stuck mode, bounded by its force.
    pub fn switching_by_motion(self, d: f64, dd: f64, elastic: bool, eps_v: f64) -> Option<(f64, f64)> {
        let never = f64::MAX;
        match self {
            Contact::Free => Some((EPS_GAP - d, never)),
            Contact::Compressing if elastic => Some((d + EPS_GAP, never)),
            Contact::Compressing => Some((dd + eps_v, never)),
            Contact::Restoring => Some((eps_v - dd, d + EPS_GAP)),
            Contact::Stuck => None,
        }
    }

    /// A stuck contact's switching functions: its force `f` stays between the restoring
    /// branch `R²·kc·d` and the compressing branch `kc·d` (`spring`).
    pub fn switching_by_force(f: f64, spring: f64, r: f64, eps_f: f64) -> (f64, f64) {
        (f - r * r * spring + eps_f, spring - f + eps_f)
    }

    /// The mode after switching function 0 (`first`) or 1 reached zero.
    pub fn next(self, first: bool, elastic: bool) -> Contact {
        match (self, first) {
            (Contact::Free, _) => Contact::Compressing,
            (Contact::Compressing, _) if elastic => Contact::Free,
            (Contact::Compressing, _) => Contact::Stuck,
            // Penetration rate back at zero with the gap still closed: the law's force jumps
            // between R²·kc·d and kc·d there, so the contact first holds (Filippov).
            (Contact::Restoring, true) if elastic => Contact::Compressing,
            (Contact::Restoring, true) => Contact::Stuck,
            (Contact::Restoring, false) => Contact::Free,
            (Contact::Stuck, true) => Contact::Restoring,
            (Contact::Stuck, false) => Contact::Compressing,
        }
    }

    /// The mode a state's rates imply, where they rule the present one out: a closed contact
    /// with a penetration rate compresses or restores; a held rate stays held.
    pub fn from_rates(self, d: f64, dd: f64, eps_v: f64) -> Contact {
        if d <= 0.0 {
            Contact::Free
        } else if dd > eps_v || (self == Contact::Free && dd >= 0.0) {
            Contact::Compressing
        } else if dd < -eps_v {
            Contact::Restoring
        } else {
            self
        }
    }
}

/// The impact law at one contact: its level's stiffness `kc`, the restitution `R`, and the
/// hystereses of its switching functions.
#[derive(Clone, Copy, Debug)]
pub struct Impact {
    pub kc: f64,
    pub r: f64,
    /// `R = 1`: compression and restitution on one branch.
    pub elastic: bool,
    pub eps_v: f64,
    pub eps_f: f64,
}

/// A contact's penetration `d` and its rate `dd`.
#[derive(Clone, Copy, Debug)]
pub struct Gap {
    pub d: f64,
    pub dd: f64,
}

/// The index of the contact of column `j` at level `c`.
pub const fn contact(j: usize, c: usize) -> usize {
    LAYERS * j + c
}

/// The normal position and rate of what is below the element of column `j` at level `c`:
/// the sieve under the column (`y + p_j·alpha`) at level 0, else the element below.
#[inline(always)]
fn below(model: &Model, y: &Coordinates, j: usize, c: usize) -> (f64, f64) {
    if c == 0 {
        (y[Y] + model.lever[j] * y[ALPHA], y[Y + RATE] + model.lever[j] * y[ALPHA + RATE])
    } else {
        (y[y_elem(c - 1, j)], y[yd_elem(c - 1, j)])
    }
}

/// The contacts are numbered `LAYERS·j + c`: column j, level c ([`contact`]). Each pushes the
/// element above it up its column and the body below it down, at the sieve under the column.
impl Law for Contact {
    type Coefficients = Impact;
    type Relation = [Gap; CONTACTS];
    type Local = Gap;
    type Entered = ();
    /// The contact's force on the element above it.
    type Reaction = f64;
    const FUNCTIONS: usize = 2;
    const REST: Self = Contact::Stuck;
    const STAGE: Stage = Stage::Normal;

    #[inline(always)]
    fn coefficients(model: &Model, element: usize) -> Impact {
        let (p, c) = (&model.p, element % LAYERS);
        Impact { kc: model.kc[c], r: p.r, elastic: model.elastic_contacts(), eps_v: model.eps_v, eps_f: model.eps_f }
    }
    #[inline(always)]
    fn relation(model: &Model, y: &Coordinates) -> [Gap; CONTACTS] {
        let mut gaps = [Gap { d: 0.0, dd: 0.0 }; CONTACTS];
        for j in 0..COLUMNS {
            let (mut below, mut below_rate) = below(model, y, j, 0);
            for c in 0..LAYERS {
                let (pos, rate) = (y[y_elem(c, j)], y[yd_elem(c, j)]);
                gaps[contact(j, c)] = Gap { d: below - pos, dd: below_rate - rate };
                (below, below_rate) = (pos, rate);
            }
        }
        gaps
    }
    #[inline(always)]
    fn local(gaps: &[Gap; CONTACTS], element: usize) -> Gap {
        gaps[element]
    }
    #[inline(always)]
    fn reaction(_: &[Gap; CONTACTS], solved: &Solved, element: usize) -> f64 {
        solved.normal_force[element / LAYERS][element % LAYERS]
    }

    #[inline(always)]
    fn enter(model: &Model, gaps: &[Gap; CONTACTS], modes: Option<&[Self]>, at: &mut Assembly) {
        for j in 0..COLUMNS {
            let column = &mut at.columns[j];
            for c in 0..LAYERS {
                let k = contact(j, c);
                match <Self as Law>::force(mode_of(modes, k), &Self::coefficients(model, k), &gaps[k]) {
                    Some(f) => column.free[c] = f,
                    None => column.held[c] = true,
                }
            }
        }
    }
    /// What the impacts dissipate: each force less its spring's, times the penetration rate.
    #[inline(always)]
    fn finish(
        model: &Model,
        gaps: &[Gap; CONTACTS],
        modes: Option<&[Self]>,
        _: &(),
        solved: &Solved,
        forces: &mut Forces,
    ) -> f64 {
        let mut impact_loss = 0.0;
        for j in 0..COLUMNS {
            for c in 0..LAYERS {
                let k = contact(j, c);
                let spring = Self::spring(mode_of(modes, k), &Self::coefficients(model, k), &gaps[k]).unwrap_or(0.0);
                impact_loss += (solved.normal_force[j][c] - spring) * gaps[k].dd;
            }
        }
        forces.sieve_normal = (0..COLUMNS).map(|j| solved.normal_force[j][0]).sum();
        impact_loss
    }
    /// `½·kc·d²` of each closed contact.
    fn stored(model: &Model, gaps: &[Gap; CONTACTS]) -> f64 {
        let mut energy = 0.0;
        for (k, gap) in gaps.iter().enumerate() {
            let d = gap.d.max(0.0);
            energy += 0.5 * model.contact_stiffness(k % LAYERS) * d * d;
        }
        energy
    }

    fn code(self) -> u8 {
        self as u8
    }
    fn from_code(code: u8) -> Option<Self> {
        [Contact::Free, Contact::Compressing, Contact::Restoring, Contact::Stuck].get(usize::from(code)).copied()
    }

    #[inline(always)]
    fn literal(k: &Impact, at: &Gap) -> f64 {
        impact_force(at.d, k.kc, k.r, sgn(at.dd))
    }
    #[inline(always)]
    fn mode_force(self, k: &Impact, at: &Gap) -> Option<f64> {
        self.force(at.d, k.kc, k.r)
    }
    #[inline(always)]
    fn spring(mode: Option<Self>, k: &Impact, at: &Gap) -> Option<f64> {
        let engaged = match mode {
            None => at.d > 0.0,
            Some(mode) => mode != Contact::Free,
        };
        engaged.then_some(k.kc * at.d)
    }

    #[inline(always)]
    fn held(self) -> bool {
        self == Contact::Stuck
    }
    #[inline(always)]
    fn switching_by_motion(self, k: &Impact, at: &Gap, g: &mut [f64]) {
        if let Some((a, b)) = self.switching_by_motion(at.d, at.dd, k.elastic, k.eps_v) {
            (g[0], g[1]) = (a, b);
        }
    }
    #[inline(always)]
    fn switching_by_force(k: &Impact, at: &Gap, f: f64, g: &mut [f64]) {
        (g[0], g[1]) = Contact::switching_by_force(f, k.kc * at.d, k.r, k.eps_f);
    }

    fn after(self, k: &Impact, hit: &[bool]) -> Self {
        self.next(hit[0], k.elastic)
    }
    fn implied(self, k: &Impact, at: &Gap) -> Self {
        self.from_rates(at.d, at.dd, k.eps_v)
    }

    /// Each column compressed by the weight it carries: the contact at level c by that of the
    /// `L − c` elements above it.
    fn settle(model: &Model, y: &mut Coordinates) {
        for j in 0..COLUMNS {
            let weight = model.m_elem[j] * model.p.g * model.cos_beta;
            let mut level = y[Y] + model.lever[j] * y[ALPHA];
            for c in 0..LAYERS {
                level -= (LAYERS - c) as f64 * weight / model.contact_stiffness(c);
                y[y_elem(c, j)] = level;
            }
        }
    }

    /// Gives the block above the contact the normal rate of what is below it.
    fn hold(model: &Model, y: &mut Coordinates, modes: &[Self], element: usize) {
        let (j, c) = (element / LAYERS, element % LAYERS);
        let delta = below(model, y, j, c).1 - y[yd_elem(c, j)];
        for i in c..LAYERS {
            if i > c && modes[contact(j, i)] != Contact::Stuck {
                break;
            }
            y[yd_elem(i, j)] += delta;
        }
    }

    /// The stack standing on the sieve under each column takes its rate change.
    fn carry(model: &Model, y: &mut Coordinates, modes: &[Self], dqd: &Vector4<f64>) {
        for j in 0..COLUMNS {
            for c in 0..LAYERS {
                if modes[contact(j, c)] != Contact::Stuck {
                    break;
                }
                y[yd_elem(c, j)] += dqd[1] + model.lever[j] * dqd[2];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const KC: f64 = 1e7;

    #[test]
    fn restoring_branch_is_r_squared_of_compressing() {
        let d = 1e-5;
        assert_eq!(impact_force(d, KC, 0.0, 1.0), KC * d);
        assert_eq!(impact_force(d, KC, 0.0, -1.0), 0.0);
        for r in [0.3, 0.5, 0.8] {
            let ratio = impact_force(d, KC, r, -1.0) / impact_force(d, KC, r, 1.0);
            assert!((ratio - r * r).abs() < 1e-14, "R = {r}: ratio {ratio}");
        }
        // R = 1: a plain spring both ways; an open gap carries nothing.
        assert_eq!(impact_force(d, KC, 1.0, -1.0), KC * d);
        assert_eq!(impact_force(-d, KC, 0.5, 1.0), 0.0);
    }

    #[test]
    fn energy_lost_in_one_impact_is_one_minus_r_squared() {
        // Compression stores ½·kc·d²; restitution on the R² branch gives back R² of it, the
        // kinetic energy ratio of the law's coefficient of restitution R.
        let (d_max, n) = (2e-5, 10_000);
        let work = |branch: f64, r: f64| {
            (0..n)
                .map(|i| impact_branch((i as f64 + 0.5) * d_max / n as f64, KC, r, branch) * d_max / n as f64)
                .sum::<f64>()
        };
        for r in [0.0, 0.4, 0.9] {
            let returned = work(-1.0, r) / work(1.0, r);
            assert!((returned - r * r).abs() < 1e-9, "R = {r}: {returned}");
        }
    }

    #[test]
    fn switching_functions_end_each_mode_where_the_law_changes_branch() {
        let eps = 1e-10;
        // A free gap closes at d = 0; a compressing plastic contact ends when its rate does.
        assert!(Contact::Free.switching_by_motion(-1e-6, 0.0, false, eps).unwrap().0 > 0.0);
        assert!(Contact::Free.switching_by_motion(1e-6, 0.0, false, eps).unwrap().0 < 0.0);
        assert!(Contact::Compressing.switching_by_motion(1e-6, -1e-3, false, eps).unwrap().0 < 0.0);
        let (a, b) = Contact::Restoring.switching_by_motion(-1e-6, -1e-3, false, eps).unwrap();
        assert!(a > 0.0 && b < 0.0, "restoring ends where the gap opens");
        assert_eq!(Contact::Stuck.switching_by_motion(1e-6, 0.0, false, eps), None);
        // A stuck contact holds while its force is between the branches.
        let spring = KC * 1e-5;
        let (lo, hi) = Contact::switching_by_force(0.5 * spring, spring, 0.5, 0.0);
        assert!(lo > 0.0 && hi > 0.0);
        assert!(Contact::switching_by_force(1.1 * spring, spring, 0.5, 0.0).1 < 0.0);
        assert!(Contact::switching_by_force(0.2 * spring, spring, 0.5, 0.0).0 < 0.0);
    }

    #[test]
    fn transitions_follow_the_impact_cycle() {
        let cycle: Vec<_> =
            [(Contact::Free, true), (Contact::Compressing, true), (Contact::Stuck, true), (Contact::Restoring, false)]
                .iter()
                .map(|&(m, first)| m.next(first, false))
                .collect();
        assert_eq!(cycle, [Contact::Compressing, Contact::Stuck, Contact::Restoring, Contact::Free]);
        assert_eq!(Contact::Stuck.next(false, false), Contact::Compressing);
        assert_eq!(Contact::Compressing.next(true, true), Contact::Free);
    }
}
