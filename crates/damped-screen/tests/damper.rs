//! The law the paper does not have, added as docs/model.md, "Adding a law" shows: a viscous
//! damper `−c_y·ẏ` between the body and the frame. This crate is the screen's core with it
//! (`damped_screen`); `screen_model` is the core without it.

use damped_screen::laws::damper::Damper;
use damped_screen::modes::Member;
use drives::Kloss;

/// The Kloss drive at its defaults, N·m.
fn kloss(omega: f64) -> f64 {
    Kloss::default().moment(omega)
}

/// The start-up of docs/model.md's light machine at 20 % feed.
fn params() -> screen_model::Params {
    screen_model::Params { feed_ratio: 0.2, ..screen_model::Params::throw_3_2() }
}

fn damped_params() -> damped_screen::Params {
    damped_screen::Params { feed_ratio: 0.2, ..damped_screen::Params::throw_3_2() }
}

/// With `c_y = 0` the damped machine follows the machine without the damper bit for bit:
/// every state but the damper's own account, the modes and the work counters, after every
/// 10-ms step of a 2-s Kloss start-up from rest (the feed flying, landing and sticking,
/// the ropes holding and the suspension's resonances passed). The damper adds one energy
/// account; its field of the modes takes no space, bytes or key.
#[test]
fn a_damper_without_damping_leaves_the_machine_bit_for_bit() {
    Damper::set_coefficient(0.0);
    let mut plain = screen_model::Simulator::new(params(), screen_model::Settings::default()).unwrap();
    let mut damped = damped_screen::Simulator::new(damped_params(), damped_screen::Settings::default()).unwrap();
    assert_eq!(damped_screen::state::N, screen_model::state::N + 1);
    assert_eq!(<Damper as Member>::ACCOUNT, screen_model::state::N);
    assert_eq!(damped_screen::modes::NG, screen_model::modes::NG);
    assert_eq!(damped_screen::modes::Modes::BYTES, screen_model::modes::Modes::BYTES);
    assert_eq!(size_of::<damped_screen::modes::Modes>(), size_of::<screen_model::modes::Modes>());
    for step in 0..200 {
        plain.step_driven(0.01, |_, omega| kloss(omega)).unwrap();
        damped.step_driven(0.01, |_, omega| kloss(omega)).unwrap();
        let (a, b) = (plain.state(), damped.state());
        for i in 0..a.len() {
            assert_eq!(a[i].to_bits(), b[i].to_bits(), "state {i} after step {step}: {} against {}", a[i], b[i]);
        }
        assert_eq!(b[<Damper as Member>::ACCOUNT], 0.0);
        assert_eq!(plain.modes().to_bytes(), damped.modes().to_bytes(), "modes after step {step}");
    }
    assert_eq!(format!("{:?}", plain.stats()), format!("{:?}", damped.stats()));
}

/// The energy balance of the machine without the damper over the start-up of
/// [`the_damper_dissipates_c_y_ydot_squared_and_the_balance_closes`]: the drive's work less the
/// change of mechanical energy and every account, per unit of the work.
fn imbalance_without_damper() -> f64 {
    let mut sim = screen_model::Simulator::new(params(), screen_model::Settings::default()).unwrap();
    let e0 = sim.outputs().energy;
    for _ in 0..4000 {
        sim.step_driven(5e-4, |_, omega| kloss(omega)).unwrap();
    }
    let o = sim.outputs();
    (o.drive_work - (o.energy - e0) - o.losses.total()) / o.drive_work
}

/// With `c_y` = 3000 N·s/m, over the same start-up sampled every 0.5 ms: the damper's account
/// equals `∫c_y·ẏ² dt` by the trapezoidal rule within 0.1 % and never decreases; the machine's
/// energy balance (drive's work = change of mechanical energy + every account) closes as
/// tightly as the machine's without the damper: both within 1e-6 of the work (measured:
/// 4.8e-9 and 7.9e-9), 5000 times tighter than `screen-model`'s tests/energy.rs asks of a run-up.
#[test]
fn the_damper_dissipates_c_y_ydot_squared_and_the_balance_closes() {
    let c_y = 3000.0;
    Damper::set_coefficient(c_y);
    let mut sim = damped_screen::Simulator::new(damped_params(), damped_screen::Settings::default()).unwrap();
    let e0 = sim.outputs().energy;
    let h = 5e-4;
    let (mut integral, mut previous, mut decrease) = (0.0, sim.outputs(), 0.0f64);
    for _ in 0..4000 {
        sim.step_driven(h, |_, omega| kloss(omega)).unwrap();
        let o = sim.outputs();
        integral += 0.5 * h * c_y * (previous.y_dot.powi(2) + o.y_dot.powi(2));
        decrease = decrease.max(previous.losses.damper - o.losses.damper);
        previous = o;
    }
    let o = sim.outputs();
    let imbalance = (o.drive_work - (o.energy - e0) - o.losses.total()) / o.drive_work;
    let without = imbalance_without_damper();
    println!(
        "damper {:.3} J, ∫c_y·ẏ² {integral:.3} J, work {:.3} J, imbalance {imbalance:.2e} of the work \
         (without the damper {without:.2e}); {:?}",
        o.losses.damper, o.drive_work, o.losses
    );
    assert!(o.losses.damper > 0.01 * o.drive_work, "the damper took {} J of {} J", o.losses.damper, o.drive_work);
    assert!((o.losses.damper / integral - 1.0).abs() < 1e-3, "account {} J vs ∫c_y·ẏ² {integral} J", o.losses.damper);
    assert!(decrease <= 0.0, "the damper's account decreased by {decrease} J");
    assert!(imbalance.abs() <= 1e-6 && without.abs() <= 1e-6, "imbalance {imbalance}, without the damper {without}");
}
