//! The peaks of the drive since the start: sampled on a fixed grid of time inside every step
//! (the step is cut there), so that they do not depend on the communication step.

use crate::drive::Drive;
use crate::Outputs;

/// The sampling grid: every `SAMPLE` s from `t = 0` (80 samples a period of the 50 Hz supply).
pub const SAMPLE: f64 = 2.5e-4;

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Peaks {
    /// Largest `|M|` sampled, N·m.
    pub m: f64,
    /// Largest `I_s` sampled, A rms.
    pub i_s: f64,
    /// Index of the next grid instant.
    pub next: u64,
}

impl Peaks {
    fn take(&mut self, o: &Outputs) {
        self.m = self.m.max(o.m.abs());
        self.i_s = self.i_s.max(o.i_s);
    }

    /// The peaks with the outputs `o` of the present instant: what an importer reads at a
    /// communication point, where the moment follows the speed just set.
    pub fn with(&self, o: &Outputs) -> Peaks {
        let mut peaks = *self;
        peaks.take(o);
        peaks
    }

    /// Advances `drive` from `t` by `h` while the speed goes linearly from `omega_start` to
    /// `omega_end`, in pieces that end at the grid's instants, and samples it there and at the
    /// step's two ends (the communication points, which the grid misses at a step that is not
    /// a multiple of its interval).
    pub fn advance(&mut self, drive: &mut Drive, t: f64, h: f64, omega_start: f64, omega_end: f64) {
        self.take(&drive.outputs(t, omega_start));
        let end = t + h;
        let omega_at = |tau: f64| omega_start + (omega_end - omega_start) * ((tau - t) / h);
        let mut from = t;
        // A grid instant a rounding error past the step's end is the end.
        while self.next as f64 * SAMPLE <= end + 1e-9 * SAMPLE {
            let to = (self.next as f64 * SAMPLE).clamp(from, end);
            if to > from {
                drive.advance(from, to - from, omega_at(from), omega_at(to));
                from = to;
            }
            self.take(&drive.outputs(to, omega_at(to)));
            self.next += 1;
        }
        if end > from {
            drive.advance(from, end - from, omega_at(from), omega_end);
            self.take(&drive.outputs(end, omega_end));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::DriveParams;

    /// A direct-on-line start with the speed running up linearly, rad/s.
    fn omega(t: f64) -> f64 {
        -300.0 * t
    }

    fn peaks_at_step(h: f64) -> Peaks {
        let mut drive = Drive::new(&DriveParams::default()).unwrap();
        let mut peaks = Peaks::default();
        for k in 0..(0.3 / h).round() as usize {
            let t = k as f64 * h;
            peaks.advance(&mut drive, t, h, omega(t), omega(t + h));
        }
        peaks
    }

    #[test]
    fn peaks_do_not_depend_on_the_communication_step() {
        // The reference: the drive stepped every 0.5 ms and sampled at each step.
        let (mut drive, h) = (Drive::new(&DriveParams::default()).unwrap(), 5e-4f64);
        let mut reference = Peaks::default();
        for k in 0..(0.3 / h).round() as usize {
            let t = k as f64 * h;
            drive.advance(t, h, omega(t), omega(t + h));
            reference.take(&drive.outputs(t + h, omega(t + h)));
        }
        assert!(reference.m > 50.0 && reference.i_s > 20.0, "the start-up transient: {reference:?}");
        for h in [1e-3, 5e-3, 1e-2] {
            let p = peaks_at_step(h);
            assert!((p.m / reference.m - 1.0).abs() < 5e-3, "h = {h}: M {} against {}", p.m, reference.m);
            assert!((p.i_s / reference.i_s - 1.0).abs() < 5e-3, "h = {h}: I_s {} against {}", p.i_s, reference.i_s);
        }
    }
}
