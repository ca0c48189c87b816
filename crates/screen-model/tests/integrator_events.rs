//! The event-locating integrator on a problem whose events are known exactly: a block on the
//! ground under Coulomb friction (docs/model.md eq. 17 and its stick mode, the same
//! `laws::friction` modes, switching functions and transitions the screen uses), through the
//! same `Hybrid` trait. Two cases:
//!
//! - the friction oscillator (block on a spring, level ground): each half swing is a harmonic
//!   oscillation about `±c`, `c = mu·N/k`, so the slip ends at `t_n = n·pi/omega`, the turning
//!   points step inward by `2c`, and the block sticks for good at the first turning point
//!   within `±c`. Sinusoids: the integrator's truncation error shows, and shrinks with its
//!   tolerance.
//! - a block thrown up an incline under a force growing at `q`: its slip ends at the root of a
//!   quadratic, it sticks, and slips down when the force reaches the friction cone. Every phase
//!   is a polynomial of degree 3 or less, which the 5th-order method and its 4th-order dense
//!   output reproduce exactly, so the events must be found within the location's bracket.

use screen_model::integrate::{Dopri5, Failure, Hybrid};
use screen_model::laws::{friction_force, Friction};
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

/// A block of mass `m` on ground inclined by `beta` (x down the slope), on a spring `k` to
/// `x = 0`, pushed down the slope by `q·t`; friction `mu`. State `[x, v]`, the modes one
/// friction interface (the ground below, at rest), its two switching functions.
struct Block {
    m: f64,
    k: f64,
    beta: f64,
    mu: f64,
    q: f64,
    /// Every mode change: instant, mode left, mode entered, state after the change.
    switches: RefCell<Vec<Switch>>,
}

#[derive(Clone, Copy, Debug)]
struct Switch {
    t: f64,
    from: Friction,
    to: Friction,
    y: [f64; 2],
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

    /// Switches the first violated function's mode; a mode that begins to stick holds the
    /// slip at exactly zero (as `switching.rs::hold_friction` does).
    fn switch(&self, t: f64, y: &mut [f64; 2], mode: &mut Friction, g: &[f64; 2]) -> bool {
        let Some(first) = g.iter().position(|&v| v <= 0.0) else { return false };
        let from = *mode;
        *mode = mode.next(first == 0);
        if *mode == Friction::Stick {
            y[1] = 0.0;
        }
        self.switches.borrow_mut().push(Switch { t, from, to: *mode, y: *y });
        true
    }
}

impl Hybrid<2, 2> for Block {
    type Modes = Friction;

    fn eval(&self, t: f64, y: &[f64; 2], mode: &Friction, dy: &mut [f64; 2], g: &mut [f64; 2]) {
        let applied = self.applied(t, y[0]);
        match mode.branch() {
            Some(branch) => {
                *dy = [y[1], (applied + friction_force(self.mu, self.normal(), branch)) / self.m];
                let (a, b) = mode.switching_by_motion(y[1], EPS_V).unwrap();
                *g = [a, b];
            }
            None => {
                // Sticking: the ground's traction is whatever holds the block.
                *dy = [0.0, 0.0];
                let (a, b) = Friction::switching_by_force(-applied, self.normal(), self.mu, self.eps_f());
                *g = [a, b];
            }
        }
    }

    fn resolve(
        &self,
        t: f64,
        y: &mut [f64; 2],
        mode: &mut Friction,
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

    fn switching_of_state(&self, _: f64, y: &[f64; 2], mode: &Friction, g: &mut [f64; 2]) {
        if let Some((a, b)) = mode.switching_by_motion(y[1], EPS_V) {
            *g = [a, b];
        }
    }

    fn bounded_by_force(&self, mode: &Friction, mask: &mut [bool; 2]) {
        *mask = [*mode == Friction::Stick; 2];
    }

    fn error_scale(&self) -> &[f64; 2] {
        &SCALE
    }
}

/// Runs `block` from `y0` (in the mode its slip implies) to `t_end` at `tolerance`, in one
/// call; the state at the end, the switches and the integrator's accepted steps.
fn run(block: &Block, y0: [f64; 2], t_end: f64, tolerance: f64, max_step: f64) -> ([f64; 2], Vec<Switch>, u64) {
    let mut integrator = Dopri5::new(tolerance, max_step);
    let (mut t, mut y, mut mode) = (0.0, y0, Friction::Stick.from_rates(y0[1], EPS_V));
    integrator.advance(block, &mut t, &mut y, &mut mode, t_end, &mut |_, _, _, _| {}).unwrap();
    assert_eq!(t, t_end);
    (y, block.switches.take(), integrator.stats.steps)
}

fn oscillator() -> Block {
    Block { m: 1.0, k: 100.0, beta: 0.0, mu: 0.3, q: 0.0, switches: RefCell::new(Vec::new()) }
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
/// `steps·tolerance·(S_x + S_v/omega)` in position and `omega` times that in velocity. A slip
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
        let block = oscillator();
        let (y, switches, steps) = run(&block, [points[0].1, 0.0], t_end, tolerance, 0.1);
        let bound_x = steps as f64 * tolerance * (SCALE[0] + SCALE[1] / omega);
        let bound_v = omega * bound_x;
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
        let sticks: Vec<&Switch> = switches.iter().skip(1).filter(|s| s.to == Friction::Stick).collect();
        let (mut worst_t, mut worst_x) = (0.0f64, 0.0f64);
        for (n, (stick, &(t_n, x_n))) in sticks.iter().zip(&points[1..]).enumerate() {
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
        assert_eq!(y, sticks[sticks.len() - 1].y, "tolerance {tolerance}: the stuck block moved");
        errors.push((worst_t, worst_x));
    }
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
    let block = Block { m: 2.0, k: 0.0, beta: 15f64.to_radians(), mu: 0.4, q: 2.0, switches: RefCell::new(Vec::new()) };
    let (m, q, v0, t_end) = (block.m, block.q, -0.5, 2.0);
    let (sb, cb) = block.beta.sin_cos();
    let a1 = G * (sb + block.mu * cb);
    let t_stick = 2.0 * (EPS_V - v0) / (a1 + (a1 * a1 + 2.0 * q / m * (EPS_V - v0)).sqrt());
    let t_cone = (block.mu * block.normal() - m * G * sb) / q;
    let t_break = t_cone + block.eps_f() / q;
    let (y, switches, steps) = run(&block, [0.0, v0], t_end, 1e-6, 0.1);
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
