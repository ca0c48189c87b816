//! One answer from every master: the supply program's instants (switch-on, switch-off, the end
//! of DC braking) fall on the same communication point whether a master sends equal steps or
//! steps that vary in the last bits and sum to a time a few rounding errors off the instant.

mod common;

use common::{Fmu, Instance, OK};

const H: f64 = 1e-3;
const STEPS: usize = 2500;
/// The program: on at 0.5 s, off at 1.5 s, DC braking until 2 s.
const PROGRAM: [(&str, f64); 3] = [("t_on", 0.5), ("t_off", 1.5), ("t_dc", 0.5)];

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

#[test]
fn jittered_steps_switch_the_supply_at_the_same_communication_point() {
    let fmu = Fmu::load("InductionMotor");
    // The instants at which an output jumps (the dq model's fluxes start from zero at t_on).
    for (drive_model, name, instants) in [(1, "kloss", &[0.5, 1.5, 2.0][..]), (2, "dq", &[1.5, 2.0][..])] {
        let (equal, jittered) = (outputs(&fmu, drive_model, false), outputs(&fmu, drive_model, true));
        for (j, output) in OUTPUTS.iter().enumerate() {
            let scale = equal.iter().fold(0.0f64, |m, o| m.max(o[j].abs()));
            for (k, (a, b)) in equal.iter().zip(&jittered).enumerate() {
                let t = (k + 1) as f64 * H;
                let (a, b) = (a[j], b[j]);
                assert!((a - b).abs() <= 1e-6 * scale, "{name} {output} at t = {t}: {a} (equal steps), {b} (jittered)");
            }
        }
        // The test can tell: each instant shows as a jump at its communication point.
        let at = |t: f64| &equal[(t / H).round() as usize - 1];
        for &instant in instants {
            let jump = OUTPUTS.iter().enumerate().any(|(j, _)| (at(instant)[j] - at(instant - H)[j]).abs() > 1.0);
            assert!(jump, "{name}: the outputs jump at {instant} s");
        }
    }
}
