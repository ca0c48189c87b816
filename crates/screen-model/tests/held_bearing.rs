//! A bearing with a constant resistance `M_r` holds the vibrator at standstill (docs/model.md,
//! "Bearing"): while the moment that keeps the vibrator at rest relative to the body, at rest
//! `M − m_n·g·e·cos(phi + beta)` (eq. 2f), is within `±M_r`, the relative speed stays zero; beyond
//! it the vibrator breaks away in the sense of that moment.

use screen_model::modes::{Bearing, NG};
use screen_model::rhs::{evaluate, Form};
use screen_model::state::*;
use screen_model::{Inputs, Model, Params, Settings, Simulator};

/// The heavy machine of the half-turn study with its increased resistance.
fn machine() -> Params {
    Params { feed_ratio: 0.4, m_r: 0.3, ..Params::throw_5_4() }
}

/// Just short of the smallest moment that lifts the unbalance over the top (14.56 N·m).
const SHORT_OF_THE_TOP: f64 = -14.549;

/// The bearing's moment `M_o` at the simulator's state under its modes, with drive moment `m`.
fn bearing_moment(model: &Model, sim: &Simulator, m: f64) -> f64 {
    let (mut dy, mut g) = ([0.0; N], [0.0; NG]);
    evaluate(model, sim.state(), Form::Modal(sim.modes()), &Inputs::held(m).at(0.0), &mut dy, &mut g).bearing_moment
}

/// What the bearing must carry for the vibrator to rest: `M − m_n·g·e·cos(phi + beta)`.
fn static_moment(p: &Params, y: &State, m: f64) -> f64 {
    m - p.m_n * p.g * p.e * (y[PHI] + p.beta).cos()
}

/// Steps of 10 ms with a constant moment `m` for `seconds`; the most right-hand sides any
/// step took.
fn run(sim: &mut Simulator, m: f64, seconds: f64, mut each: impl FnMut(&Simulator)) -> u64 {
    let mut most = 0;
    for _ in 0..(seconds / 0.01).round() as usize {
        let before = sim.stats().rhs_evals;
        sim.step(0.01, &Inputs::held(m)).unwrap();
        most = most.max(sim.stats().rhs_evals - before);
        each(sim);
    }
    most
}

/// A drive moment just short of the half-turn swings the unbalance up to where gravity nearly
/// balances it; there the bearing holds. Every 10-ms step takes under 1000 right-hand sides (a
/// bearing without its held mode chattered there: one step took 82 s), the relative speed
/// stays below 1e-12 rad/s, the bearing's moment within `±M_r`, the bearing dissipates nothing
/// while it holds, and the drive's work balances the mechanical energy and the losses within
/// 1e-4 of the work. (The body still swings on its ropes, so the bearing's moment differs from
/// the static one by the vibrator's share of that motion, a few 0.01 N·m.)
#[test]
fn a_moment_short_of_the_half_turn_leaves_the_vibrator_held() {
    let p = machine();
    let model = Model::new(p).unwrap();
    let mut sim = Simulator::new(p, Settings::default()).unwrap();
    let e0 = sim.outputs().energy;
    let swing = run(&mut sim, SHORT_OF_THE_TOP, 1.5, |_| ());
    assert_eq!(sim.modes().bearing(), Bearing::Held, "the vibrator is not held at {} s", sim.time());
    let (phi, loss) = (sim.state()[PHI], sim.outputs().losses.bearing);
    let mut worst = (0.0f64, 0.0f64);
    let held = run(&mut sim, SHORT_OF_THE_TOP, 1.5, |s| {
        let y = s.state();
        assert_eq!(s.modes().bearing(), Bearing::Held, "broke away at {} s", s.time());
        let m_o = bearing_moment(&model, s, SHORT_OF_THE_TOP);
        worst.0 = worst.0.max((y[PHI + RATE] - y[ALPHA + RATE]).abs());
        worst.1 = worst.1.max((m_o - static_moment(&p, y, SHORT_OF_THE_TOP)).abs());
        assert!(m_o.abs() <= p.m_r, "{} s: the bearing carries {m_o} N·m", s.time());
    });
    let o = sim.outputs();
    let lost = o.losses.bearing + o.losses.rope + o.losses.contact + o.losses.friction;
    let imbalance = o.drive_work - (o.energy - e0) - lost;
    println!(
        "held at phi = {phi:.6} rad, moved {:.2e} rad; most evaluations per step {swing} (swing), {held} (held); \
         relative speed {:.1e} rad/s, moment off the static one by {:.1e} N·m; imbalance {imbalance:.2e} J of {:.3} J",
        sim.state()[PHI] - phi,
        worst.0,
        worst.1,
        o.drive_work
    );
    assert!(swing < 1000 && held < 1000, "{swing} and {held} right-hand sides in one step");
    assert!(worst.0 < 1e-12, "relative speed {} rad/s while held", worst.0);
    assert!((o.losses.bearing - loss).abs() < 1e-12, "the held bearing dissipated {} J", o.losses.bearing - loss);
    assert!(imbalance.abs() < 1e-4 * o.drive_work.abs(), "imbalance {imbalance} J of {} J", o.drive_work);
}

/// From the rest state (the unbalance hanging, `cos(phi + beta) = 0`, so the static moment is
/// `M`), a drive moment within `±0.8·M_r` leaves the vibrator held, the bearing carrying the
/// static moment within 1e-3 of `M_r` (the body, turned by the moment, settles on its ropes).
/// One beyond `±1.2·M_r` breaks it away in the moment's sense. Sliding against the constant
/// `M_r` with gravity's moment growing as it lifts the unbalance, the vibrator swings like a
/// linear oscillator from rest at `M − M_r` past the balance: it stops twice as far on,
/// `Δ = 2·(|M| − M_r)/(m_n·g·e)` (6 mrad), with a static moment `2·M_r − |M|` it holds again
/// (within 2 % of both; the bearing's `c·phid²` and the body take a little). No 10-ms step
/// takes 1000 right-hand sides.
#[test]
fn the_held_vibrator_breaks_away_beyond_the_resistance() {
    let p = machine();
    let model = Model::new(p).unwrap();
    let rest = Simulator::new(p, Settings::default()).unwrap();
    assert_eq!(rest.modes().bearing(), Bearing::Held);
    let relative = |s: &Simulator| s.state()[PHI] - s.state()[ALPHA];
    let static_slope = p.m_n * p.g * p.e;
    for sense in [-1.0, 1.0] {
        for (share, breaks) in [(0.8, false), (1.2, true)] {
            let mut sim = rest.clone();
            let m = sense * share * p.m_r;
            let slip = 2.0 * (m.abs() - p.m_r).max(0.0) / static_slope;
            let (mut off, mut broke) = (0.0f64, false);
            let most = run(&mut sim, m, 1.0, |s| {
                broke |= s.modes().bearing() != Bearing::Held;
                off = off.max((bearing_moment(&model, s, m) - static_moment(&p, s.state(), m)).abs())
            });
            let turned = sense * (relative(&sim) - relative(&rest));
            let at_rest = static_moment(&p, sim.state(), m);
            println!(
                "M = {:+.1}·M_r: bearing {:?}, turned {turned:.4e} rad ({slip:.4e} predicted), static moment {at_rest:+.4} N·m, \
                 {off:.2e} N·m off it at most, {most} evaluations per step at most",
                sense * share,
                sim.modes().bearing(),
            );
            assert!(most < 1000, "{most} right-hand sides in one step");
            assert_eq!(sim.modes().bearing(), Bearing::Held, "M = {m} N·m: not held at the end");
            if breaks {
                assert!(broke && (turned / slip - 1.0).abs() < 0.02, "M = {m} N·m: turned {turned} rad");
                let holds = sense * (2.0 * p.m_r - m.abs());
                assert!((at_rest / holds - 1.0).abs() < 0.02, "M = {m} N·m: held with a static moment {at_rest} N·m");
            } else {
                assert!(!broke && turned.abs() < 1e-12, "M = {m} N·m: turned {turned} rad");
                assert!(off < 1e-3 * p.m_r, "M = {m} N·m: the held moment is {off} N·m off the static one");
            }
        }
    }
}
