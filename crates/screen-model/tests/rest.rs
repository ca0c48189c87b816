//! The rest state of the loaded machine (docs/model.md, "Rest state"): rates zero, the unbalance hanging, the feed statically compressed and held by
//! static friction. With no drive moment the machine must stay in it.

mod common;

use screen_model::state::*;
use screen_model::{Inputs, Params, Settings, Simulator};

/// Largest drift from the rest state over the run: body position (m), body rotation (rad),
/// feed displacements normal and along the riddle (m).
fn drift_over(params: Params, span: f64, h: f64) -> (f64, f64, f64) {
    let mut sim = Simulator::new(params, Settings::default()).unwrap();
    let rest = *sim.state();
    let (mut body, mut rotation, mut feed) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..(span / h).round() as usize {
        sim.step(h, &Inputs::held(0.0)).unwrap();
        let y = sim.state();
        body = body.max((y[X] - rest[X]).abs()).max((y[Y] - rest[Y]).abs());
        rotation = rotation.max((y[ALPHA] - rest[ALPHA]).abs()).max((y[PHI] - rest[PHI]).abs());
        for i in 0..LAYERS {
            feed = feed.max((y[x_layer(i)] - rest[x_layer(i)]).abs());
            for j in 0..COLUMNS {
                feed = feed.max((y[y_elem(i, j)] - rest[y_elem(i, j)]).abs());
            }
        }
    }
    (body, rotation, feed)
}

/// With `M = 0` the machine stays at its computed rest state for 10 s: the body drifts less
/// than 1 µm and 1 µrad (the unbalance's angle likewise), the feed less than 0.1 mm, for a
/// light (0.001) and a heavy (0.4) feed and both unbalances. A rest state that were off by a
/// residual acceleration `r` would drift by `r·t²/2`: 1 µm in 10 s is `r` = 2e-8 m/s².
#[test]
fn machine_stays_at_rest_without_drive() {
    for base in [Params::throw_3_2(), Params::throw_5_4()] {
        for feed in [0.001, 0.4] {
            let p = Params { feed_ratio: feed, ..base };
            let (body, rotation, feed_drift) = drift_over(p, 10.0, 0.01);
            println!("m_n {} feed {feed}: body {body:e} m, rotation {rotation:e} rad, feed {feed_drift:e} m", p.m_n);
            assert!(body < 1e-6, "m_n {} feed {feed}: body drifted {body} m", p.m_n);
            assert!(rotation < 1e-6, "m_n {} feed {feed}: rotation drifted {rotation} rad", p.m_n);
            assert!(feed_drift < 1e-4, "m_n {} feed {feed}: feed drifted {feed_drift} m", p.m_n);
        }
    }
}

/// The rest state is a balance: every acceleration of the right-hand side vanishes there and
/// the unbalance hangs straight down (`phi + beta = −pi/2`), with all rates zero.
#[test]
fn rest_state_is_a_balance() {
    for feed in [0.001, 0.2, 0.4] {
        let p = Params { feed_ratio: feed, ..Params::throw_3_2() };
        let sim = Simulator::new(p, Settings::default()).unwrap();
        let y = sim.state();
        assert!((y[PHI] + p.beta + std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        let rates = (0..4)
            .map(|k| k + RATE)
            .chain((0..LAYERS).flat_map(|i| (0..COLUMNS).map(move |j| yd_elem(i, j)).chain([xd_layer(i)])));
        for k in rates {
            assert_eq!(y[k], 0.0, "feed {feed}: rate {k} is {}", y[k]);
        }
        let o = sim.outputs();
        // The ropes carry the whole weight: machine and feed.
        let weight = (p.m_o + p.m_n + p.feed_ratio * p.m_o) * p.g;
        println!("feed {feed}: S1 + S2 = {} N, weight {weight} N, sieve {} N", o.s1 + o.s2, o.sieve_force);
        assert!(((o.s1 + o.s2) / weight - 1.0).abs() < 1e-6, "feed {feed}: S1 + S2 = {} vs {weight}", o.s1 + o.s2);
        // The sieve carries the feed's weight normal to the riddle.
        let normal = p.feed_ratio * p.m_o * p.g * p.beta.cos();
        assert!((o.sieve_force / normal - 1.0).abs() < 1e-9, "feed {feed}: sieve {} vs {normal}", o.sieve_force);
    }
}

/// The rest holds whatever communication step a co-simulation master sends (the range of
/// 1e-5 s to 1 s): the integrator reaches each communication point exactly, without a step
/// that rounding has left shorter than time can resolve.
#[test]
fn rest_holds_for_every_communication_step() {
    let p = Params { feed_ratio: 0.2, ..Params::throw_3_2() };
    for (h, span) in [(1e-5, 0.02), (1e-4, 0.2), (1e-3, 2.0), (0.01, 10.0), (0.05, 10.0), (0.1, 10.0), (1.0, 10.0)] {
        let (body, rotation, feed) = drift_over(p, span, h);
        assert!(body < 1e-6 && rotation < 1e-6 && feed < 1e-4, "h {h}: drift {body} m, {rotation} rad, feed {feed} m");
    }
}
