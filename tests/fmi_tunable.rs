//! The tunable parameters of each FMU's modelDescription (times of its run: the screen's
//! `t_since`, the motor's `t_off`): set during a run, also after restoring an FMU state, they
//! give at every communication point bit for bit what a run with that value from the start
//! gives; set at or before the current time they are refused with fmi2Error and a message, and
//! the instance goes on unchanged.

mod common;

use common::*;
use fmi::schema::fmi2::Variability;
use fmi::traits::FmiImport;

const H: f64 = 2e-3;
const STEPS: usize = 500;
/// The value of the run, and a later one a run starts with before it is moved there.
const VALUE: f64 = 0.5;
const LATER: f64 = 0.8;
/// Where the value is moved (before VALUE), and how far a run goes before it is taken back there.
const MOVED_AT: usize = 150;
const BEYOND: usize = 450;

/// The names of the FMU's tunable parameters (at least one).
fn tunables(fmu: &Fmu) -> Vec<String> {
    let md = fmu.import.model_description();
    let names: Vec<String> = md
        .get_model_variables()
        .filter(|v| v.variability == Some(Variability::Tunable))
        .map(|v| v.name.clone())
        .collect();
    assert!(!names.is_empty(), "{} declares no tunable parameter", fmu.model_identifier);
    names
}

/// Runs `test` for each tunable parameter of each FMU.
fn for_each_tunable(test: impl Fn(&Fmu, &Subject, &str)) {
    for_each_fmu(|fmu, s| tunables(fmu).iter().for_each(|name| test(fmu, s, name)));
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter().map(|r| r.iter().map(|x| x.to_bits()).collect()).collect()
}

/// An instance with the tunable time at `value` from the start, initialized and driven by the
/// subject's first moving input.
fn started<'a>(fmu: &'a Fmu, s: &Subject, name: &str, value: f64) -> Instance<'a> {
    let i = fmu.instantiate("tunable");
    assert_eq!(i.set_real(&[fmu.vr(name)], &[value]), OK);
    assert_eq!(i.setup_experiment(0.0, None), OK);
    assert_eq!(i.enter_initialization_mode(), OK);
    assert_eq!(i.exit_initialization_mode(), OK, "{:?}", i.errors());
    assert_eq!(i.set_real(&[fmu.vr(s.input)], &[s.input_value(0)]), OK);
    i
}

/// Steps `from` to `to` (step indices), the outputs after each step.
fn run(i: &Instance, from: usize, to: usize) -> Vec<Vec<f64>> {
    i.run(from as f64 * H, H, to - from, &i.fmu.outputs())
}

fn tune(i: &Instance, name: &str, value: f64) -> Status {
    i.set_real(&[i.fmu.vr(name)], &[value])
}

#[test]
fn a_time_moved_during_the_run_is_as_if_set_from_the_start() {
    for_each_tunable(|fmu, s, name| {
        let reference = run(&started(fmu, s, name, VALUE), 0, STEPS);
        let later = run(&started(fmu, s, name, LATER), 0, STEPS);
        let first_difference = reference.iter().zip(&later).position(|(a, b)| a != b);
        let moved = (VALUE / H).round() as usize;
        assert!(first_difference.is_some_and(|k| k + 1 >= moved), "{name} shows from {VALUE} s on");

        let i = started(fmu, s, name, LATER);
        let mut rows = run(&i, 0, MOVED_AT);
        assert_eq!(tune(&i, name, VALUE), OK, "{:?}", i.errors());
        assert_eq!(i.get_real(&[fmu.vr(name)]).1, [VALUE], "reads back");
        rows.extend(run(&i, MOVED_AT, STEPS));
        assert_eq!(bits(&rows), bits(&reference), "moved at step {MOVED_AT}");
    });
}

#[test]
fn a_time_set_after_restoring_a_state_takes_effect() {
    for_each_tunable(|fmu, s, name| {
        let reference = run(&started(fmu, s, name, VALUE), 0, STEPS);
        let i = started(fmu, s, name, LATER);
        let mut rows = run(&i, 0, MOVED_AT);
        let (status, state) = i.get_state();
        assert_eq!(status, OK);
        // Past both times with the later one, then back: the state brings back LATER, and the
        // value set after it replaces that.
        run(&i, MOVED_AT, BEYOND);
        assert_eq!(tune(&i, name, VALUE), ERROR, "behind the run by now");
        assert_eq!(i.set_state(state), OK, "{:?}", i.errors());
        assert_eq!(i.get_real(&[fmu.vr(name)]).1, [LATER], "the state's own value");
        assert_eq!(tune(&i, name, VALUE), OK, "{:?}", i.errors());
        rows.extend(run(&i, MOVED_AT, STEPS));
        assert_eq!(bits(&rows), bits(&reference));
    });
}

#[test]
fn a_time_at_or_before_the_current_one_is_refused_and_the_run_goes_on() {
    for_each_tunable(|fmu, s, name| {
        let reference = run(&started(fmu, s, name, VALUE), 0, STEPS);
        let i = started(fmu, s, name, VALUE);
        let at = 2 * MOVED_AT;
        let mut rows = run(&i, 0, at);
        let now = at as f64 * H;
        for refused in [VALUE, now, now - H] {
            i.clear_messages();
            assert_eq!(tune(&i, name, refused), ERROR, "{name} = {refused} at {now} s");
            let expected = format!("fmi2SetReal: {name} = {refused} s is not after the current time ");
            let errors = i.errors();
            assert!(errors.iter().any(|e| e.starts_with(&expected)), "{expected:?} in {errors:?}");
        }
        assert_eq!(i.get_real(&[fmu.vr(name)]).1, [VALUE], "unchanged");
        rows.extend(run(&i, at, STEPS));
        assert_eq!(bits(&rows), bits(&reference), "the refused sets changed nothing");
    });
}
