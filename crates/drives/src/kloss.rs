//! The static (Kloss) characteristic of docs/model.md, "Drives", 1., under a supply program.

use crate::{require_positive, BrakeCurve, DcBraking, Machine, ParamError, Phase, Sense};

/// `M = 2·M_k·s·s_k/(s² + s_k²)`: the Kloss moment at slip `s`, N·m (the form without 0/0 at
/// `s = 0`; the same as `2·M_k/(s/s_k + s_k/s)` elsewhere).
pub fn kloss_moment(s: f64, m_k: f64, s_k: f64) -> f64 {
    2.0 * m_k * s * s_k / (s * s + s_k * s_k)
}

/// `dM/ds = 2·M_k·s_k·(s_k² − s²)/(s² + s_k²)²`: the slope of [`kloss_moment`], N·m.
pub fn kloss_slope(s: f64, m_k: f64, s_k: f64) -> f64 {
    let d = s * s + s_k * s_k;
    2.0 * m_k * s_k * (s_k * s_k - s * s) / (d * d)
}

/// The Kloss drive: magnitudes and a sense, so that a sign mismatch cannot be expressed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Kloss {
    /// `|omega_s|`: synchronous speed at rated frequency, rad/s.
    pub omega_s: f64,
    /// `|M_k|`: breakdown moment, N·m.
    pub m_k: f64,
    /// `s_k`: breakdown slip, 1.
    pub s_k: f64,
    /// Drive sense: the sign of `omega_s` and `M_k`.
    pub sense: Sense,
    /// Braking law during DC injection (the program's `U_dc` applies to the dq model only).
    pub brake: BrakeCurve,
}

impl Default for Kloss {
    /// docs/model.md's defaults; the braking law is the default machine's at the default `U_dc`.
    fn default() -> Self {
        Kloss {
            omega_s: 104.72,
            m_k: 60.0,
            s_k: 0.25,
            sense: Sense::Negative,
            brake: BrakeCurve::dc_injection(&Machine::default(), DcBraking::default().u_dc),
        }
    }
}

impl Kloss {
    /// Checks that every magnitude is positive.
    pub fn validate(&self) -> Result<(), ParamError> {
        require_positive(&[
            ("omega_s", self.omega_s),
            ("M_k", self.m_k),
            ("s_k", self.s_k),
            ("M_b", self.brake.m_b),
            ("omega_b", self.brake.omega_b),
        ])
    }

    /// `omega_s` with its sign, rad/s.
    pub fn synchronous_speed(&self) -> f64 {
        self.sense.sign() * self.omega_s
    }

    /// `s = (omega_s − omega)/omega_s`: slip at shaft speed `omega`, 1.
    pub fn slip(&self, omega: f64) -> f64 {
        let w_s = self.synchronous_speed();
        (w_s - omega) / w_s
    }

    /// The static moment at shaft speed `omega` with the supply on, N·m.
    pub fn moment(&self, omega: f64) -> f64 {
        kloss_moment(self.slip(omega), self.sense.sign() * self.m_k, self.s_k)
    }

    /// The moment at shaft speed `omega` while the supply program applies `phase`, N·m.
    ///
    /// On a V/f ramp the curve keeps its shape in slip speed: `omega_s` scales with `f/f_n`,
    /// `M_k` and the breakdown slip speed `s_k·|omega_s|` stay (constant flux, `R_s` neglected).
    pub fn moment_in(&self, phase: Phase, omega: f64) -> f64 {
        match phase {
            Phase::Off => 0.0,
            Phase::Ac { ratio, .. } => {
                let w_s = self.synchronous_speed();
                kloss_moment((ratio * w_s - omega) / w_s, self.sense.sign() * self.m_k, self.s_k)
            }
            Phase::Dc { .. } => self.brake.moment(omega),
        }
    }

    /// `dM/dt` of [`moment_in`](Self::moment_in) while the speed changes at `omega_rate`
    /// (rad/s²) and the frequency ratio of the phase at `ratio_rate` (1/s, on a V/f ramp), N·m/s.
    pub fn moment_rate_in(&self, phase: Phase, ratio_rate: f64, omega: f64, omega_rate: f64) -> f64 {
        match phase {
            Phase::Off => 0.0,
            Phase::Ac { ratio, .. } => {
                let w_s = self.synchronous_speed();
                let slope = kloss_slope((ratio * w_s - omega) / w_s, self.sense.sign() * self.m_k, self.s_k);
                slope * (ratio_rate * w_s - omega_rate) / w_s
            }
            Phase::Dc { .. } => self.brake.slope(omega) * omega_rate,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn breakdown_moment_at_breakdown_slip() {
        let k = Kloss::default();
        let omega = k.synchronous_speed() * (1.0 - k.s_k);
        assert!((k.moment(omega) - k.synchronous_speed().signum() * k.m_k).abs() < 1e-12);
        assert!((k.moment(omega) + 60.0).abs() < 1e-12, "negative default: M(s_k) = M_k = −60");
    }

    #[test]
    fn no_zero_over_zero_at_synchronous_speed() {
        let k = Kloss::default();
        let m = k.moment(k.synchronous_speed());
        assert_eq!(m, 0.0);
        assert!(kloss_moment(0.0, 60.0, 0.25) == 0.0);
    }

    #[test]
    fn the_sense_mirrors_the_characteristic() {
        let neg = Kloss::default();
        let pos = Kloss { sense: Sense::Positive, ..neg };
        let phases = [
            Phase::Ac { ratio: 1.0, amplitude: 1.0, electrical_time: 0.0 },
            Phase::Ac { ratio: 0.3, amplitude: 0.3, electrical_time: 0.0 },
            Phase::Dc { u_dc: 40.0 },
            Phase::Off,
        ];
        for omega in [0.0, 10.0, 50.0, 90.0, 104.72, 130.0] {
            assert_eq!(pos.moment(omega), -neg.moment(-omega));
            for ph in phases {
                assert_eq!(pos.moment_in(ph, omega), -neg.moment_in(ph, -omega));
            }
        }
        // Starting from rest the moment drives omega in the drive's sense.
        assert!(neg.moment(0.0) < 0.0 && pos.moment(0.0) > 0.0);
    }

    #[test]
    fn v_f_shifts_the_curve_in_parallel() {
        let k = Kloss::default();
        let ratio = 0.4;
        let on = |r| Phase::Ac { ratio: r, amplitude: r, electrical_time: 0.0 };
        for slip_speed in [-5.0, 0.0, 3.0, 26.18, 60.0] {
            let full = k.moment_in(on(1.0), k.synchronous_speed() + slip_speed);
            let part = k.moment_in(on(ratio), ratio * k.synchronous_speed() + slip_speed);
            assert!((full - part).abs() < 1e-12, "slip speed {slip_speed}");
        }
    }

    #[test]
    fn braking_opposes_the_motion_and_off_is_free() {
        let k = Kloss::default();
        let dc = Phase::Dc { u_dc: 40.0 };
        assert!(k.moment_in(dc, -80.0) > 0.0 && k.moment_in(dc, 80.0) < 0.0);
        assert_eq!(k.moment_in(dc, 0.0), 0.0);
        assert_eq!(k.moment_in(Phase::Off, -80.0), 0.0);
    }

    #[test]
    fn the_moment_rate_is_the_chain_rule_of_the_curve() {
        let k = Kloss::default();
        let (omega_rate, ratio_rate, dt) = (-40.0, 0.25, 1e-6);
        let on = |r| Phase::Ac { ratio: r, amplitude: r, electrical_time: 0.0 };
        for (omega, ratio) in [(0.0, 1.0), (-60.0, 1.0), (-80.0, 0.6), (-103.0, 1.0), (-104.72, 1.0)] {
            let rate = k.moment_rate_in(on(ratio), ratio_rate, omega, omega_rate);
            let ahead = k.moment_in(on(ratio + ratio_rate * dt), omega + omega_rate * dt);
            let behind = k.moment_in(on(ratio - ratio_rate * dt), omega - omega_rate * dt);
            let central = (ahead - behind) / (2.0 * dt);
            assert!((rate - central).abs() < 1e-5 * central.abs().max(1.0), "omega {omega}: {rate} against {central}");
        }
        let dc = Phase::Dc { u_dc: 40.0 };
        let central = (k.moment_in(dc, -5.0 + 1e-6) - k.moment_in(dc, -5.0 - 1e-6)) / 2e-6;
        assert!((k.moment_rate_in(dc, 0.0, -5.0, 1.0) - central).abs() < 1e-5 * central.abs());
        assert_eq!(k.moment_rate_in(Phase::Off, 0.0, -5.0, 1.0), 0.0);
    }

    #[test]
    fn bad_values_name_the_parameter() {
        let e = Kloss { s_k: 0.0, ..Kloss::default() }.validate().unwrap_err();
        assert_eq!(e.name, "s_k");
    }
}
