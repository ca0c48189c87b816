//! The FMU through an independent importer, the `fmi` crate: a Kloss-driven run-up gives the
//! outputs of the model core run directly, bit for bit. The export layer keeps time as
//! `anchor + n·h` and steps its model to exactly that time (crates/fmi2-export/README.md,
//! "Time"), so the core here takes the same steps, `(n + 1)·h − n·h` (which differ from `h` in
//! the last bits); then both run the same operations on the same numbers, and any difference
//! is the adapter's (a parameter, an input or a step handled otherwise).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use screen_model::{Inputs, Params, Settings, Simulator};
use std::path::PathBuf;

const H: f64 = 1e-3;
const STEPS: usize = 1000;

/// The Kloss characteristic of docs/model.md with its defaults (negative drive sense).
fn kloss(omega: f64) -> f64 {
    drives::Kloss::default().moment(omega)
}

#[test]
fn a_kloss_run_up_gives_the_model_cores_outputs_bit_for_bit() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/SuspendedScreen.fmu");
    assert!(path.exists(), "{} is missing: run scripts/build-fmus first", path.display());
    let import: Fmi2Import = fmi::import::from_path(&path).unwrap();
    let md = import.model_description();
    let vr = |name: &str| md.model_variable_by_name(name).unwrap().value_reference;
    let (m, outputs) = (vr("M"), [vr("omega"), vr("x"), vr("y"), vr("alpha")]);
    let mut fmu = import.instantiate_cs("run-up", false, true).unwrap();
    fmu.setup_experiment(None, 0.0, None).unwrap();
    fmu.enter_initialization_mode().unwrap();
    fmu.exit_initialization_mode().unwrap();

    let mut core = Simulator::new(Params::throw_3_2(), Settings::default()).unwrap();
    let mut values = [0.0; 4];
    for n in 0..=STEPS {
        fmu.get_real(&outputs, &mut values).unwrap();
        let o = core.outputs();
        for (name, got, want) in
            [("omega", values[0], o.omega), ("x", values[1], o.x), ("y", values[2], o.y), ("alpha", values[3], o.alpha)]
        {
            assert_eq!(got.to_bits(), want.to_bits(), "after {n} steps, {name}: FMU {got:e} vs core {want:e}");
        }
        if n == STEPS {
            break;
        }
        // Each loop is closed on its own speed.
        fmu.set_real(&[m], &[kloss(values[0])]).unwrap();
        fmu.do_step(n as f64 * H, H, true).unwrap();
        let step = (n + 1) as f64 * H - n as f64 * H;
        core.step(step, &Inputs { m: kloss(o.omega), ..Inputs::default() }).unwrap();
    }
    let o = core.outputs();
    assert!(o.omega < -10.0, "the drive has run the vibrator up: omega = {}", o.omega);
}
