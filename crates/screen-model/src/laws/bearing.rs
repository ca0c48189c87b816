//! The bearing's resistance (eq. 2g), its modes (the sign of the relative speed, or at
//! rest), their switching function and their transitions.

/// The literal law with a constant part: `M_o = (c·phid² + M_r)·branch`, `branch` the `sgn`
/// of `phid − alphad`.
pub fn bearing_moment(c: f64, m_r: f64, phid: f64, branch: f64) -> f64 {
    (c * phid * phid + m_r) * branch
}

/// The switching function of bearing mode `branch` (−1, 0 at rest, +1) at relative speed `rel`.
pub fn switching(branch: i8, rel: f64, eps_v: f64) -> f64 {
    match branch {
        0 => eps_v - rel.abs(),
        s => f64::from(s) * rel + eps_v,
    }
}

/// The mode after the switching function reached zero: a turning bearing comes to rest, a
/// bearing at rest turns the way its relative speed goes.
pub fn next(branch: i8, rel: f64) -> i8 {
    if branch != 0 {
        0
    } else {
        rel.signum() as i8
    }
}

/// The mode a relative speed implies where it rules the present one out.
pub fn from_rates(branch: i8, rel: f64, eps_v: f64) -> i8 {
    if rel.abs() > eps_v {
        rel.signum() as i8
    } else {
        branch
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
        assert!(switching(1, -1e-3, 1e-10) < 0.0 && switching(1, 1e-3, 1e-10) > 0.0);
        assert_eq!(next(1, -1e-3), 0);
        assert_eq!(next(0, -1e-3), -1);
    }
}
