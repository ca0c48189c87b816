//! How results are measured (MODEL.md, "Scenarios and how results are measured").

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
/// the median over the revolutions.
pub fn amplitude_per_revolution(samples: &[Sample], v: impl Fn(&Sample) -> f64) -> f64 {
    let turn = std::f64::consts::TAU;
    let mut amplitudes = Vec::new();
    let mut start = 0;
    let revolution = |s: &Sample| (s.phi / turn).floor();
    for k in 1..samples.len() {
        if revolution(&samples[k]) == revolution(&samples[k - 1]) {
            continue;
        }
        if start > 0 {
            let rev = &samples[start..=k];
            let (a, b) = (&rev[0], &rev[rev.len() - 1]);
            let slope = (v(b) - v(a)) / (b.t - a.t);
            let detrended = rev.iter().map(|s| v(s) - v(a) - slope * (s.t - a.t));
            let (lo, hi) = detrended.fold((f64::MAX, f64::MIN), |(lo, hi), d| (lo.min(d), hi.max(d)));
            amplitudes.push(0.5 * (hi - lo));
        }
        start = k;
    }
    median(&mut amplitudes)
}

pub fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// `k_p = A_y·omega²/(g·cos(beta))`: the coefficient of throw.
pub fn throw_coefficient(a_y: f64, omega: f64, g: f64, beta: f64) -> f64 {
    a_y * omega * omega / (g * beta.cos())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn amplitude_of_a_drifting_sine_is_its_amplitude() {
        let omega = -100.0;
        let samples: Vec<Sample> = (0..20_000)
            .map(|k| {
                let t = k as f64 * 1e-4;
                Sample { t, x: 0.003 * (omega * t).sin() + 0.01 * t, phi: omega * t, ..Default::default() }
            })
            .collect();
        let a = amplitude_per_revolution(&samples, |s| s.x);
        assert!((a - 0.003).abs() < 2e-5, "{a}");
    }
}
