//! The running measures of a simulation: sampled on a fixed grid of time from the
//! integrator's dense output, so that they do not depend on the communication step, and
//! readable at any instant. They are those of docs/model.md ("Scenarios and how results are
//! measured") over the last [`WINDOW`] before the last sample, and the maxima of the
//! deviations from the rest state since the start and since a given time. [`Running`] stages a
//! step's samples until the step is accepted, so that a failed step leaves them as they were.

use super::revolutions::Revolutions;
use crate::integrate::Dopri5;
use crate::state::*;

/// The sampling grid: every `SAMPLE` s from `t = 0` (242 samples a revolution at 104 rad/s).
pub const SAMPLE: f64 = 2.5e-4;
/// The window of the steady measures, in samples (2 s).
const WINDOW: u64 = 8000;
/// The window of the steady measures, s.
pub const WINDOW_TIME: f64 = WINDOW as f64 * SAMPLE;
/// Samples a step stages before the measures take them (64 ms); a longer step saves the
/// measures once and lets them take the staged samples whenever the stage is full.
const STAGED: usize = 256;
/// The speed and the feed's position are kept every `TRACK_EVERY` samples (2.5 ms) over the
/// window, and interpolated linearly in between.
const TRACK_EVERY: u64 = 10;
const TRACKED: usize = (WINDOW / TRACK_EVERY) as usize + 2;

/// What is sampled of the state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Point {
    x: f64,
    y: f64,
    alpha: f64,
    phi: f64,
    /// The mean displacement of the four layers along the riddle, m.
    feed: f64,
}

impl Point {
    fn of(y: &[f64]) -> Self {
        Point::from_values(|i| y[i])
    }

    /// The point from the values of the state's components, by index.
    fn from_values(v: impl Fn(usize) -> f64) -> Self {
        let feed = (0..LAYERS).map(|i| v(x_layer(i))).sum::<f64>() / LAYERS as f64;
        Point { x: v(X), y: v(Y), alpha: v(ALPHA), phi: v(PHI), feed }
    }

    fn deviation(&self, rest: &Point) -> [f64; 3] {
        [(self.x - rest.x).abs(), (self.y - rest.y).abs(), (self.alpha - rest.alpha).abs()]
    }
}

/// The measures as read at the last sample.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Measured {
    /// `A_x`, `A_y`: medians of the amplitudes per revolution over the window, m (0 before
    /// a revolution completes in it).
    pub a_x: f64,
    pub a_y: f64,
    /// The amplitudes of the last complete revolution, m.
    pub a_x_revolution: f64,
    pub a_y_revolution: f64,
    /// Mean vibrator speed over the window, rad/s.
    pub omega: f64,
    /// Mean transport velocity of the four layers over the window, positive down the slope, m/s.
    pub v_transport: f64,
    /// Maxima of `|x − x0|`, `|y − y0|` (m), `|alpha − alpha0|` (rad) since the start.
    pub max: [f64; 3],
    /// The same since `t_since`.
    pub max_since: [f64; 3],
}

#[derive(Clone, Copy, Debug)]
pub struct Measures {
    rest: Point,
    /// From when the second maxima count, s.
    t_since: f64,
    /// Index of the last sample (at `last * SAMPLE`).
    last: u64,
    now: Point,
    max: [f64; 3],
    max_since: [f64; 3],
    revolutions: Revolutions<2>,
    /// `[phi, feed]` of every `TRACK_EVERY`-th sample, a ring indexed by `sample / TRACK_EVERY`.
    track: [[f64; 2]; TRACKED],
}

impl Measures {
    /// Number of f64 values of the state ([`visit`](Self::visit)).
    pub const VALUES: usize = 2 * 5 + 2 + 6 + Revolutions::<2>::VALUES + 2 * TRACKED;

    /// Measures starting from the rest state `y` at `t = 0`.
    pub fn new(y: &[f64], t_since: f64) -> Self {
        let rest = Point::of(y);
        let mut m = Measures {
            rest,
            t_since,
            last: 0,
            now: rest,
            max: [0.0; 3],
            max_since: [0.0; 3],
            revolutions: Revolutions::default(),
            track: [[0.0; 2]; TRACKED],
        };
        m.take(0, rest);
        m
    }

    /// The time of the next sample, s.
    pub fn next_time(&self) -> f64 {
        (self.last + 1) as f64 * SAMPLE
    }

    /// Takes the state `y`, which is at [`next_time`](Self::next_time).
    pub fn push(&mut self, y: &[f64]) {
        self.take(self.last + 1, Point::of(y));
    }

    /// Takes the samples the accepted step of `integrator` covers, from its dense output over
    /// `[t, t + h]` up to `end`.
    pub fn observe<const NN: usize, const G: usize>(&mut self, integrator: &Dopri5<NN, G>, t: f64, h: f64, end: f64) {
        sample_step(integrator, t, h, end, self.last + 1, |k, p| self.take(k, p));
    }

    fn take(&mut self, k: u64, p: Point) {
        let t = k as f64 * SAMPLE;
        self.last = k;
        self.now = p;
        self.raise_maxima(t, &p);
        self.revolutions.push(t, p.phi, [p.x, p.y]);
        if k.is_multiple_of(TRACK_EVERY) {
            self.track[(k / TRACK_EVERY) as usize % TRACKED] = [p.phi, p.feed];
        }
    }

    /// Raises the maxima to the deviations of `p`, at `t`.
    fn raise_maxima(&mut self, t: f64, p: &Point) {
        let d = p.deviation(&self.rest);
        let since = t >= self.t_since - 1e-9 * SAMPLE;
        for i in 0..3 {
            self.max[i] = self.max[i].max(d[i]);
            if since {
                self.max_since[i] = self.max_since[i].max(d[i]);
            }
        }
    }

    /// Takes the state `y` at `t`, an instant between samples, into the maxima alone: a
    /// communication point, so that each maximum bounds what an importer reads there too.
    pub fn bound(&mut self, t: f64, y: &[f64]) {
        self.raise_maxima(t, &Point::of(y));
    }

    /// Moves `t_since` to a later time than every sample taken (false, and nothing changes,
    /// otherwise): the maxima since it start again from nothing, as they had with that value
    /// from the start.
    pub fn set_t_since(&mut self, t_since: f64) -> bool {
        if self.last as f64 * SAMPLE >= t_since - 1e-9 * SAMPLE {
            return false;
        }
        self.t_since = t_since;
        self.max_since = [0.0; 3];
        true
    }

    /// `[phi, feed]` at sample `k` (at most [`WINDOW`] before the last), interpolated.
    fn tracked(&self, k: u64) -> [f64; 2] {
        let (j, rem) = (k / TRACK_EVERY, k % TRACK_EVERY);
        let a = self.track[j as usize % TRACKED];
        if rem == 0 {
            return a;
        }
        let b = self.track[(j + 1) as usize % TRACKED];
        let w = rem as f64 / TRACK_EVERY as f64;
        [a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1])]
    }

    /// The measures at the last sample.
    pub fn read(&self) -> Measured {
        let k0 = self.last.saturating_sub(WINDOW);
        // Revolutions that start after the window's first sample, as a record of the window has them.
        let since = (k0 as f64 + 0.5) * SAMPLE;
        let amplitude = |k| self.revolutions.median(k, since).unwrap_or(0.0);
        let revolution = self.revolutions.last().unwrap_or([0.0; 2]);
        let [phi0, feed0] = self.tracked(k0);
        let span = (self.last - k0) as f64 * SAMPLE;
        let rate = |now: f64, then: f64| if span > 0.0 { (now - then) / span } else { 0.0 };
        Measured {
            a_x: amplitude(0),
            a_y: amplitude(1),
            a_x_revolution: revolution[0],
            a_y_revolution: revolution[1],
            omega: rate(self.now.phi, phi0),
            v_transport: rate(self.now.feed, feed0),
            max: self.max,
            max_since: self.max_since,
        }
    }

    /// Passes every value of the state, counters as f64, to `f`, which may change it (the
    /// snapshot's writing and reading); false if the values read describe no state.
    pub fn visit(&mut self, f: &mut dyn FnMut(&mut f64)) -> bool {
        let mut finite = true;
        let mut f = |v: &mut f64| {
            f(v);
            finite &= v.is_finite();
        };
        for p in [&mut self.rest, &mut self.now] {
            [&mut p.x, &mut p.y, &mut p.alpha, &mut p.phi, &mut p.feed].into_iter().for_each(&mut f);
        }
        let mut last = self.last as f64;
        f(&mut self.t_since);
        f(&mut last);
        self.max.iter_mut().chain(self.max_since.iter_mut()).for_each(&mut f);
        let revolutions = self.revolutions.visit(&mut f);
        self.track.iter_mut().flatten().for_each(&mut f);
        let valid = finite && revolutions && last >= 0.0 && last < 2f64.powi(53) && last.fract() == 0.0;
        if valid {
            self.last = last as u64;
        }
        valid
    }
}

/// Samples `k`, `k + 1`, … of the grid that an accepted step of `integrator` covers, from its
/// dense output over `[t, t + h]` up to `end`, each passed to `take`.
fn sample_step<const NN: usize, const G: usize>(
    integrator: &Dopri5<NN, G>,
    t: f64,
    h: f64,
    end: f64,
    mut k: u64,
    mut take: impl FnMut(u64, Point),
) {
    // A grid instant a rounding error past the step's end is the end.
    while k as f64 * SAMPLE <= end + 1e-9 * SAMPLE {
        let theta = ((k as f64 * SAMPLE - t) / h).clamp(0.0, (end - t) / h);
        take(k, Point::from_values(|i| integrator.dense_value(h, theta, i)));
        k += 1;
    }
}

/// The measures of a simulator, advanced a step at a time: the samples of the step in
/// progress are staged and taken when it is accepted ([`commit`](Self::commit)); a failed step
/// drops them ([`roll_back`](Self::roll_back)), so the measures are not copied at every step.
#[derive(Clone, Debug)]
pub struct Running {
    measures: Box<Measures>,
    staged: Box<[Point; STAGED]>,
    len: usize,
    /// The measures before the step, saved only when a long step filled the stage.
    saved: Box<Measures>,
    is_saved: bool,
}

impl Running {
    pub fn new(measures: Box<Measures>) -> Self {
        Running {
            saved: measures.clone(),
            measures,
            staged: Box::new([Point::default(); STAGED]),
            len: 0,
            is_saved: false,
        }
    }

    /// The measures as of the last accepted step.
    pub fn committed(&self) -> &Measures {
        &self.measures
    }

    /// The time of the next sample, s.
    pub fn next_time(&self) -> f64 {
        self.next() as f64 * SAMPLE
    }

    /// [`Measures::bound`] between steps (nothing staged).
    pub fn bound(&mut self, t: f64, y: &[f64]) {
        debug_assert_eq!(self.len, 0, "between steps");
        self.measures.bound(t, y);
    }

    /// [`Measures::set_t_since`] between steps (nothing staged).
    pub fn set_t_since(&mut self, t_since: f64) -> bool {
        debug_assert_eq!(self.len, 0, "between steps");
        self.measures.set_t_since(t_since)
    }

    fn next(&self) -> u64 {
        self.measures.last + 1 + self.len as u64
    }

    /// Stages the state `y`, which is at [`next_time`](Self::next_time).
    pub fn push(&mut self, y: &[f64]) {
        self.stage(Point::of(y));
    }

    /// Stages the samples an accepted step of `integrator` covers, as [`Measures::observe`].
    pub fn observe<const NN: usize, const G: usize>(&mut self, integrator: &Dopri5<NN, G>, t: f64, h: f64, end: f64) {
        sample_step(integrator, t, h, end, self.next(), |_, p| self.stage(p));
    }

    fn stage(&mut self, p: Point) {
        if self.len == STAGED {
            if !self.is_saved {
                self.saved.clone_from(&self.measures);
                self.is_saved = true;
            }
            self.take_staged();
        }
        self.staged[self.len] = p;
        self.len += 1;
    }

    fn take_staged(&mut self) {
        for p in &self.staged[..self.len] {
            self.measures.take(self.measures.last + 1, *p);
        }
        self.len = 0;
    }

    /// The step is accepted: the measures take its samples.
    pub fn commit(&mut self) {
        self.take_staged();
        self.is_saved = false;
    }

    /// The step failed: the measures are as they were before it.
    pub fn roll_back(&mut self) {
        self.len = 0;
        if self.is_saved {
            self.measures.clone_from(&self.saved);
            self.is_saved = false;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{amplitude_per_revolution, Sample};
    use super::*;

    /// A state vector with the body on a drifting ellipse and the feed moving down the slope.
    fn state(t: f64, omega: f64) -> [f64; N] {
        let mut y = [0.0; N];
        y[X] = 0.003 * (omega * t).cos() + 1e-3 * t;
        y[Y] = 0.002 * (omega * t).sin();
        y[ALPHA] = 1e-3 * (0.5 * t).sin();
        y[PHI] = omega * t;
        (0..LAYERS).for_each(|i| y[x_layer(i)] = 0.05 * t + 1e-3 * i as f64);
        y
    }

    fn run(seconds: f64, omega: f64) -> (Measures, Vec<Sample>) {
        let mut m = Measures::new(&state(0.0, omega), 1.0);
        let mut samples = Vec::new();
        while m.next_time() <= seconds + 1e-12 {
            let t = m.next_time();
            let y = state(t, omega);
            m.push(&y);
            samples.push(Sample { t, x: y[X], y: y[Y], phi: y[PHI], ..Default::default() });
        }
        (m, samples)
    }

    #[test]
    fn the_window_measures_are_those_of_the_last_two_seconds() {
        let omega = -104.0;
        let (m, samples) = run(5.0, omega);
        let r = m.read();
        let window: Vec<Sample> = samples.into_iter().filter(|s| s.t >= 3.0 - 1e-12).collect();
        assert_eq!(r.a_x, amplitude_per_revolution(&window, |s| s.x), "the batch measure of the window's samples");
        assert_eq!(r.a_y, amplitude_per_revolution(&window, |s| s.y));
        // The chord through the samples just past each revolution boundary: within 0.25 %.
        assert!((r.a_x - 0.003).abs() < 1e-5 && (r.a_y - 0.002).abs() < 1e-5, "{r:?}");
        assert!((r.omega - omega).abs() < 1e-9 && (r.v_transport - 0.05).abs() < 1e-12, "{r:?}");
        assert!((r.max[0] - 0.006).abs() < 1e-4, "x swings from its rest at one side to the other: {r:?}");
    }

    #[test]
    fn maxima_since_a_time_ignore_what_came_before() {
        let mut m = Measures::new(&[0.0; N], 1.0);
        let mut y = [0.0; N];
        for k in 1..=8000 {
            let t = k as f64 * SAMPLE;
            y[Y] = if t < 1.0 { 0.01 } else { -0.002 };
            m.push(&y);
        }
        let r = m.read();
        assert_eq!(r.max[1], 0.01);
        assert_eq!(r.max_since[1], 0.002);
    }

    /// Staged samples are taken at a commit as if pushed one by one; a rolled-back step, short
    /// or longer than the stage, leaves the measures as they were.
    #[test]
    fn a_failed_step_leaves_the_measures_as_they_were() {
        let omega = -104.0;
        let (direct, _) = run(1.3, omega);
        let mut running = Running::new(Box::new(Measures::new(&state(0.0, omega), 1.0)));
        let step = |running: &mut Running, samples: usize| {
            for _ in 0..samples {
                let y = state(running.next_time(), omega);
                running.push(&y);
            }
        };
        for (samples, accepted) in [(4000, true), (40, false), (40, true), (1000, false), (1160, true)] {
            let before = running.committed().read();
            step(&mut running, samples);
            if accepted {
                running.commit();
            } else {
                running.roll_back();
                assert_eq!(running.committed().read(), before, "a failed step of {samples} samples");
            }
        }
        assert_eq!(running.committed().read(), direct.read());
        assert_eq!(running.next_time(), direct.next_time());
    }

    #[test]
    fn the_state_round_trips_and_bad_counters_are_refused() {
        let (mut m, _) = run(1.3, 60.0);
        let mut values = Vec::new();
        assert!(m.visit(&mut |v| values.push(*v)));
        assert_eq!(values.len(), Measures::VALUES);
        let mut other = Measures::new(&[0.0; N], 0.0);
        let mut it = values.iter();
        assert!(other.visit(&mut |v| *v = *it.next().unwrap()));
        assert_eq!(other.read(), m.read());
        let mut bad = values.clone();
        bad[11] = -3.0; // the index of the last sample
        let mut it = bad.iter();
        assert!(!other.visit(&mut |v| *v = *it.next().unwrap()));
    }
}
