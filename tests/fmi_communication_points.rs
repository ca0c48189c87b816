//! One answer from every master: the supply program's instants (switch-on, switch-off, the end
//! of DC braking) fall on the same communication point whether a master sends equal steps or
//! steps that vary in the last bits and sum to a time a few rounding errors off the instant.

mod common;

use common::{Fmu, Instance, OK};

const H: f64 = 1e-3;
const STEPS: usize = 2500;
/// The program: on at 0.5 s, off at 1.5 s, DC braking until 2 s.
const PROGRAM: [(&str, f64); 3] = [("t_on", 0.5), ("t_off", 1.5), ("t_dc", 0.5)];
/// Its instants: switch-on, switch-off, the end of DC braking.
const INSTANTS: [f64; 3] = [PROGRAM[0].1, PROGRAM[1].1, PROGRAM[1].1 + PROGRAM[2].1];

/// The steps of a master: equal, or shortened by 1e-13 to 3e-13 of a step (a master that
/// computes its steps from a grid of its own), so that their sum lags the instants.
fn steps(jitter: bool) -> impl Iterator<Item = f64> {
    (0..STEPS).map(move |k| if jitter { H * (1.0 - [1e-13, 3e-13, 2e-13][k % 3]) } else { H })
}

const OUTPUTS: [&str; 3] = ["M", "I_s", "P_el"];

/// The motor's outputs at every communication point, the speed held.
fn outputs(fmu: &Fmu, drive_model: i32, jitter: bool) -> Vec<Vec<f64>> {
    let i: Instance = fmu.instantiate("points");
    assert_eq!(i.setup_experiment(0.0, None), OK);
    assert_eq!(i.set_integer(&[fmu.vr("drive_model")], &[drive_model]), OK);
    for (name, value) in PROGRAM {
        assert_eq!(i.set_real(&[fmu.vr(name)], &[value]), OK);
    }
    assert_eq!(i.enter_initialization_mode(), OK);
    assert_eq!(i.exit_initialization_mode(), OK, "{:?}", i.errors());
    assert_eq!(i.set_real(&[fmu.vr("omega")], &[-80.0]), OK);
    let vrs = OUTPUTS.map(|name| fmu.vr(name));
    let mut t = 0.0;
    steps(jitter)
        .map(|h| {
            assert_eq!(i.do_step(t, h), OK, "step at {t}: {:?}", i.errors());
            t += h;
            i.reals(&vrs)
        })
        .collect()
}

/// The most the jittered master's clock lags the equal one's: the FMU keeps the time of equal
/// steps as `n·h` and sums steps that change (`crates/fmi2-export/src/clock.rs`), as the master
/// does.
fn largest_lag() -> f64 {
    let mut t = 0.0;
    let lag = |(n, g)| {
        t += g;
        (n + 1) as f64 * H - t
    };
    steps(true).enumerate().map(lag).fold(0.0, f64::max)
}

/// How far the jittered run's outputs may lie from the equal run's, derived: it computes the
/// same model a lag `δ` earlier (at most [`largest_lag`], 4.5e-13 s, far inside the communication
/// tolerance, so every instant still falls on the same point), so by Taylor an output differs
/// by at most `|y'|·δ`, `|y'|` its fastest rate between the program's instants (the equal run's
/// largest difference over a step that holds no instant, divided by the step); twice that, for
/// the secant against the slope, and the rounding of the output's scale, for the outputs that
/// stay constant between the instants (the Kloss law's, the speed held). Measured: the Kloss
/// law's outputs agree bit for bit; the dq machine's differ most just after switch-off, by
/// 6.7e-9 N·m in M (a third of its bound, 2.0e-8), 1.5e-9 A in I_s (a fifth), and in P_el by
/// 5.2e-7 W after switch-on (a tenth): each is its rate there times the lag there.
fn bound(run: &[f64], scale: f64) -> f64 {
    let holds_an_instant = |k: usize| INSTANTS.iter().any(|&t| ((k + 1) as f64 * H - t).abs() < 0.5 * H);
    let rate =
        (1..run.len()).filter(|&k| !holds_an_instant(k)).fold(0.0f64, |r, k| r.max((run[k] - run[k - 1]).abs() / H));
    2.0 * rate * largest_lag() + 2.0 * f64::EPSILON * scale
}

#[test]
fn jittered_steps_switch_the_supply_at_the_same_communication_point() {
    let fmu = Fmu::load("InductionMotor");
    // The instants at which an output jumps (the dq model's fluxes start from zero at t_on).
    for (drive_model, name, instants) in [(1, "kloss", &INSTANTS[..]), (2, "dq", &INSTANTS[1..])] {
        let (equal, jittered) = (outputs(&fmu, drive_model, false), outputs(&fmu, drive_model, true));
        for (j, output) in OUTPUTS.iter().enumerate() {
            let run: Vec<f64> = equal.iter().map(|o| o[j]).collect();
            let scale = run.iter().fold(0.0f64, |m, y| m.max(y.abs()));
            let bound = bound(&run, scale);
            let mut largest = (0.0, 0.0);
            for (k, (&a, b)) in run.iter().zip(&jittered).enumerate() {
                let (t, b) = ((k + 1) as f64 * H, b[j]);
                assert!(
                    (a - b).abs() <= bound,
                    "{name} {output} at t = {t}: {a} (equal steps), {b} (jittered), beyond {bound:e}"
                );
                if (a - b).abs() > largest.0 {
                    largest = ((a - b).abs(), t);
                }
            }
            println!("{name} {output}: largest difference {:e} (at {} s), bound {bound:e}", largest.0, largest.1);
        }
        // The test can tell: each instant shows as a jump at its communication point.
        let at = |t: f64| &equal[(t / H).round() as usize - 1];
        for &instant in instants {
            let jump = OUTPUTS.iter().enumerate().any(|(j, _)| (at(instant)[j] - at(instant - H)[j]).abs() > 1.0);
            assert!(jump, "{name}: the outputs jump at {instant} s");
        }
    }
}
