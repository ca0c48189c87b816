//! A 1-ms-step co-simulation of one simulated second through the packaged FMU with the `fmi`
//! crate as the importer, against the same loop on the model core directly: the FMU's own
//! cost per step is the difference. Prints the real-time factors and the overhead per step,
//! with the importer's logging off (as a master runs outside debugging) and on: then the FMU
//! logs every call (category `logCalls`), and the importer formats three messages a step.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, Criterion};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use screen_model::{Inputs, Params, Settings, Simulator};

const H: f64 = 1e-3;
const STEPS: usize = 1000;

/// The Kloss characteristic of docs/model.md with its defaults (negative drive sense).
fn kloss(omega: f64) -> f64 {
    drives::Kloss::default().moment(omega)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn cosimulation(c: &mut Criterion) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/SuspendedScreen.fmu");
    let import: Fmi2Import = fmi::import::from_path(&path).expect("run scripts/build-fmus first");
    let md = import.model_description();
    let vr = |name: &str| md.model_variable_by_name(name).unwrap().value_reference;
    let (m, omega) = (vr("M"), vr("omega"));
    let mut group = c.benchmark_group("1 s of 1-ms co-simulation");
    group.sample_size(10).measurement_time(Duration::from_secs(10));
    let (mut through_fmu, mut logged, mut native) = (Vec::new(), Vec::new(), Vec::new());
    for (name, logging, times) in
        [("through the FMU (fmi crate)", false, &mut through_fmu), ("through the FMU, logging on", true, &mut logged)]
    {
        group.bench_function(name, |b| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                for _ in 0..iters {
                    let mut fmu = import.instantiate_cs("bench", false, logging).unwrap();
                    fmu.setup_experiment(None, 0.0, None).unwrap();
                    fmu.enter_initialization_mode().unwrap();
                    fmu.exit_initialization_mode().unwrap();
                    let mut w = [0.0];
                    let clock = Instant::now();
                    for n in 0..STEPS {
                        fmu.get_real(&[omega], &mut w).unwrap();
                        fmu.set_real(&[m], &[kloss(w[0])]).unwrap();
                        fmu.do_step(n as f64 * H, H, true).unwrap();
                    }
                    total += clock.elapsed();
                }
                times.push(total.as_secs_f64() / iters as f64);
                total
            })
        });
    }
    group.bench_function("model core directly", |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for _ in 0..iters {
                let mut sim = Simulator::new(Params::throw_3_2(), Settings::default()).unwrap();
                let clock = Instant::now();
                for _ in 0..STEPS {
                    let w = sim.outputs().omega;
                    sim.step(H, &Inputs::held(kloss(w))).unwrap();
                }
                total += clock.elapsed();
            }
            native.push(total.as_secs_f64() / iters as f64);
            total
        })
    });
    group.finish();
    let (f, l, n) = (median(through_fmu), median(logged), median(native));
    println!("real-time factor through the FMU: {:.0} ({:.0} logging on), natively: {:.0}", 1.0 / f, 1.0 / l, 1.0 / n);
    for (what, t) in [("", f), (", logging on", l)] {
        println!(
            "FMU cost beyond the integration{what}: {:.2} µs per step ({:+.1} %)",
            (t - n) / STEPS as f64 * 1e6,
            (t / n - 1.0) * 100.0
        );
    }
}

criterion_group!(benches, cosimulation);
criterion_main!(benches);
