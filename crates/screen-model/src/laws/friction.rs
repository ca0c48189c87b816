//! Coulomb friction at an interface (eq. 17): the sieve under layer 1, or two layers; its
//! modes, their switching functions and their transitions.

/// Mode of one friction interface (level 0: sieve–layer 1; level i: layer i–layer i+1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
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
