//! The event-locating integrator on problems whose events are known exactly: a mass on a line
//! under the screen's own laws (`laws::friction`, eq. 17 with its stick mode, and
//! `laws::contact`, the impact law of eq. 12–16 with its stuck mode: the same modes, switching
//! functions and transitions), through the same `Hybrid` trait.
//!
//! - The friction oscillator (block on a spring, level ground): each half swing is a harmonic
//!   oscillation about `±c`, `c = mu·N/k`, so the slip ends at `t_n = n·pi/omega`, the turning
//!   points step inward by `2c`, and the block sticks for good at the first turning point
//!   within `±c`. Sinusoids: the integrator's truncation error shows, and shrinks with its
//!   tolerance.
//! - A block thrown up an incline under a force growing at `q`: its slip ends at the root of a
//!   quadratic, it sticks, and slips down when the force reaches the friction cone (an event of
//!   a force bound, located with the right-hand side). Every phase is a polynomial of degree 3
//!   or less, which the 5th-order method and its 4th-order dense output reproduce exactly, so
//!   the events must be found within the location's bracket.
//! - A ball bouncing on the impact law: parabolas in flight, sinusoids in contact, the held
//!   instant at the deepest point, and rest.

use screen_model::integrate::{Dopri5, Failure, Hybrid};
use screen_model::laws::contact::EPS_GAP;
use screen_model::laws::{friction_force, Contact, Friction};
use std::cell::RefCell;
use std::f64::consts::PI;

/// The width in time to which an event is located (docs/model.md, "Location on the dense
/// output": a bracket of 1e-11 s), s.
const EVENT_WIDTH: f64 = 1e-11;
/// Switching hystereses as the screen's (docs/model.md, "Switching functions"): on the slip
/// velocity, m/s, and on the traction as a fraction of the weight.
const EPS_V: f64 = 1e-10;
const EPS_F_OF_WEIGHT: f64 = 1e-7;
/// Absolute error per unit of tolerance (`Hybrid::error_scale`): 1 mm on the position, 0.1 m/s
/// on the velocity, as the screen's positions and rates.
const SCALE: [f64; 2] = [1e-3, 0.1];
const G: f64 = 9.81;

/// A mass on a line, state `[position, velocity]`, under one of the screen's non-smooth laws:
/// the law's modes, their two switching functions and their transitions.
trait Law {
    type Mode: Copy + PartialEq + std::fmt::Debug + std::hash::Hash;
    /// The acceleration under `mode`, and its switching functions into `g`; a mode that holds
    /// the velocity (its force the constraint's) has none.
    fn eval(&self, t: f64, y: &[f64; 2], mode: Self::Mode, g: &mut [f64; 2]) -> f64;
    /// The switching functions of the state alone; `None` where forces bound the mode.
    fn of_state(&self, y: &[f64; 2], mode: Self::Mode) -> Option<(f64, f64)>;
    /// The mode after switching function 0 (`first`) or 1 reached zero.
    fn next(&self, mode: Self::Mode, first: bool) -> Self::Mode;
    /// Whether `mode` holds the velocity at zero (and forces bound it).
    fn holds(&self, mode: Self::Mode) -> bool;
}

/// A law as a hybrid system for the integrator, with a log of every mode change.
struct Toy<L: Law> {
    law: L,
    switches: RefCell<Vec<Switch<L::Mode>>>,
}

/// A mode change: instant, mode left, mode entered, state after the change.
#[derive(Clone, Copy, Debug)]
struct Switch<M> {
    t: f64,
    from: M,
    to: M,
    y: [f64; 2],
}

impl<L: Law> Toy<L> {
    fn new(law: L) -> Self {
        Toy { law, switches: RefCell::new(Vec::new()) }
    }

    /// Switches the first violated function's mode; a mode that begins to hold the velocity
    /// holds it at exactly zero (as `switching.rs::hold_friction` and `hold_contact` do).
    fn switch(&self, t: f64, y: &mut [f64; 2], mode: &mut L::Mode, g: &[f64; 2]) -> bool {
        let Some(first) = g.iter().position(|&v| v <= 0.0) else { return false };
        let from = *mode;
        *mode = self.law.next(from, first == 0);
        if self.law.holds(*mode) {
            y[1] = 0.0;
        }
        self.switches.borrow_mut().push(Switch { t, from, to: *mode, y: *y });
        true
    }
}

impl<L: Law> Hybrid<2, 2> for Toy<L> {
    type Modes = L::Mode;

    fn eval(&self, t: f64, y: &[f64; 2], mode: &L::Mode, dy: &mut [f64; 2], g: &mut [f64; 2]) {
        *dy = [y[1], self.law.eval(t, y, *mode, g)];
    }

    fn resolve(
        &self,
        t: f64,
        y: &mut [f64; 2],
        mode: &mut L::Mode,
        dy: &mut [f64; 2],
        g: &mut [f64; 2],
        known: Option<&[f64; 2]>,
    ) -> Result<u64, Failure> {
        if let Some(known) = known {
            self.switch(t, y, mode, known);
        }
        for round in 1..=8 {
            self.eval(t, y, mode, dy, g);
            if !self.switch(t, y, mode, g) {
                return Ok(round);
            }
        }
        Err(Failure::Inconsistent { t })
    }

    fn switching_of_state(&self, _: f64, y: &[f64; 2], mode: &L::Mode, g: &mut [f64; 2]) {
        if let Some((a, b)) = self.law.of_state(y, *mode) {
            *g = [a, b];
        }
    }

    fn bounded_by_force(&self, mode: &L::Mode, mask: &mut [bool; 2]) {
        *mask = [self.law.holds(*mode); 2];
    }

    fn error_scale(&self) -> &[f64; 2] {
        &SCALE
    }
}

/// What a run gives: the state at the end, the mode changes, and the start of every accepted
/// step.
struct Run<M> {
    y: [f64; 2],
    switches: Vec<Switch<M>>,
    steps: Vec<f64>,
}

impl<M> Run<M> {
    /// Accepted steps that began in `[from, to)`.
    fn steps_within(&self, from: f64, to: f64) -> usize {
        self.steps.iter().filter(|&&t| t >= from && t < to).count()
    }
}

/// Runs `law` from `y0` in `mode` to `t_end` at `tolerance`, in one call.
fn run<L: Law>(law: L, y0: [f64; 2], mode: L::Mode, t_end: f64, tolerance: f64, max_step: f64) -> Run<L::Mode> {
    let toy = Toy::new(law);
    let mut integrator = Dopri5::new(tolerance, max_step);
    let (mut t, mut y, mut mode) = (0.0, y0, mode);
    let mut steps = Vec::new();
    integrator.advance(&toy, &mut t, &mut y, &mut mode, t_end, &mut |_, start, _, _| steps.push(start)).unwrap();
    assert_eq!(t, t_end);
    Run { y, switches: toy.switches.take(), steps }
}

/// A block of mass `m` on ground inclined by `beta` (x down the slope), on a spring `k` to
/// `x = 0`, pushed down the slope by `q·t`; friction `mu` on the ground (at rest).
struct Block {
    m: f64,
    k: f64,
    beta: f64,
    mu: f64,
    q: f64,
}

impl Block {
    fn normal(&self) -> f64 {
        self.m * G * self.beta.cos()
    }

    /// Every force along the ground but friction, N.
    fn applied(&self, t: f64, x: f64) -> f64 {
        -self.k * x + self.m * G * self.beta.sin() + self.q * t
    }

    fn eps_f(&self) -> f64 {
        EPS_F_OF_WEIGHT * self.m * G
    }
}

impl Law for Block {
    type Mode = Friction;

    fn eval(&self, t: f64, y: &[f64; 2], mode: Friction, g: &mut [f64; 2]) -> f64 {
        let applied = self.applied(t, y[0]);
        match mode.branch() {
            Some(branch) => {
                let (a, b) = mode.switching_by_motion(y[1], EPS_V).unwrap();
                *g = [a, b];
                (applied + friction_force(self.mu, self.normal(), branch)) / self.m
            }
            None => {
                // Sticking: the ground's traction is whatever holds the block.
                let (a, b) = Friction::switching_by_force(-applied, self.normal(), self.mu, self.eps_f());
                *g = [a, b];
                0.0
            }
        }
    }

    fn of_state(&self, y: &[f64; 2], mode: Friction) -> Option<(f64, f64)> {
        mode.switching_by_motion(y[1], EPS_V)
    }

    fn next(&self, mode: Friction, first: bool) -> Friction {
        mode.next(first)
    }

    fn holds(&self, mode: Friction) -> bool {
        mode == Friction::Stick
    }
}

fn oscillator() -> Block {
    Block { m: 1.0, k: 100.0, beta: 0.0, mu: 0.3, q: 0.0 }
}

/// The friction oscillator's turning points `(t_n, x_n)` from `x_0` at rest: `x_(n+1) =
/// 2·c_n − x_n` with the centre `c_n = c·sgn(x_n)`, at `t_n = n·pi/omega`, while `|x_n| > c`.
fn turning_points(b: &Block, x0: f64) -> Vec<(f64, f64)> {
    let (c, omega) = (b.mu * b.normal() / b.k, (b.k / b.m).sqrt());
    let mut points = vec![(0.0, x0)];
    while let Some(&(t, x)) = points.last().filter(|(_, x)| x.abs() > c) {
        points.push((t + PI / omega, 2.0 * c * x.signum() - x));
    }
    points
}

/// The located events of the friction oscillator, at tolerances 1e-4, 1e-6 and 1e-8: the
/// block starts sticking at `x_0 = 7.3·c`, slips at once (the spring exceeds the cone),
/// sticks and slips back at each turning point within one instant (the consistency rounds),
/// and sticks for good at `−0.7·c` after four half swings, its velocity exactly zero and its
/// position unchanged to the end.
///
/// Error bounds from the integrator's stated control (docs/model.md, "Error control"): each
/// accepted step's local error is at most `tolerance·(1 mm, 0.1 m/s)`. The flow between
/// events is a rotation in `(x, v/omega)` and translates the centre, so local errors are
/// carried without growth; in either component they add up to at most
/// `n·tolerance·(S_x + S_v/omega)` in position and `omega` times that in velocity, `n` the
/// steps taken before the event. A slip
/// velocity off by `dv` ends the slip `dv/|a|` off, `|a| = omega²·|x_n − c_n|` the deceleration
/// there; the hysteresis moves the crossing by `EPS_V/|a|` and the location adds its bracket.
/// The errors must also fall with the tolerance: a 5th-order method with its local error held
/// at the tolerance has a global error that scales as `tolerance^(4/5)`, 40 times smaller per
/// factor 100; at least half that is required, as the runs place their steps differently
/// (measured: 88 to 179; `cargo test --release -p screen-model --test integrator_events --
/// --nocapture` prints the errors).
#[test]
fn friction_oscillator_sticks_at_its_closed_form_turning_points() {
    let probe = oscillator();
    let (c, omega) = (probe.mu * probe.normal() / probe.k, (probe.k / probe.m).sqrt());
    let points = turning_points(&probe, 7.3 * c);
    assert_eq!(points.len(), 5, "four half swings: {points:?}");
    let t_end = 2.0;
    let mut errors = Vec::new();
    for tolerance in [1e-4, 1e-6, 1e-8] {
        let swings = run(oscillator(), [points[0].1, 0.0], Friction::Stick, t_end, tolerance, 0.1);
        let switches = &swings.switches;
        // Stick → slip at the start, stick and slip back at three turning points, then stick.
        let (neg, stick, pos) = (Friction::SlipNegative, Friction::Stick, Friction::SlipPositive);
        let expected_modes = [
            (stick, neg),
            (neg, stick),
            (stick, pos),
            (pos, stick),
            (stick, neg),
            (neg, stick),
            (stick, pos),
            (pos, stick),
        ];
        let modes: Vec<_> = switches.iter().map(|s| (s.from, s.to)).collect();
        assert_eq!(modes, expected_modes, "tolerance {tolerance}");
        let sticks: Vec<&Switch<Friction>> = switches.iter().skip(1).filter(|s| s.to == Friction::Stick).collect();
        let (mut worst_t, mut worst_x) = (0.0f64, 0.0f64);
        for (n, (stick, &(t_n, x_n))) in sticks.iter().zip(&points[1..]).enumerate() {
            // The local errors of the steps up to the event.
            let bound_x = swings.steps_within(0.0, stick.t) as f64 * tolerance * (SCALE[0] + SCALE[1] / omega);
            let bound_v = omega * bound_x;
            let centre = c * points[n].1.signum();
            let deceleration = omega * omega * (points[n].1 - centre).abs();
            let window = (bound_v + EPS_V) / deceleration + EVENT_WIDTH;
            println!(
                "tolerance {tolerance:e}: stick {} at {:.12} s (exact {t_n:.12}, off {:+.2e}, bound {window:.1e}), x {:.9e} m (exact {x_n:.9e}, off {:+.2e}, bound {bound_x:.1e})",
                n + 1,
                stick.t,
                stick.t - t_n,
                stick.y[0],
                stick.y[0] - x_n
            );
            assert!((stick.t - t_n).abs() <= window, "tolerance {tolerance}, stick {n}: {} s vs {t_n} s", stick.t);
            assert!(
                (stick.y[0] - x_n).abs() <= bound_x,
                "tolerance {tolerance}, stick {n}: {} m vs {x_n} m",
                stick.y[0]
            );
            assert_eq!(stick.y[1], 0.0, "a sticking block holds its slip at zero");
            worst_t = worst_t.max((stick.t - t_n).abs());
            worst_x = worst_x.max((stick.y[0] - x_n).abs());
        }
        // Stuck for good: the state of the last stick, unchanged to the end.
        assert_eq!(swings.y, sticks[sticks.len() - 1].y, "tolerance {tolerance}: the stuck block moved");
        errors.push((worst_t, worst_x));
    }
    assert_errors_converge(&errors);
}

/// The (time, position) errors of runs at tolerances a factor 100 apart fall, from each run to
/// the next, by at least half of `100^(4/5)`.
fn assert_errors_converge(errors: &[(f64, f64)]) {
    for pair in errors.windows(2) {
        let (coarse, fine) = (pair[0], pair[1]);
        println!(
            "per factor 100 in tolerance: time error / {:.1}, position error / {:.1}",
            coarse.0 / fine.0,
            coarse.1 / fine.1
        );
        let ratio = 0.5 * 100f64.powf(0.8);
        assert!(coarse.0 >= ratio * fine.0 && coarse.1 >= ratio * fine.1, "errors {errors:?} do not converge");
    }
}

/// A block thrown up a 15° incline (`v_0` = −0.5 m/s, friction `mu` = 0.4) under a force
/// growing at `q` = 2 N/s down the slope. Its slip decelerates at `a_1 + q·t/m`,
/// `a_1 = g·(sin beta + mu·cos beta)`, and its switching function `EPS_V − v` reaches zero at
/// the root of `q/(2m)·t² + a_1·t + v_0 − EPS_V`; it sticks (the cone holds: `tan beta < mu`)
/// until the traction the stick needs, `−(m·g·sin beta + q·t)`, leaves the cone by `eps_F`, at
/// `(mu·N − m·g·sin beta + eps_F)/q`; then it slips down with `m·a = q·(t − t_b)`, `t_b` where
/// the cone is reached. Every phase is a polynomial of degree 3 at most: the method and its
/// dense output are exact on it, so each event is found within the location's bracket after
/// the exact crossing, and every state equals the closed form to rounding (64 ulps per
/// accepted step of the position's magnitude).
#[test]
fn block_on_an_incline_sticks_and_breaks_away_at_its_closed_form_instants() {
    let block = Block { m: 2.0, k: 0.0, beta: 15f64.to_radians(), mu: 0.4, q: 2.0 };
    let (m, q, v0, t_end) = (block.m, block.q, -0.5, 2.0);
    let (sb, cb) = block.beta.sin_cos();
    let a1 = G * (sb + block.mu * cb);
    let t_stick = 2.0 * (EPS_V - v0) / (a1 + (a1 * a1 + 2.0 * q / m * (EPS_V - v0)).sqrt());
    let (normal, eps_f) = (block.normal(), block.eps_f());
    let t_cone = (block.mu * normal - m * G * sb) / q;
    let t_break = t_cone + eps_f / q;
    let Run { y, switches, steps } = run(block, [0.0, v0], Friction::SlipNegative, t_end, 1e-6, 0.1);
    let steps = steps.len();
    let rounding = 64.0 * steps as f64 * f64::EPSILON * 0.1;
    let modes: Vec<_> = switches.iter().map(|s| (s.from, s.to)).collect();
    assert_eq!(modes, [(Friction::SlipNegative, Friction::Stick), (Friction::Stick, Friction::SlipPositive)]);
    let (stick, slip) = (switches[0], switches[1]);
    for (what, located, exact) in [("stick", stick.t, t_stick), ("break-away", slip.t, t_break)] {
        println!("{what} at {located:.15} s, exact crossing {exact:.15} s, {:+.2e} s after it", located - exact);
        assert!(
            (-rounding..=EVENT_WIDTH + rounding).contains(&(located - exact)),
            "{what}: located at {located} s, the crossing is at {exact} s"
        );
    }
    // The stuck position is the cubic at the located instant; sticking holds it.
    let t1 = stick.t;
    let x1 = v0 * t1 + 0.5 * a1 * t1 * t1 + q * t1.powi(3) / (6.0 * m);
    assert!((stick.y[0] - x1).abs() <= rounding, "stuck at {} m, closed form {x1} m", stick.y[0]);
    assert_eq!(stick.y[1], 0.0);
    assert_eq!(slip.y, stick.y, "a sticking block stays where it stuck");
    // Slipping from the located break-away: v = q/(2m)·((t − t_b)² − (t_e − t_b)²).
    let (d0, d) = (slip.t - t_cone, t_end - t_cone);
    let v_end = q / (2.0 * m) * (d * d - d0 * d0);
    let x_end = x1 + q / (6.0 * m) * (d.powi(3) - d0.powi(3)) - q / (2.0 * m) * d0 * d0 * (t_end - slip.t);
    println!("end: x {:.15e} m (closed form {x_end:.15e}), v {:.15e} m/s ({v_end:.15e}); {steps} steps", y[0], y[1]);
    assert!((y[0] - x_end).abs() <= rounding, "x at the end {} m vs {x_end} m", y[0]);
    assert!((y[1] - v_end).abs() <= rounding, "v at the end {} m/s vs {v_end} m/s", y[1]);
}

/// A ball of mass `m` dropped on a contact of stiffness `kc` with restitution `R` (the impact
/// law of eq. 12–16 and its modes: free, compressing at `kc·d`, stuck, restoring at
/// `R²·kc·d`), `d = −z` its penetration, gravity down.
#[derive(Clone, Copy)]
struct Ball {
    m: f64,
    kc: f64,
    r: f64,
}

impl Ball {
    fn eps_f(&self) -> f64 {
        EPS_F_OF_WEIGHT * self.m * G
    }

    /// The next crossing of a switching function of `mode` after `(d0, ḋ0)`, its time after
    /// them: free fall `d̈ = g` to the gap's `d = EPS_GAP`; on a spring `k` (`kc`
    /// compressing, `R²·kc` restoring), `d = d_e + A·cos(wτ) + B·sin(wτ)`, `d_e = m·g/k`,
    /// compressing until `ḋ = −EPS_V`, restoring (from rest) until `d = −EPS_GAP` or, if the
    /// ball cannot leave, `ḋ = EPS_V`.
    fn crossing(&self, mode: Contact, d0: f64, dd0: f64) -> f64 {
        let spring = |k: f64| {
            let w = (k / self.m).sqrt();
            (w, d0 - self.m * G / k, dd0 / w)
        };
        match mode {
            Contact::Free => (-dd0 + (dd0 * dd0 - 2.0 * G * (d0 - EPS_GAP)).sqrt()) / G,
            Contact::Compressing => {
                let (w, a, b) = spring(self.kc);
                // ḋ = w·hypot(A, B)·cos(wτ + atan2(A, B)).
                ((-EPS_V / (w * a.hypot(b))).acos() - a.atan2(b)) / w
            }
            Contact::Restoring => {
                assert_eq!(dd0, 0.0, "restoring starts from a held contact");
                let (w, a, _) = spring(self.r * self.r * self.kc);
                let open = (-EPS_GAP - (d0 - a)) / a;
                if open >= -1.0 {
                    open.acos() / w
                } else {
                    (PI + (EPS_V / (w * a)).asin()) / w
                }
            }
            Contact::Stuck => f64::INFINITY,
        }
    }
}

impl Law for Ball {
    type Mode = Contact;

    fn eval(&self, _: f64, y: &[f64; 2], mode: Contact, g: &mut [f64; 2]) -> f64 {
        let d = -y[0];
        match mode.force(d, self.kc, self.r) {
            Some(force) => {
                let (a, b) = mode.switching_by_motion(d, -y[1], false, EPS_V).unwrap();
                *g = [a, b];
                force / self.m - G
            }
            None => {
                // Stuck: the contact carries the ball's weight.
                let (a, b) = Contact::switching_by_force(self.m * G, self.kc * d, self.r, self.eps_f());
                *g = [a, b];
                0.0
            }
        }
    }

    fn of_state(&self, y: &[f64; 2], mode: Contact) -> Option<(f64, f64)> {
        mode.switching_by_motion(-y[0], -y[1], false, EPS_V)
    }

    fn next(&self, mode: Contact, first: bool) -> Contact {
        mode.next(first, false)
    }

    fn holds(&self, mode: Contact) -> bool {
        mode == Contact::Stuck
    }
}

/// A 1-kg ball dropped from 5 cm on a contact of 1e4 N/m with `R` = 0.5: it compresses, is
/// held at its deepest point for an instant (the law's force jumps there from `kc·d` to
/// `R²·kc·d`, which no longer carries the weight: it restores at once), leaves, falls again,
/// compresses, and, too slow to leave, comes back to rest at the turn of its restoring swing
/// and stays. Each phase from the state its event left, against the closed form of that
/// phase (`Ball::crossing`): a free flight is a parabola, found within the location's bracket;
/// a contact is a sinusoid at `w` = 100 or 50 rad/s, found within the integrator's error over
/// the phase's steps, `n·tolerance·(S_x + S_v/w)` in position and `w` times that in velocity
/// (as for the friction oscillator), over the rate of the crossing function there.
#[test]
fn ball_bounces_and_comes_to_rest_at_the_closed_form_instants() {
    let ball = Ball { m: 1.0, kc: 1e4, r: 0.5 };
    let tolerance = 1e-6;
    let bounces = run(ball, [0.05, 0.0], Contact::Free, 0.5, tolerance, 0.01);
    let (free, compressing, stuck, restoring) =
        (Contact::Free, Contact::Compressing, Contact::Stuck, Contact::Restoring);
    let modes: Vec<_> = bounces.switches.iter().map(|s| (s.from, s.to)).collect();
    let bounce = [(free, compressing), (compressing, stuck), (stuck, restoring)];
    let expected: Vec<_> =
        bounce.iter().chain(&[(restoring, free)]).chain(&bounce).chain(&[(restoring, stuck)]).copied().collect();
    assert_eq!(modes, expected);
    // Each phase from the state its event left; the held instant switches at once.
    let mut start = (0.0, [0.05, 0.0], free);
    for s in &bounces.switches {
        let (t0, y0, mode) = start;
        if mode == stuck {
            assert_eq!(s.t, t0, "held for an instant: R²·kc·d exceeds the weight");
            assert!(ball.r * ball.r * ball.kc * -y0[0] > ball.m * G);
        } else {
            let tau = ball.crossing(mode, -y0[0], -y0[1]);
            let w = match mode {
                Contact::Free => 0.0,
                Contact::Compressing => (ball.kc / ball.m).sqrt(),
                _ => ball.r * (ball.kc / ball.m).sqrt(),
            };
            let n = bounces.steps_within(t0, s.t) as f64;
            // Free flight is exact; on a spring the integrator's bound in position, and `w`
            // times it in velocity, over the rate of the crossing function: the velocity where
            // a gap closes or opens, the acceleration `g − w²·d` where the velocity turns.
            let position = if mode == free { 0.0 } else { n * tolerance * (SCALE[0] + SCALE[1] / w) };
            let (error, rate) = match (mode, s.to) {
                (Contact::Free, _) | (Contact::Restoring, Contact::Free) => (position, s.y[1].abs()),
                _ => (w * position, (G + w * w * s.y[0]).abs()),
            };
            let bound = error / rate + EVENT_WIDTH + 64.0 * f64::EPSILON * s.t;
            println!(
                "{mode:?} from {t0:.9} s: ends at {:.12} s, closed form {:.12} s (off {:+.2e}, bound {bound:.1e}), {n} steps",
                s.t,
                t0 + tau,
                s.t - t0 - tau
            );
            assert!(
                (s.t - t0 - tau).abs() <= bound,
                "{mode:?} from {t0} s: ends at {} s, closed form {} s",
                s.t,
                t0 + tau
            );
        }
        start = (s.t, s.y, s.to);
    }
    // At rest for good on the contact: the held position to the end, within the restoring
    // branch's bounds (R²·kc·d below the weight, kc·d above it).
    let last = bounces.switches[bounces.switches.len() - 1];
    assert_eq!(bounces.y, last.y);
    let d = -last.y[0];
    assert!(ball.r * ball.r * ball.kc * d < ball.m * G && ball.kc * d > ball.m * G, "rests at d = {d} m");
}
