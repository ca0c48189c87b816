//! Convergence of the integrators through the switches (docs/model.md, "Modes"; docs/model.md): the event-locating method resolves every contact,
//! friction and rope switch, so it converges with its tolerance; fixed-step RK4 steps across
//! them and converges only to first order.

mod common;

use common::{body_distance, drive_for, kloss, started, with_settings};
use screen_model::state::State;
use screen_model::{Params, Settings, Simulator};

/// Communication step of the comparison, s, and the span of steady operation compared.
const SAMPLE: f64 = 0.01;
const SPAN: f64 = 0.2;

/// States of steady operation to start the comparisons from: after 3.5, 4 and 4.5 s of Kloss
/// start-up from rest (the vibrator within 1.5 % of its steady speed).
fn steady_starts(p: Params) -> Vec<Simulator> {
    let mut sim = started(p, 3.5);
    let mut out = vec![sim.clone()];
    for _ in 0..2 {
        sim.step_driven(0.5, |_, omega| kloss(omega)).unwrap();
        out.push(sim.clone());
    }
    out
}

/// The states every [`SAMPLE`] over [`SPAN`] of Kloss-driven operation, and the right-hand
/// sides evaluated per simulated second.
fn trajectory(mut sim: Simulator) -> (Vec<State>, f64) {
    let before = sim.stats().rhs_evals;
    let mut out = Vec::new();
    drive_for(&mut sim, SPAN, SAMPLE, kloss, |s| out.push(*s.state()));
    (out, (sim.stats().rhs_evals - before) as f64 / SPAN)
}

/// Largest body distance between two trajectories (x, y and alpha at the rope lever), m.
fn distance(p: &Params, u: &[State], v: &[State]) -> f64 {
    u.iter().zip(v).map(|(a, b)| body_distance(p, a, b)).fold(0.0, f64::max)
}

/// From common states of steady operation, over 0.2 s with the drive inside the integrator,
/// sampled every 10 ms: the event method at its default tolerance (1e-6) agrees with itself
/// at a 100 times tighter one within 1e-8 m on the body (x, y, and alpha at the rope lever),
/// for no (0.001), a light (0.1) and a heavy (0.4) feed. (The tighter run agrees with one
/// at 1e-9 within 4e-10 m, so it serves as the reference below.)
#[test]
fn event_method_converges_with_its_tolerance() {
    for feed in [0.001, 0.1, 0.4] {
        let p = Params { feed_ratio: feed, ..Params::throw_3_2() };
        for start in steady_starts(p) {
            let (default, default_cost) = trajectory(start.clone());
            let tight = Settings { tolerance: 1e-8, ..Settings::default() };
            let (reference, tight_cost) = trajectory(with_settings(&start, tight));
            let agreement = distance(&p, &default, &reference);
            println!(
                "feed {feed}, from {:.1} s: default vs 100 times tighter tolerance {agreement:.2e} m ({default_cost:.0} and {tight_cost:.0} evaluations/s)",
                start.time()
            );
            assert!(
                agreement < 1e-8,
                "feed {feed} from {} s: default and tight tolerance differ by {agreement} m",
                start.time()
            );
        }
    }
}

/// RK4 at 4e-6, 2e-6 and 1e-6 s approaches the converged solution at first order: each
/// halving of the step divides the body's error by 1.5 to 3 (second order would give 4,
/// fourth 16), for a light (0.1) and a heavy (0.4) feed. A single run's error depends on where
/// the switches fall between the steps (ratios from 1.2 to 2.7 were measured), so the errors
/// are averaged over the three starting states.
#[test]
fn rk4_converges_at_first_order() {
    for feed in [0.1, 0.4] {
        let p = Params { feed_ratio: feed, ..Params::throw_3_2() };
        let steps = [4e-6, 2e-6, 1e-6];
        let mut mean = [0.0; 3];
        let starts = steady_starts(p);
        for start in &starts {
            let tight = Settings { tolerance: 1e-8, ..Settings::default() };
            let (reference, _) = trajectory(with_settings(start, tight));
            for (k, &h) in steps.iter().enumerate() {
                let (rk4, cost) = trajectory(with_settings(start, Settings::rk4(h)));
                let error = distance(&p, &rk4, &reference);
                println!(
                    "feed {feed}, from {:.1} s: RK4 at {h:e} s: error {error:.3e} m ({cost:.0} evaluations/s)",
                    start.time()
                );
                mean[k] += error / starts.len() as f64;
            }
        }
        let ratios = [mean[0] / mean[1], mean[1] / mean[2]];
        println!("feed {feed}: mean errors {:.3e}, {:.3e}, {:.3e} m, ratios {ratios:.2?}", mean[0], mean[1], mean[2]);
        for ratio in ratios {
            assert!(
                (1.5..=3.0).contains(&ratio),
                "feed {feed}: RK4 mean errors {mean:?}: ratio {ratio} is not first order"
            );
        }
    }
}
