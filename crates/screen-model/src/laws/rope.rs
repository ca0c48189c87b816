//! The rope spring's tension with hysteresis (eq. 6), its modes, their switching functions
//! and their transitions.

/// Branch of a rope's hysteresis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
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
