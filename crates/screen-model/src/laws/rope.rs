//! The rope spring's tension with hysteresis (eq. 6): its relation (each rope's elongation,
//! eq. 7–11, and the generalized force of its tension on the body), its modes, their switching
//! functions, their transitions, and the constraint of a held rope: a row of the body's system.

use super::{mode_of, sgn, Law};
use crate::assembly::{Assembly, Forces, Solved, Stage};
use crate::body::{Held, Row};
use crate::laws::contact::EPS_GAP;
use crate::layout::{Coordinates, ALPHA, RATE, X, Y};
use crate::model::Model;
use crate::ropes::{self, RopeKinematics};

/// Branch of a rope's hysteresis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Rope {
    Loading = 0,
    Unloading = 1,
    /// Elongation held still, the tension between the branches: the sliding mode of the
    /// hysteresis near rest.
    Held = 2,
}

/// The literal law: `S_lin = k·(1 − psi/4·(1 − branch))·(s0 + f)`, and a rope cannot push:
/// `S = max(S_lin, 0)`. `s0 = m·g/(2k)` is the static elongation, `branch` the `sgn` of the
/// elongation rate.
pub fn rope_tension(f: f64, s0: f64, k: f64, psi: f64, branch: f64) -> f64 {
    rope_branch(f, s0, k, psi, branch).max(0.0)
}

/// `S_lin`: the tension of a taut rope on one branch of its hysteresis.
pub fn rope_branch(f: f64, s0: f64, k: f64, psi: f64, branch: f64) -> f64 {
    k * (1.0 - 0.25 * psi * (1.0 - branch)) * (s0 + f)
}

impl Rope {
    /// The tension of the mode for a taut rope; a held rope's is the constraint's (`None`).
    pub fn tension(self, f: f64, s0: f64, k: f64, psi: f64) -> Option<f64> {
        match self {
            Rope::Loading => Some(rope_branch(f, s0, k, psi, 1.0)),
            Rope::Unloading => Some(rope_branch(f, s0, k, psi, -1.0)),
            Rope::Held => None,
        }
    }

    /// A branch's switching functions from the elongation rate `fd` alone; `None` when held
    /// (bounded by the tension).
    pub fn switching_by_motion(self, fd: f64, eps_v: f64) -> Option<(f64, f64)> {
        match self {
            Rope::Loading => Some((fd + eps_v, f64::MAX)),
            Rope::Unloading => Some((eps_v - fd, f64::MAX)),
            Rope::Held => None,
        }
    }

    /// A held rope's switching functions: its tension `s` stays between the unloading branch
    /// `(1 − psi/2)·loading` and the loading branch.
    pub fn switching_by_force(s: f64, loading: f64, psi: f64, eps: f64) -> (f64, f64) {
        (s - (1.0 - 0.5 * psi) * loading + eps, loading - s + eps)
    }

    /// The mode after switching function 0 (`first`) or 1 reached zero; a taut rope with
    /// hysteresis holds where its rate turns.
    pub fn next(self, first: bool, can_hold: bool) -> Rope {
        match (self, first) {
            (Rope::Held, true) => Rope::Unloading,
            (Rope::Held, false) => Rope::Loading,
            _ if can_hold => Rope::Held,
            (Rope::Loading, _) => Rope::Unloading,
            (Rope::Unloading, _) => Rope::Loading,
        }
    }

    /// The branch an elongation rate implies where it rules the present one out.
    pub fn from_rates(self, fd: f64, eps_v: f64) -> Rope {
        super::by_rate(self, fd, eps_v, Rope::Loading, Rope::Unloading)
    }
}

/// The taut-or-slack switching function from the stretch `s0 + f`.
pub fn switching_taut(taut: bool, stretch: f64, eps_gap: f64) -> f64 {
    if taut {
        stretch + eps_gap
    } else {
        eps_gap - stretch
    }
}

/// The mode of one rope: the branch of its hysteresis, and whether it is taut (the spring
/// pulls) or slack.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct RopeMode {
    pub branch: Rope,
    pub taut: bool,
}

/// The rope law of both ropes: the spring's stiffness `k`, its hysteresis `psi`, the static
/// elongation `s0`, and the hystereses of the switching functions.
#[derive(Clone, Copy, Debug)]
pub struct Hysteresis {
    pub k: f64,
    pub psi: f64,
    pub s0: f64,
    pub eps_v: f64,
    pub eps_rope: f64,
}

/// A rope's elongation `f` (eq. 7) and its rate `fd` (eq. 8).
#[derive(Clone, Copy, Debug)]
pub struct Stretch {
    pub f: f64,
    pub fd: f64,
}

impl RopeMode {
    /// A taut rope held: its tension is its row's multiplier.
    fn holds(self) -> bool {
        self.held() && self.taut
    }
}

/// Functions 0 and 1 end the branch, function 2 ends taut or slack. The ropes' holds are
/// coupled through the body: both are made at once, by the body's projection on their rows.
impl Law for RopeMode {
    type Coefficients = Hysteresis;
    type Relation = RopeKinematics;
    type Local = Stretch;
    /// The tensions entered, a held rope's `0.0`.
    type Entered = [f64; 2];
    /// The held rope's tension.
    type Reaction = f64;
    const FUNCTIONS: usize = 3;
    const REST: Self = RopeMode { branch: Rope::Held, taut: true };
    /// The balance is sought on the ropes' loading branch; at rest they then hold still.
    const BALANCE: Self = RopeMode { branch: Rope::Loading, taut: true };
    const STAGE: Stage = Stage::Body;
    const HOLDS_EACH: bool = false;

    #[inline(always)]
    fn coefficients(model: &Model, _: usize) -> Hysteresis {
        let p = &model.p;
        Hysteresis { k: p.k, psi: p.psi, s0: model.s0, eps_v: model.eps_v, eps_rope: model.eps_rope }
    }
    #[inline(always)]
    fn relation(model: &Model, y: &Coordinates) -> RopeKinematics {
        let q = [y[X], y[Y], y[ALPHA]];
        let qd = [y[X + RATE], y[Y + RATE], y[ALPHA + RATE]];
        ropes::kinematics(model, q, qd)
    }
    #[inline(always)]
    fn local(rk: &RopeKinematics, i: usize) -> Stretch {
        Stretch { f: rk.f[i], fd: rk.fd[i] }
    }
    #[inline(always)]
    fn reaction(_: &RopeKinematics, solved: &Solved, i: usize) -> f64 {
        solved.multipliers[i]
    }

    /// The tensions' generalized force on `(x, y, alpha)` (eq. 9); a held rope's is its row's.
    #[inline(always)]
    fn enter(model: &Model, rk: &RopeKinematics, modes: Option<&[Self]>, at: &mut Assembly) -> [f64; 2] {
        let k = Self::coefficients(model, 0);
        let s = std::array::from_fn(|i| Self::force(mode_of(modes, i), &k, &Self::local(rk, i)).unwrap_or(0.0));
        let force = ropes::generalized_force(model, s, rk.delta);
        for k in 0..3 {
            at.b[k] += force[k];
        }
        s
    }
    /// What the hysteresis dissipates: each tension less its spring's, times the elongation rate.
    #[inline(always)]
    fn finish(
        model: &Model,
        rk: &RopeKinematics,
        modes: Option<&[Self]>,
        entered: &[f64; 2],
        solved: &Solved,
        forces: &mut Forces,
    ) -> f64 {
        let held = |i: usize| modes.is_some_and(|m| m[i].holds());
        let s: [f64; 2] = std::array::from_fn(|i| if held(i) { solved.multipliers[i] } else { entered[i] });
        forces.s = s;
        let k = Self::coefficients(model, 0);
        let spring = |i: usize| Self::spring(mode_of(modes, i), &k, &Self::local(rk, i));
        (0..2).filter_map(|i| spring(i).map(|spring| (s[i] - spring) * rk.fd[i])).sum()
    }
    /// `½·k·(s0 + f)²` of each taut rope.
    fn stored(model: &Model, rk: &RopeKinematics) -> f64 {
        rk.f.iter().map(|&f| ropes::potential(model, f)).sum()
    }

    fn code(self) -> u8 {
        self.branch as u8 + 3 * self.taut as u8
    }
    fn from_code(code: u8) -> Option<Self> {
        let branch = [Rope::Loading, Rope::Unloading, Rope::Held].get(usize::from(code % 3)).copied();
        (code < 6).then_some(RopeMode { branch: branch?, taut: code >= 3 })
    }

    #[inline(always)]
    fn literal(k: &Hysteresis, at: &Stretch) -> f64 {
        rope_tension(at.f, k.s0, k.k, k.psi, sgn(at.fd))
    }
    #[inline(always)]
    fn mode_force(self, k: &Hysteresis, at: &Stretch) -> Option<f64> {
        if self.taut {
            self.branch.tension(at.f, k.s0, k.k, k.psi)
        } else {
            Some(0.0)
        }
    }
    #[inline(always)]
    fn spring(mode: Option<Self>, k: &Hysteresis, at: &Stretch) -> Option<f64> {
        let taut = match mode {
            None => k.s0 + at.f > 0.0,
            Some(mode) => mode.taut,
        };
        taut.then_some(k.k * (k.s0 + at.f))
    }

    #[inline(always)]
    fn held(self) -> bool {
        self.branch == Rope::Held
    }
    fn bounded_by_force(self, mask: &mut [bool]) {
        (mask[0], mask[1], mask[2]) = (self.held(), self.held(), false);
    }
    #[inline(always)]
    fn switching_by_motion(self, k: &Hysteresis, at: &Stretch, g: &mut [f64]) {
        if let Some((a, b)) = self.branch.switching_by_motion(at.fd, k.eps_v) {
            (g[0], g[1]) = (a, b);
        }
        g[2] = switching_taut(self.taut, k.s0 + at.f, EPS_GAP);
    }
    #[inline(always)]
    fn switching_by_force(k: &Hysteresis, at: &Stretch, s: f64, g: &mut [f64]) {
        let loading = k.k * (k.s0 + at.f);
        (g[0], g[1]) = Rope::switching_by_force(s, loading, k.psi, k.eps_rope);
    }

    fn after(self, k: &Hysteresis, hit: &[bool]) -> Self {
        let mut next = self;
        if hit[0] || hit[1] {
            next.branch = self.branch.next(hit[0], k.psi > 0.0 && self.taut);
        }
        if hit[2] {
            next.taut = !self.taut;
        }
        next
    }
    fn implied(self, k: &Hysteresis, at: &Stretch) -> Self {
        RopeMode { branch: self.branch.from_rates(at.fd, k.eps_v), taut: k.s0 + at.f > 0.0 }
    }

    /// A held taut rope holds its elongation's acceleration at zero, `n_i·qdd = l_i·delta_i'²`,
    /// and its rate, `fd_i = −n_i·qd`; a slack one holds nothing.
    fn constrain(model: &Model, rk: &RopeKinematics, modes: &[Self], held: &mut Held) {
        for (i, mode) in modes.iter().enumerate() {
            if mode.holds() {
                let n = ropes::direction(model, i, rk.delta[i]);
                held.rows[i] = Some(Row { n, curvature: rk.curvature[i], rate: rk.fd[i] });
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unloading_branch_is_one_minus_half_psi_of_loading() {
        for psi in [0.05, 0.1, 0.3] {
            let ratio = rope_tension(0.003, 0.02, 1e5, psi, -1.0) / rope_tension(0.003, 0.02, 1e5, psi, 1.0);
            assert!((ratio - (1.0 - 0.5 * psi)).abs() < 1e-14, "psi = {psi}: {ratio}");
        }
        // Linear in the stretch, k its slope on the loading branch; a slack rope carries nothing.
        let slope = (rope_tension(0.002, 0.02, 1e5, 0.1, 1.0) - rope_tension(0.001, 0.02, 1e5, 0.1, 1.0)) / 0.001;
        assert!((slope - 1e5).abs() < 1e-6);
        assert_eq!(rope_tension(-0.03, 0.02, 1e5, 0.1, 1.0), 0.0);
    }

    #[test]
    fn a_held_rope_holds_between_its_branches() {
        let loading = 1000.0;
        let (a, b) = Rope::switching_by_force(970.0, loading, 0.1, 0.0);
        assert!(a > 0.0 && b > 0.0);
        assert!(Rope::switching_by_force(940.0, loading, 0.1, 0.0).0 < 0.0);
        assert!(Rope::switching_by_force(1010.0, loading, 0.1, 0.0).1 < 0.0);
        assert_eq!(Rope::Held.next(true, true), Rope::Unloading);
        assert_eq!(Rope::Loading.next(true, true), Rope::Held);
        assert_eq!(Rope::Loading.next(true, false), Rope::Unloading);
    }
}
