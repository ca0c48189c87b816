//! Amplitudes per vibrator revolution (docs/model.md, "Measurements"),
//! computed as the samples arrive: the one implementation behind the batch measure and the
//! running measures of the simulator.

use std::f64::consts::TAU;

/// Samples kept of one revolution; a longer revolution keeps every second one, then every
/// fourth, and so on (at the simulator's 0.25-ms grid: decimated below 78 rad/s).
pub const REVOLUTION_SAMPLES: usize = 320;
/// Completed revolutions kept (2 s of revolutions up to 200 rad/s).
pub const REVOLUTIONS: usize = 64;

/// The revolutions of `K` signals: for each complete revolution, half the peak-to-peak of each
/// signal after subtracting the straight line through its values at the revolution's start
/// and end (the slow drift). A revolution starts at the first sample whose `floor(phi/2π)`
/// differs from the previous sample's, and ends at the next such sample, which it includes.
#[derive(Clone, Copy, Debug)]
pub struct Revolutions<const K: usize> {
    /// `floor(phi/2π)` of the last sample; NaN before the first.
    turn: f64,
    /// Samples of the revolution in progress (every `stride`-th); none before its first start.
    t: [f64; REVOLUTION_SAMPLES],
    v: [[f64; K]; REVOLUTION_SAMPLES],
    len: usize,
    stride: u64,
    /// Samples of the revolution in progress seen so far.
    seen: u64,
    /// Completed revolutions, a ring: the start time and the amplitude of each signal.
    start: [f64; REVOLUTIONS],
    amplitude: [[f64; K]; REVOLUTIONS],
    /// Index of the oldest and number of completed revolutions kept.
    head: usize,
    count: usize,
}

impl<const K: usize> Default for Revolutions<K> {
    fn default() -> Self {
        Revolutions {
            turn: f64::NAN,
            t: [0.0; REVOLUTION_SAMPLES],
            v: [[0.0; K]; REVOLUTION_SAMPLES],
            len: 0,
            stride: 1,
            seen: 0,
            start: [0.0; REVOLUTIONS],
            amplitude: [[0.0; K]; REVOLUTIONS],
            head: 0,
            count: 0,
        }
    }
}

impl<const K: usize> Revolutions<K> {
    /// Number of f64 values [`visit`](Self::visit) passes.
    pub const VALUES: usize = 6 + REVOLUTION_SAMPLES * (1 + K) + REVOLUTIONS * (1 + K);

    /// Takes the sample `v` at time `t` and vibrator angle `phi`.
    pub fn push(&mut self, t: f64, phi: f64, v: [f64; K]) {
        let turn = (phi / TAU).floor();
        let boundary = !self.turn.is_nan() && turn != self.turn;
        self.turn = turn;
        if boundary {
            if self.len > 0 {
                self.close(t, &v);
            }
            (self.len, self.stride, self.seen) = (0, 1, 0);
        }
        if self.len == 0 && !boundary {
            return;
        }
        if self.seen.is_multiple_of(self.stride) {
            // After decimation this sample's index is still a multiple of the stride.
            if self.len == REVOLUTION_SAMPLES {
                self.decimate();
            }
            self.t[self.len] = t;
            self.v[self.len] = v;
            self.len += 1;
        }
        self.seen += 1;
    }

    /// Keeps every second sample of the revolution in progress.
    fn decimate(&mut self) {
        for i in 0..REVOLUTION_SAMPLES / 2 {
            self.t[i] = self.t[2 * i];
            self.v[i] = self.v[2 * i];
        }
        self.len = REVOLUTION_SAMPLES / 2;
        self.stride *= 2;
    }

    /// Ends the revolution in progress at the sample `(t_end, v_end)`.
    fn close(&mut self, t_end: f64, v_end: &[f64; K]) {
        let (t0, v0) = (self.t[0], self.v[0]);
        let mut amplitude = [0.0; K];
        for (k, a) in amplitude.iter_mut().enumerate() {
            let slope = (v_end[k] - v0[k]) / (t_end - t0);
            let (mut lo, mut hi) = (0.0f64, 0.0f64);
            for i in 0..self.len {
                let d = self.v[i][k] - v0[k] - slope * (self.t[i] - t0);
                (lo, hi) = (lo.min(d), hi.max(d));
            }
            *a = 0.5 * (hi - lo);
        }
        let slot = if self.count == REVOLUTIONS {
            let oldest = self.head;
            self.head = (self.head + 1) % REVOLUTIONS;
            oldest
        } else {
            self.count += 1;
            (self.head + self.count - 1) % REVOLUTIONS
        };
        self.start[slot] = t0;
        self.amplitude[slot] = amplitude;
    }

    /// The median of signal `k`'s amplitudes over the kept revolutions that started after
    /// `since`; `None` if there are none.
    pub fn median(&self, k: usize, since: f64) -> Option<f64> {
        let mut values = [0.0; REVOLUTIONS];
        let mut n = 0;
        for j in 0..self.count {
            let slot = (self.head + j) % REVOLUTIONS;
            if self.start[slot] > since {
                values[n] = self.amplitude[slot][k];
                n += 1;
            }
        }
        (n > 0).then(|| median(&mut values[..n]))
    }

    /// The amplitudes of the last complete revolution.
    pub fn last(&self) -> Option<[f64; K]> {
        (self.count > 0).then(|| self.amplitude[(self.head + self.count - 1) % REVOLUTIONS])
    }

    /// Passes every value of the state, counters as f64, to `f`, which may change it (the
    /// snapshot's writing and reading); false if the values read describe no state.
    pub fn visit(&mut self, f: &mut dyn FnMut(&mut f64)) -> bool {
        f(&mut self.turn);
        let mut counters =
            [self.len, self.stride as usize, self.seen as usize, self.head, self.count].map(|c| c as f64);
        counters.iter_mut().for_each(&mut *f);
        self.t.iter_mut().for_each(&mut *f);
        self.v.iter_mut().flatten().for_each(&mut *f);
        self.start.iter_mut().for_each(&mut *f);
        self.amplitude.iter_mut().flatten().for_each(&mut *f);
        let [len, stride, seen, head, count] = counters;
        let fits = |c: f64, max: usize| c >= 0.0 && c <= max as f64 && c.fract() == 0.0;
        let valid = fits(len, REVOLUTION_SAMPLES)
            && fits(stride, u32::MAX as usize)
            && stride >= 1.0
            && fits(seen, u32::MAX as usize)
            && fits(head, REVOLUTIONS - 1)
            && fits(count, REVOLUTIONS);
        if valid {
            (self.len, self.stride, self.seen) = (len as usize, stride as u64, seen as u64);
            (self.head, self.count) = (head as usize, count as usize);
        }
        valid
    }
}

/// The median of `v` (reordered); NaN if empty.
pub fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_unstable_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}
