//! `fmi2GetRealOutputDerivatives`: the first derivatives of the coupling outputs are the
//! models' own (the screen's `d omega/dt` from its accelerations, the motor's `dM/dt` from its
//! state derivatives), so that a master can extrapolate the coupling over a larger step; any
//! other request is an error naming its cause.

mod common;

use common::*;

fn derivative(i: &Instance, vr: u32, order: i32) -> (Status, f64) {
    let mut value = f64::NAN;
    // SAFETY: one value reference, one order, one value.
    let status = unsafe { (i.api().fmi2GetRealOutputDerivatives)(i.c, &vr, 1, &order, &mut value) };
    (status, value)
}

fn assert_error(i: &Instance, status: Status, expected: &str) {
    assert_eq!(status, ERROR, "expected an error {expected:?}");
    assert!(i.errors().iter().any(|e| e.contains(expected)), "expected {expected:?} in {:?}", i.errors());
}

/// The derivative of `output` against its difference quotient over a short step with the
/// input held at `input`.
fn against_difference_quotient(fmu: &Fmu, input: (&str, f64), output: &str, settle: f64) {
    let i = fmu.initialized("derivative");
    let (u, y) = (fmu.vr(input.0), fmu.vr(output));
    assert_eq!(i.set_real(&[u], &[input.1]), OK);
    let steps = (settle / 1e-3).round() as usize;
    for k in 0..steps {
        assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), OK, "{:?}", i.errors());
    }
    let (status, rate) = derivative(&i, y, 1);
    assert_eq!(status, OK, "{:?}", i.errors());
    let dt = 1e-6;
    let before = i.reals(&[y])[0];
    assert_eq!(i.do_step(settle, dt), OK);
    let quotient = (i.reals(&[y])[0] - before) / dt;
    assert!((rate - quotient).abs() < 1e-3 * quotient.abs(), "{output}: {rate} against {quotient}");
}

#[test]
fn the_coupling_derivatives_are_the_slopes_of_the_outputs() {
    against_difference_quotient(&Fmu::load("SuspendedScreen"), ("M", -30.0), "omega", 0.2);
    // The dq motor's moment in its start-up transient, at a held speed.
    against_difference_quotient(&Fmu::load("InductionMotor"), ("omega", -20.0), "M", 0.03);
}

#[test]
fn inputs_and_higher_orders_are_refused() {
    for_each_fmu(|fmu, subject| {
        let i = fmu.initialized("refused");
        assert_error(&i, derivative(&i, fmu.vr(subject.input), 1).0, "is not a Real output");
        assert_error(&i, derivative(&i, fmu.vr(subject.output), 2).0, "maxOutputDerivativeOrder=\"1\"");
    });
    let motor = Fmu::load("InductionMotor");
    let i = motor.initialized("no rate");
    assert_error(&i, derivative(&i, motor.vr("P_el"), 1).0, "no output derivative");
}
