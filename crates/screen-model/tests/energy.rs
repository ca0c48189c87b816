//! Energy (docs/model.md, "Energy"): without dissipation the mechanical energy
//! (kinetic, gravity, ropes, contact springs) is conserved; with every dissipation on, the
//! drive's work equals the change of mechanical energy plus what the bearings, the rope
//! hysteresis, the impacts and the friction dissipate, each accounted on its own.

mod common;

use common::{conservative, drive_for, kloss};
use screen_model::state::*;
use screen_model::{Inputs, Outputs, Params, Settings, Simulator};

/// The four dissipation accounts of the outputs, J.
fn losses(o: &Outputs) -> [f64; 4] {
    [o.losses.bearing, o.losses.rope, o.losses.contact, o.losses.friction]
}

/// The conservative machine (`beta = 0`, `mu = 0`, `psi = 0`, `c = 0`, `M_r = 0`, `R = 1`)
/// started from its rest state with the vibrator at 100 rad/s and `M = 0`: over 10 s the
/// mechanical energy stays within 1e-6 of the initial kinetic energy, the drive does no work
/// and no account dissipates anything (each within the same 1e-6). The feed (0.1 and 0.4)
/// flies and lands on elastic contacts hundreds of times a second; the energy error is the
/// integrator's and scales with its tolerance (measured: 9e-7 and 3e-6 of the kinetic energy
/// at the default 1e-6, 1e-7 and 3e-7 at 1e-7), so this runs at 1e-8 (1e-8 and 4e-8).
#[test]
fn mechanical_energy_is_conserved_without_dissipation() {
    for feed in [0.1, 0.4] {
        let p = conservative(feed);
        let mut sim = Simulator::new(p, Settings { tolerance: 1e-8, ..Settings::default() }).unwrap();
        let at_rest = sim.outputs().energy;
        let mut y = *sim.state();
        y[PHI + RATE] = 100.0;
        sim.set_state(y);
        let e0 = sim.outputs().energy;
        let kinetic = e0 - at_rest;
        let expected = 0.5 * (p.j_cn() + p.m_n * p.e * p.e) * 100.0 * 100.0;
        assert!((kinetic / expected - 1.0).abs() < 1e-12, "kinetic energy {kinetic} J vs {expected} J");
        let (mut drift, mut accounts) = (0.0f64, 0.0f64);
        for _ in 0..1000 {
            sim.step(0.01, &Inputs::held(0.0)).unwrap();
            let o = sim.outputs();
            drift = drift.max((o.energy - e0).abs());
            accounts = losses(&o).iter().chain([&o.drive_work]).fold(accounts, |a, v| a.max(v.abs()));
        }
        println!(
            "feed {feed}: energy drift {:.2e} of the kinetic energy {kinetic:.1} J, accounts {:.2e}; {:?}",
            drift / kinetic,
            accounts / kinetic,
            sim.stats()
        );
        assert!(drift <= 1e-6 * kinetic, "feed {feed}: energy drifted by {drift} J of {kinetic} J");
        assert!(accounts <= 1e-6 * kinetic, "feed {feed}: an account moved by {accounts} J without dissipation");
    }
}

/// The default machine (rope hysteresis, bearing resistance, plastic impacts, friction) run up
/// by the Kloss drive for 3 s from rest, through the suspension's resonances to steady speed:
/// the drive's work equals the change of mechanical energy plus the four losses within 0.5 %
/// of the work, at the default tolerance, for a light and a heavy feed. Every loss is
/// positive and never decreases (each is a dissipation), and two of them are checked against
/// their laws independently: the drive's work against `∫M·omega dt` and the bearing's loss
/// against `∫(c·omega² + M_r)·|omega − alphad| dt`, both by the trapezoidal rule on 0.5-ms
/// samples (within 0.1 %).
#[test]
fn drive_work_balances_energy_and_losses() {
    for feed in [0.001, 0.2, 0.4] {
        let p = Params { feed_ratio: feed, ..Params::throw_3_2() };
        let mut sim = Simulator::new(p, Settings::default()).unwrap();
        let e0 = sim.outputs().energy;
        let mut previous = sim.outputs();
        let (mut work, mut bearing, mut decrease) = (0.0, 0.0, 0.0f64);
        let h = 5e-4;
        let power = |o: &Outputs| kloss(o.omega) * o.omega;
        let bearing_power = |o: &Outputs| (p.c * o.omega * o.omega + p.m_r) * (o.omega - o.alpha_dot).abs();
        drive_for(&mut sim, 3.0, h, kloss, |s| {
            let o = s.outputs();
            work += 0.5 * h * (power(&previous) + power(&o));
            bearing += 0.5 * h * (bearing_power(&previous) + bearing_power(&o));
            for (now, before) in losses(&o).iter().zip(losses(&previous)) {
                decrease = decrease.max(before - now);
            }
            previous = o;
        });
        let o = sim.outputs();
        let change = o.energy - e0;
        let lost: f64 = losses(&o).iter().sum();
        let imbalance = o.drive_work - change - lost;
        println!(
            "feed {feed}: work {:.3} J = energy {change:.3} + bearing {:.3} + rope {:.3} + impact {:.3} + friction {:.3}, imbalance {:.2e} of the work; trapezoid work {work:.3}, bearing {bearing:.3}",
            o.drive_work,
            o.losses.bearing,
            o.losses.rope,
            o.losses.contact,
            o.losses.friction,
            imbalance / o.drive_work
        );
        assert!(imbalance.abs() <= 5e-3 * o.drive_work, "feed {feed}: imbalance {imbalance} J of {} J", o.drive_work);
        assert!(losses(&o).iter().all(|&l| l > 0.0), "feed {feed}: a loss is not positive: {:?}", losses(&o));
        assert!(decrease <= 1e-9 * o.drive_work, "feed {feed}: a loss decreased by {decrease} J");
        assert!((work / o.drive_work - 1.0).abs() < 1e-3, "feed {feed}: work {} J vs ∫M·omega {work} J", o.drive_work);
        assert!(
            (bearing / o.losses.bearing - 1.0).abs() < 1e-3,
            "feed {feed}: bearing {} J vs {bearing} J",
            o.losses.bearing
        );
    }
}
