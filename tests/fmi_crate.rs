//! The FMU through an independent importer, the `fmi` crate: a Kloss-driven run-up gives the
//! outputs of the model core run directly, within the integrator's tolerance.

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
fn a_kloss_run_up_matches_the_model_core() {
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
    for n in 0..STEPS {
        // Each loop is closed on its own speed.
        fmu.get_real(&outputs, &mut values).unwrap();
        fmu.set_real(&[m], &[kloss(values[0])]).unwrap();
        fmu.do_step(n as f64 * H, H, true).unwrap();
        core.step(H, &Inputs { m: kloss(core.outputs().omega), ..Inputs::default() }).unwrap();
    }
    fmu.get_real(&outputs, &mut values).unwrap();
    let o = core.outputs();
    let tolerance = Settings::default().tolerance;
    for (got, want, scale) in
        [(values[0], o.omega, 10.0), (values[1], o.x, 1e-3), (values[2], o.y, 1e-3), (values[3], o.alpha, 1.0)]
    {
        assert!((got - want).abs() <= tolerance * scale, "FMU {got} vs core {want}");
    }
    assert!(o.omega < -10.0, "the drive has run the vibrator up: omega = {}", o.omega);
}
