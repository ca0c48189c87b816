//! The steady state of the model core under the Kloss drive (docs/model.md, "Measurements"): the
//! reference that the Python co-simulation of the FMU must reach, measured from 1-ms samples
//! with the core's own amplitude per revolution. This test keeps
//! `tests/python/data/steady_core.csv` equal to what the core computes.

use screen_model::measure::{amplitude_per_revolution, Sample};
use screen_model::{Inputs, Params, Settings, Simulator};
use std::path::PathBuf;

const H: f64 = 1e-3;
const END: f64 = 12.0;
const WINDOW: f64 = 2.0;

/// The Kloss characteristic of docs/model.md with its defaults (negative drive sense).
fn kloss(omega: f64) -> f64 {
    drives::Kloss::default().moment(omega)
}

fn reference_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/python/data/steady_core.csv")
}

#[test]
fn the_reference_is_the_cores_steady_state() {
    let mut core = Simulator::new(Params::throw_3_2(), Settings::default()).unwrap();
    let mut samples = Vec::new();
    let steps = (END / H).round() as usize;
    for n in 1..=steps {
        core.step(H, &Inputs { m: kloss(core.outputs().omega), ..Inputs::default() }).unwrap();
        if n as f64 * H >= END - WINDOW - 1e-9 {
            let o = core.outputs();
            samples.push(Sample { t: n as f64 * H, x: o.x, y: o.y, alpha: o.alpha, phi: o.phi, omega: o.omega });
        }
    }
    let computed = [
        ("omega", samples.iter().map(|s| s.omega).sum::<f64>() / samples.len() as f64),
        ("A_x", amplitude_per_revolution(&samples, |s| s.x)),
        ("A_y", amplitude_per_revolution(&samples, |s| s.y)),
    ];
    let csv: String = std::iter::once("quantity,value".to_string())
        .chain(computed.iter().map(|(q, v)| format!("{q},{v:e}")))
        .map(|l| l + "\n")
        .collect();
    let stored = std::fs::read_to_string(reference_path()).unwrap_or_default();
    let stored: Vec<(String, f64)> = stored
        .lines()
        .skip(1)
        .filter_map(|l| l.split_once(',').map(|(q, v)| (q.to_string(), v.parse().unwrap())))
        .collect();
    let same = stored.len() == computed.len()
        && stored.iter().zip(&computed).all(|((q, s), (name, c))| q == name && (s - c).abs() <= 1e-6 * c.abs());
    assert!(same, "{} differs from the core; the core gives:\n{csv}", reference_path().display());
    // docs/model.md's check for throw 3.2 at 20 % feed: amplitudes near 2.6 mm.
    assert!((0.0015..0.004).contains(&computed[1].1) && (0.0015..0.004).contains(&computed[2].1), "{csv}");
}
