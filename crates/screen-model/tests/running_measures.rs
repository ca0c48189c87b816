//! The running measures do not depend on the communication step: read after steps of 1, 5 and
//! 10 ms they agree with each other and with the batch measures of docs/model.md ("Measurements") taken from the same run sampled every 0.5 ms.

mod common;

use common::kloss;
use screen_model::measure::running::Measured;
use screen_model::measure::{amplitude_per_revolution, Sample};
use screen_model::state::*;
use screen_model::{Params, Settings, Simulator};

/// Kloss start-up from rest to `T_END`; the second maxima count from `T_SINCE`.
const T_END: f64 = 10.0;
const T_SINCE: f64 = 5.0;
const TOLERANCE: f64 = 5e-3;

fn simulator() -> Simulator {
    Simulator::new(Params::throw_3_2(), Settings { t_since: T_SINCE, ..Settings::default() }).unwrap()
}

/// The measures read after stepping to `T_END` in steps of `h`.
fn read_at_step(h: f64) -> Measured {
    let mut sim = simulator();
    for _ in 0..(T_END / h).round() as usize {
        sim.step_driven(h, |_, omega| kloss(omega)).unwrap();
    }
    sim.measures()
}

fn feed(y: &State) -> f64 {
    (0..LAYERS).map(|i| y[x_layer(i)]).sum::<f64>() / LAYERS as f64
}

/// The batch measures of the same run sampled every 0.5 ms.
fn sampled() -> Measured {
    let dt = 5e-4;
    let mut sim = simulator();
    let rest = *sim.state();
    let mut states = vec![(0.0, rest)];
    for k in 1..=(T_END / dt).round() as usize {
        sim.step_driven(dt, |_, omega| kloss(omega)).unwrap();
        states.push((k as f64 * dt, *sim.state()));
    }
    let window: Vec<&(f64, State)> = states.iter().filter(|(t, _)| *t >= T_END - 2.0 - 1e-9).collect();
    let samples: Vec<Sample> =
        window.iter().map(|(t, y)| Sample { t: *t, x: y[X], y: y[Y], phi: y[PHI], ..Default::default() }).collect();
    let (first, last) = (&window[0].1, &window[window.len() - 1].1);
    let maxima = |from: f64| {
        let mut m = [0.0f64; 3];
        for (t, y) in states.iter().filter(|(t, _)| *t >= from - 1e-9) {
            let _ = t;
            for (i, k) in [X, Y, ALPHA].into_iter().enumerate() {
                m[i] = m[i].max((y[k] - rest[k]).abs());
            }
        }
        m
    };
    Measured {
        a_x: amplitude_per_revolution(&samples, |s| s.x),
        a_y: amplitude_per_revolution(&samples, |s| s.y),
        omega: (last[PHI] - first[PHI]) / 2.0,
        v_transport: (feed(last) - feed(first)) / 2.0,
        max: maxima(0.0),
        max_since: maxima(T_SINCE),
        ..Default::default()
    }
}

fn figures(m: &Measured) -> [(&'static str, f64); 10] {
    [
        ("A_x", m.a_x),
        ("A_y", m.a_y),
        ("omega", m.omega),
        ("v_transport", m.v_transport),
        ("x_max", m.max[0]),
        ("y_max", m.max[1]),
        ("alpha_max", m.max[2]),
        ("x_max_since", m.max_since[0]),
        ("y_max_since", m.max_since[1]),
        ("alpha_max_since", m.max_since[2]),
    ]
}

#[test]
fn measures_read_at_any_step_agree_with_a_finely_sampled_run() {
    let reference = sampled();
    assert!(reference.a_x > 1e-3 && reference.max[1] > reference.max_since[1], "{reference:?}");
    for h in [1e-3, 5e-3, 1e-2] {
        let read = read_at_step(h);
        for ((name, value), (_, expected)) in figures(&read).into_iter().zip(figures(&reference)) {
            let error = (value / expected - 1.0).abs();
            eprintln!(
                "h = {h}: {name} = {value:.6e} against {expected:.6e} ({:+.3} %)",
                100.0 * (value / expected - 1.0)
            );
            assert!(error < TOLERANCE, "h = {h}: {name} = {value} against {expected}");
        }
    }
}
