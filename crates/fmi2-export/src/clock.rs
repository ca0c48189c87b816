//! The time of an instance: `anchor + n·h` over a run of equal steps, so that a fixed step
//! never drifts, and a tolerant comparison with the importer's communication points.

use crate::bytes::{ReadError, Reader, Writer};

/// Communication points closer than this (relative to the time, at least 1 s) are the same:
/// importers compute their grid differently and disagree in the last bits.
const RELATIVE_TOLERANCE: f64 = 1e-10;

/// How far an importer's time may lie from `t` and still be the communication point `t`: the
/// layer's test of the current time, and a model's for its own instants (a switching time that
/// every importer must meet at the same communication point).
pub fn communication_tolerance(t: f64) -> f64 {
    RELATIVE_TOLERANCE * t.abs().max(1.0)
}

/// A tunable time set at or before the model's current time (within the communication
/// tolerance): what it would have changed has happened already.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error(
    "{name} = {value} s is not after the current time {now} s: a time of the run can be moved only \
     while it lies ahead (restore an FMU state from before it first); {name} is unchanged"
)]
pub struct NotAhead {
    pub name: &'static str,
    pub value: f64,
    pub now: f64,
}

/// `value` of the tunable time `name` if it lies after `now` by more than the communication
/// tolerance (a point within it is `now`, for the layer and for a model's instants).
pub fn ahead(name: &'static str, value: f64, now: f64) -> Result<f64, NotAhead> {
    if value > now + communication_tolerance(now) {
        Ok(value)
    } else {
        Err(NotAhead { name, value, now })
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clock {
    /// Where the current run of equal steps began.
    anchor: f64,
    /// The step of the current run.
    step: f64,
    /// Steps taken in the current run.
    steps: u64,
    /// The stop time declared in `fmi2SetupExperiment`, if any.
    stop: Option<f64>,
}

impl Default for Clock {
    fn default() -> Self {
        Clock::new(0.0, None)
    }
}

impl Clock {
    pub fn new(start: f64, stop: Option<f64>) -> Self {
        Clock { anchor: start, step: 0.0, steps: 0, stop }
    }

    pub fn now(&self) -> f64 {
        self.anchor + self.steps as f64 * self.step
    }

    pub fn stop(&self) -> Option<f64> {
        self.stop
    }

    /// Whether the importer's time `t` is the current time.
    pub fn is_now(&self, t: f64) -> bool {
        (t - self.now()).abs() <= communication_tolerance(self.now())
    }

    /// Whether `t` lies beyond the stop time (within the tolerance).
    pub fn is_past_stop(&self, t: f64) -> bool {
        self.stop.is_some_and(|stop| t > stop + communication_tolerance(stop))
    }

    /// The step of the current run, if `h` differs from it.
    pub fn changed_step(&self, h: f64) -> Option<f64> {
        (self.steps > 0 && h != self.step).then_some(self.step)
    }

    /// The clock after a step of `h`.
    pub fn after(&self, h: f64) -> Clock {
        if self.steps > 0 && h == self.step {
            Clock { steps: self.steps + 1, ..*self }
        } else {
            Clock { anchor: self.now(), step: h, steps: 1, stop: self.stop }
        }
    }

    pub fn write(&self, w: &mut Writer) {
        w.f64(self.anchor);
        w.f64(self.step);
        w.u64(self.steps);
        w.bool(self.stop.is_some());
        w.f64(self.stop.unwrap_or(0.0));
    }

    pub fn read(r: &mut Reader) -> Result<Clock, ReadError> {
        let anchor = r.f64()?;
        let step = r.f64()?;
        let steps = r.u64()?;
        let has_stop = r.bool()?;
        let stop = r.f64()?;
        let clock = Clock { anchor, step, steps, stop: has_stop.then_some(stop) };
        if clock.now().is_finite() && step >= 0.0 && stop.is_finite() {
            Ok(clock)
        } else {
            Err(r.invalid_before(8 * 3 + 1 + 8, "clock"))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_steps_do_not_drift() {
        let mut clock = Clock::new(0.0, None);
        let mut summed = 0.0;
        for _ in 0..100_000 {
            clock = clock.after(1e-3);
            summed += 1e-3;
        }
        assert_eq!(clock.now(), 100.0);
        assert!((summed - 100.0f64).abs() > 1e-12, "summing drifts: {summed}");
        assert!(clock.is_now(summed), "the importer's summed time is still accepted");
    }

    #[test]
    fn a_new_step_size_starts_a_new_run() {
        let clock = Clock::new(1.0, Some(2.0)).after(0.25).after(0.25).after(0.1);
        assert!((clock.now() - 1.6).abs() < 1e-15);
        assert_eq!(clock.changed_step(0.1), None);
        assert_eq!(clock.changed_step(0.2), Some(0.1));
        assert!(!clock.is_past_stop(2.0 + 1e-12));
        assert!(clock.is_past_stop(2.0 + 1e-6));
        assert!(!clock.is_now(1.6 + 1e-6));
    }

    #[test]
    fn round_trips_through_bytes() {
        let clock = Clock::new(0.5, Some(3.0)).after(1e-3).after(1e-3);
        let mut buf = Vec::new();
        clock.write(&mut Writer(&mut buf));
        let mut r = Reader::new(&buf);
        assert_eq!(Clock::read(&mut r), Ok(clock));
        r.finish().unwrap();
    }
}
