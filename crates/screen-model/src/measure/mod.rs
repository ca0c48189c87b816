//! How results are measured (docs/model.md, "Measurements"): the
//! amplitudes per revolution ([`revolutions`]), fed sample by sample both by the batch
//! measure below and by the simulator's running measures ([`running`]).

pub mod revolutions;
pub mod running;

pub use revolutions::median;
use revolutions::Revolutions;

/// One sample of a record.
#[derive(Clone, Copy, Debug, Default)]
pub struct Sample {
    pub t: f64,
    pub x: f64,
    pub y: f64,
    pub alpha: f64,
    pub phi: f64,
    pub omega: f64,
}

/// Half the peak-to-peak of `v` over each complete vibrator revolution, after subtracting
/// the straight line through its values at the revolution's start and end (the slow drift);
/// the median over the revolutions (at most the last [`revolutions::REVOLUTIONS`]).
pub fn amplitude_per_revolution(samples: &[Sample], v: impl Fn(&Sample) -> f64) -> f64 {
    let mut revolutions = Box::<Revolutions<1>>::default();
    samples.iter().for_each(|s| revolutions.push(s.t, s.phi, [v(s)]));
    revolutions.median(0, f64::NEG_INFINITY).unwrap_or(f64::NAN)
}

/// `k_p = A_y·omega²/(g·cos(beta))`: the coefficient of throw.
pub fn throw_coefficient(a_y: f64, omega: f64, g: f64, beta: f64) -> f64 {
    a_y * omega * omega / (g * beta.cos())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn drifting_sine(n: usize, dt: f64, omega: f64) -> Vec<Sample> {
        (0..n)
            .map(|k| {
                let t = k as f64 * dt;
                Sample { t, x: 0.003 * (omega * t).sin() + 0.01 * t, phi: omega * t, ..Default::default() }
            })
            .collect()
    }

    #[test]
    fn amplitude_of_a_drifting_sine_is_its_amplitude() {
        let a = amplitude_per_revolution(&drifting_sine(20_000, 1e-4, -100.0), |s| s.x);
        assert!((a - 0.003).abs() < 2e-5, "{a}");
    }

    #[test]
    fn a_slow_revolution_is_decimated_not_lost() {
        // 20 rad/s at 0.1 ms: 3142 samples a revolution, ten times what is kept.
        let a = amplitude_per_revolution(&drifting_sine(30_000, 1e-4, 20.0), |s| s.x);
        assert!((a - 0.003).abs() < 3e-5, "{a}");
    }

    #[test]
    fn no_complete_revolution_has_no_amplitude() {
        assert!(amplitude_per_revolution(&drifting_sine(100, 1e-4, 100.0), |s| s.x).is_nan());
    }
}
