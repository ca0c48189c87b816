//! The steady state of the model core under the Kloss drive (docs/model.md, "Measurements"): the
//! reference that the Python co-simulation of the FMU must reach. This test keeps
//! `tests/python/data/steady_core.csv` equal to what the core computes.

use screen_model::{Inputs, Params, Settings, Simulator};
use std::f64::consts::TAU;
use std::path::PathBuf;

const H: f64 = 1e-3;
const END: f64 = 12.0;
const WINDOW: f64 = 2.0;

/// The Kloss characteristic of docs/model.md with its defaults (negative drive sense).
fn kloss(omega: f64) -> f64 {
    drives::Kloss::default().moment(omega)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

/// The median over complete vibrator revolutions of half the peak-to-peak of `q`, each
/// revolution with the line through its end values removed (the slow drift).
fn amplitude(phi: &[f64], t: &[f64], q: &[f64]) -> f64 {
    let turn: Vec<f64> = phi.iter().map(|p| (p / TAU).floor()).collect();
    let starts: Vec<usize> = (1..phi.len()).filter(|&i| turn[i] != turn[i - 1]).collect();
    let halves = starts.windows(2).map(|w| {
        let (a, b) = (w[0], w[1]);
        let slope = (q[b] - q[a]) / (t[b] - t[a]);
        let detrended = (a..=b).map(|i| q[i] - q[a] - slope * (t[i] - t[a]));
        let (lo, hi) = detrended.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), d| (lo.min(d), hi.max(d)));
        (hi - lo) / 2.0
    });
    median(halves.collect())
}

fn reference_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/python/data/steady_core.csv")
}

#[test]
fn the_reference_is_the_cores_steady_state() {
    let mut core = Simulator::new(Params::throw_3_2(), Settings::default()).unwrap();
    let (mut t, mut phi, mut x, mut y, mut omega) = (vec![], vec![], vec![], vec![], vec![]);
    let steps = (END / H).round() as usize;
    for n in 1..=steps {
        core.step(H, &Inputs { m: kloss(core.outputs().omega), ..Inputs::default() }).unwrap();
        if n as f64 * H >= END - WINDOW - 1e-9 {
            let o = core.outputs();
            t.push(n as f64 * H);
            phi.push(o.phi);
            x.push(o.x);
            y.push(o.y);
            omega.push(o.omega);
        }
    }
    let computed = [
        ("omega", omega.iter().sum::<f64>() / omega.len() as f64),
        ("A_x", amplitude(&phi, &t, &x)),
        ("A_y", amplitude(&phi, &t, &y)),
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
