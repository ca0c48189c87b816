//! The running measures do not depend on the communication step: read after steps of 1, 5 and
//! 10 ms they agree with each other and with the batch measures of docs/model.md
//! ("Measurements") taken from the same run sampled every 0.5 ms.

mod common;

use common::kloss;
use screen_model::measure::running::{Measured, SAMPLE};
use screen_model::measure::{amplitude_per_revolution, Sample};
use screen_model::state::*;
use screen_model::{Params, Settings, Simulator};

/// Kloss start-up from rest to `T_END`; the second maxima count from `T_SINCE`.
const T_END: f64 = 10.0;
const T_SINCE: f64 = 5.0;
/// The batch measures' sampling interval, s.
const BATCH_SAMPLE: f64 = 5e-4;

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
    let dt = BATCH_SAMPLE;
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

/// The measures by name: the steady ones, then the maxima since the start and since `T_SINCE`.
fn figures(m: &Measured) -> Vec<(String, f64)> {
    let steady = [("A_x", m.a_x), ("A_y", m.a_y), ("omega", m.omega), ("v_transport", m.v_transport)];
    let maxima = |suffix: &str, values: [f64; 3]| {
        let names = ["x", "y", "alpha"].map(|q| format!("{q}_{suffix}"));
        names.into_iter().zip(values).collect::<Vec<_>>()
    };
    let steady = steady.into_iter().map(|(name, v)| (name.to_string(), v));
    steady.chain(maxima("max", m.max)).chain(maxima("max_since", m.max_since)).collect()
}

/// Both sample the same motion, the running measures every `SAMPLE` (0.25 ms) on the dense
/// output, the batch every 0.5 ms at the communication points: a peak of an oscillation at
/// `omega` falls at most half an interval `dt` from a sample, so a sampled extremum and the
/// amplitude (half the peak-to-peak) are low by at most `(omega·dt)²/8` of the amplitude.
/// The two grids together allow `((omega·0.5 ms)² + (omega·0.25 ms)²)/8` = 4.2e-4 at the
/// steady 104 rad/s, relative; the means (speed, transport) and the start-up maxima (the slow
/// suspension modes) lie well inside it (measured: 2.2e-4 for `A_y`, 6e-5 and less for the
/// others; `cargo test --release -p screen-model --test running_measures -- --nocapture`).
#[test]
fn measures_read_at_any_step_agree_with_a_finely_sampled_run() {
    let reference = sampled();
    assert!(reference.a_x > 1e-3 && reference.max[1] > reference.max_since[1], "{reference:?}");
    let omega = reference.omega.abs();
    let tolerance = ((omega * BATCH_SAMPLE).powi(2) + (omega * SAMPLE).powi(2)) / 8.0;
    for h in [1e-3, 5e-3, 1e-2] {
        let read = read_at_step(h);
        for ((name, value), (_, expected)) in figures(&read).into_iter().zip(figures(&reference)) {
            let error = (value / expected - 1.0).abs();
            eprintln!(
                "h = {h}: {name} = {value:.6e} against {expected:.6e} ({:+.3} %)",
                100.0 * (value / expected - 1.0)
            );
            assert!(error < tolerance, "h = {h}: {name} = {value} against {expected} (allowed {tolerance:.1e})");
        }
    }
}
