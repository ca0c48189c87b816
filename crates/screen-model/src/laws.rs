//! The non-smooth laws of the paper, each one pure function of its branch.
//!
//! A branch is the value of the `sgn` in the law: the literal law takes it from the sign
//! of a rate, the modal integrator from the mode it holds fixed within a step.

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

/// Impact contact law (eq. 12–16, after Michalczyk 2008):
/// `F = kc·d·(1 − (1−R²)/2·(1 − branch))` for a penetration `d > 0`, else 0.
/// `branch` is `sgn` of the penetration rate: +1 compressing, −1 restoring.
pub fn impact_force(d: f64, kc: f64, r: f64, branch: f64) -> f64 {
    if d > 0.0 {
        impact_branch(d, kc, r, branch)
    } else {
        0.0
    }
}

/// The impact law's force on one branch, extended smoothly to `d ≤ 0`: what a mode that holds
/// the contact closed applies (the mode ends where the gap opens).
pub fn impact_branch(d: f64, kc: f64, r: f64, branch: f64) -> f64 {
    kc * d * (1.0 - 0.5 * (1.0 - r * r) * (1.0 - branch))
}

/// Rope tension with hysteresis (eq. 6): `S_lin = k·(1 − psi/4·(1 − branch))·(s0 + f)`,
/// and a rope cannot push: `S = max(S_lin, 0)`. `s0 = m·g/(2k)` is the static elongation,
/// `branch` is `sgn` of the elongation rate.
pub fn rope_tension(f: f64, s0: f64, k: f64, psi: f64, branch: f64) -> f64 {
    rope_branch(f, s0, k, psi, branch).max(0.0)
}

/// `S_lin` of eq. 6: the tension of a taut rope on one branch of its hysteresis.
pub fn rope_branch(f: f64, s0: f64, k: f64, psi: f64, branch: f64) -> f64 {
    k * (1.0 - 0.25 * psi * (1.0 - branch)) * (s0 + f)
}

/// Coulomb friction on the upper body of an interface (eq. 17): `T = −mu·F·branch`,
/// `branch` is `sgn` of the slip velocity of the upper body against the lower.
pub fn friction_force(mu: f64, normal: f64, branch: f64) -> f64 {
    -mu * normal * branch
}

/// Bearing resistance (eq. 2g) with a constant part: `M_o = (c·phid² + M_r)·branch`,
/// `branch` is `sgn(phid − alphad)`.
pub fn bearing_moment(c: f64, m_r: f64, phid: f64, branch: f64) -> f64 {
    (c * phid * phid + m_r) * branch
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plastic_impact_has_no_restoring_force() {
        let close = |a: f64, b: f64| (a - b).abs() < 1e-9;
        assert!(close(impact_force(1e-5, 1e7, 0.0, 1.0), 100.0));
        assert_eq!(impact_force(1e-5, 1e7, 0.0, -1.0), 0.0);
        assert_eq!(impact_force(-1e-5, 1e7, 0.0, 1.0), 0.0);
        // R = 1: elastic, the same force both ways.
        assert!(close(impact_force(1e-5, 1e7, 1.0, -1.0), 100.0));
        // The restoring branch is R² of the compressing one.
        assert!((impact_force(1e-5, 1e7, 0.5, -1.0) - 25.0).abs() < 1e-12);
    }

    #[test]
    fn rope_unloading_branch_is_one_minus_half_psi() {
        let load = rope_tension(0.0, 0.02, 1e5, 0.1, 1.0);
        let unload = rope_tension(0.0, 0.02, 1e5, 0.1, -1.0);
        assert!((unload / load - 0.95).abs() < 1e-12);
        assert_eq!(rope_tension(-0.03, 0.02, 1e5, 0.1, 1.0), 0.0);
    }

    #[test]
    fn friction_and_bearing_oppose_the_motion() {
        assert!(friction_force(0.4, 100.0, 1.0) < 0.0);
        assert!(bearing_moment(1e-4, 0.2, -100.0, -1.0) < 0.0);
        assert_eq!(sgn(0.0), 0.0);
    }
}
