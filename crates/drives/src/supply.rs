//! Supply programs: when the stator sees the mains, a frequency ramp, a DC voltage or nothing.
//!
//! A program says only *what* is applied at time `t` ([`Phase`]); each drive model turns that
//! into its own input (the dq model into a stator voltage, the Kloss model into a characteristic).

use crate::{require_positive, ParamError, Sense};
use std::f64::consts::{PI, SQRT_2};

/// The three-phase mains feeding the dq model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mains {
    /// `U`: line-to-line voltage, V rms.
    pub u_line: f64,
    /// `f`: frequency, Hz.
    pub f: f64,
    /// Drive sense: the phase sequence, so the sign of the field's rotation.
    pub sense: Sense,
}

impl Default for Mains {
    /// The rated supply of the default machine, 380 V, 50 Hz, negative sense.
    fn default() -> Self {
        Mains { u_line: 380.0, f: 50.0, sense: Sense::Negative }
    }
}

impl Mains {
    /// Checks voltage and frequency.
    pub fn validate(&self) -> Result<(), ParamError> {
        require_positive(&[("U", self.u_line), ("f", self.f)])
    }

    /// `omega_e = 2·pi·f`: electrical angular frequency (magnitude), rad/s.
    pub fn omega_e(&self) -> f64 {
        2.0 * PI * self.f
    }

    /// `V̂ = √2·U/√3`: phase-voltage amplitude, the length of the αβ voltage vector, V.
    pub fn v_hat(&self) -> f64 {
        SQRT_2 * self.u_line / 3f64.sqrt()
    }
}

/// How the supply starts at `t_on`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Start {
    /// Full voltage and frequency at once.
    #[default]
    DirectOnLine,
    /// Frequency rising linearly from 0 to rated over `t_ramp`, voltage in proportion (V/f).
    Ramp {
        /// `t_ramp`: duration of the frequency ramp, s.
        t_ramp: f64,
        /// `boost`: voltage at zero frequency as a fraction of rated (compensates `R_s`), 1.
        boost: f64,
    },
}

/// DC-injection braking right after switch-off.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DcBraking {
    /// `U_dc`: DC voltage between one terminal and the other two joined, V.
    pub u_dc: f64,
    /// `t_dc`: how long the DC voltage is applied, s.
    pub duration: f64,
}

impl Default for DcBraking {
    /// 40 V (about twice rated current through the default machine's stator) for 10 s.
    fn default() -> Self {
        DcBraking { u_dc: 40.0, duration: 10.0 }
    }
}

/// A supply program: on at `t_on` with a start, off at `t_off`, optionally DC braking after.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Program {
    /// `t_on`: switch-on time, s.
    pub t_on: f64,
    /// `t_off`: switch-off time, s (`f64::INFINITY`: never).
    pub t_off: f64,
    /// The start at `t_on`.
    pub start: Start,
    /// DC braking from `t_off` on, if any.
    pub braking: Option<DcBraking>,
}

impl Default for Program {
    /// Direct-on-line at `t = 0`, never off.
    fn default() -> Self {
        Program { t_on: 0.0, t_off: f64::INFINITY, start: Start::DirectOnLine, braking: None }
    }
}

/// What the stator sees at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Phase {
    /// Disconnected: no current.
    Off,
    /// Alternating supply.
    Ac {
        /// `f/f_n`: frequency as a fraction of rated, 1.
        ratio: f64,
        /// Voltage amplitude as a fraction of rated, 1.
        amplitude: f64,
        /// `∫ f/f_n dt` since `t_on`: the supply angle divided by `omega_e`, s.
        electrical_time: f64,
    },
    /// DC voltage `U_dc` (V) between one terminal and the other two.
    Dc {
        /// `U_dc`, V.
        u_dc: f64,
    },
}

impl Program {
    /// Direct-on-line at `t_on`, off at `t_off`.
    pub fn direct_on_line(t_on: f64, t_off: f64) -> Self {
        Program { t_on, t_off, ..Self::default() }
    }

    /// Checks the times and the ramp.
    pub fn validate(&self) -> Result<(), ParamError> {
        let err = |name, value, reason: &'static str| Err(ParamError { name, value, reason: reason.into() });
        if !self.t_on.is_finite() {
            return err("t_on", self.t_on, "must be finite");
        }
        if self.t_off.is_nan() || self.t_off < self.t_on {
            let reason = format!("must not precede t_on = {}", self.t_on);
            return Err(ParamError { name: "t_off", value: self.t_off, reason: reason.into() });
        }
        if let Start::Ramp { t_ramp, boost } = self.start {
            require_positive(&[("t_ramp", t_ramp)])?;
            if !(0.0..1.0).contains(&boost) {
                return err("boost", boost, "must lie in [0, 1)");
            }
        }
        if let Some(b) = self.braking {
            require_positive(&[("U_dc", b.u_dc), ("t_dc", b.duration)])?;
        }
        Ok(())
    }

    /// Moves the switch-off to `t_off` (a tunable parameter: the caller has checked that it
    /// lies ahead of the drive's time, so nothing applied so far changes); on error, when the
    /// program would be invalid, nothing changes.
    pub fn set_t_off(&mut self, t_off: f64) -> Result<(), ParamError> {
        Program { t_off, ..*self }.validate()?;
        self.t_off = t_off;
        Ok(())
    }

    /// What is applied at `t`.
    pub fn phase(&self, t: f64) -> Phase {
        self.phase_in_segment(t, t)
    }

    /// What is applied at `t` under the regime (off, AC, DC) in force at `from`. A sub-stepper
    /// passes its segment's start as `from`, so that a stage at the segment's end, a switching
    /// instant, does not already see the next regime.
    pub fn phase_in_segment(&self, t: f64, from: f64) -> Phase {
        if from < self.t_on {
            return Phase::Off;
        }
        if from >= self.t_off {
            return match self.braking {
                Some(b) if from < self.t_off + b.duration => Phase::Dc { u_dc: b.u_dc },
                _ => Phase::Off,
            };
        }
        let tau = t - self.t_on;
        match self.start {
            Start::DirectOnLine => Phase::Ac { ratio: 1.0, amplitude: 1.0, electrical_time: tau },
            Start::Ramp { t_ramp, boost } => {
                let ratio = (tau / t_ramp).clamp(0.0, 1.0);
                // The angle integrates the frequency: a parabola on the ramp, then a line.
                let electrical_time = if tau < t_ramp { tau * tau / (2.0 * t_ramp) } else { tau - t_ramp / 2.0 };
                Phase::Ac { ratio, amplitude: boost + (1.0 - boost) * ratio, electrical_time }
            }
        }
    }

    /// Splits `[t, t + h]` into segments that end at switching instants, and each segment into
    /// equal sub-steps no longer than `max_step`; calls `step(t0, dt, segment_start)` for each.
    pub fn sub_steps(&self, t: f64, h: f64, max_step: f64, mut step: impl FnMut(f64, f64, f64)) {
        let t_end = t + h;
        let mut start = t;
        while start < t_end {
            let stop = self.next_switch(start).min(t_end);
            let n = ((stop - start) / max_step).ceil().max(1.0);
            let dt = (stop - start) / n;
            // Each sub-step's start from its index, so that rounding does not accumulate.
            for k in 0..n as u64 {
                step(start + k as f64 * dt, dt, start);
            }
            start = stop;
        }
    }

    /// The instants at which what the program applies changes: `t_on`, the end of the ramp,
    /// `t_off` and the end of braking (infinity where there is none).
    fn instants(&self) -> [f64; 4] {
        let ramp_end = match self.start {
            Start::Ramp { t_ramp, .. } => self.t_on + t_ramp,
            Start::DirectOnLine => f64::INFINITY,
        };
        let brake_end = self.braking.map_or(f64::INFINITY, |b| self.t_off + b.duration);
        [self.t_on, ramp_end, self.t_off, brake_end]
    }

    /// `t`, or the program's instant within `tolerance` of it. A co-simulation master's
    /// communication point is a sum of steps that misses an instant in the last bits, below it
    /// or above it; taken as the instant, the supply switches at the same communication point
    /// under every master.
    pub fn snap(&self, t: f64, tolerance: f64) -> f64 {
        self.instants().into_iter().find(|s| (t - s).abs() <= tolerance).unwrap_or(t)
    }

    /// The first switching instant after `t` (the input jumps there), or infinity.
    pub fn next_switch(&self, t: f64) -> f64 {
        let brake_end = self.braking.map_or(f64::INFINITY, |b| self.t_off + b.duration);
        [self.t_on, self.t_off, brake_end].into_iter().filter(|&s| s > t).fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_within_the_tolerance_of_an_instant_is_the_instant() {
        let ramp = Start::Ramp { t_ramp: 2.0, boost: 0.05 };
        let program = Program { t_on: 1.0, t_off: 15.0, start: ramp, braking: Some(DcBraking::default()) };
        for instant in [1.0, 3.0, 15.0, 25.0] {
            assert_eq!(program.snap(instant - 3e-12, 1e-9), instant);
            assert_eq!(program.snap(instant + 3e-12, 1e-9), instant);
            assert_eq!(program.snap(instant - 1e-6, 1e-9), instant - 1e-6);
        }
        // Snapped, the communication point below t_off already sees the supply off.
        assert_eq!(program.phase(program.snap(15.0 - 3e-12, 1e-9)), Phase::Dc { u_dc: 40.0 });
        assert!(matches!(program.phase(15.0 - 3e-12), Phase::Ac { .. }));
    }
}
