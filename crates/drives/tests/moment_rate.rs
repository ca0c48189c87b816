//! The dq models' `dM/dt` from their state derivatives is the slope of their moment along the
//! trajectory: through the start-up transient, in steady running and under DC braking, for the
//! single and the double cage.

use drives::dq::Dq;
use drives::{Circuit, DcBraking, DoubleCage, Machine, Mains, Program, Start};

fn slopes_agree<C: Circuit<N>, const N: usize>(machine: C) {
    let braking = Some(DcBraking { u_dc: 40.0, duration: 1.0 });
    let program = Program { t_on: 0.0, t_off: 0.6, start: Start::DirectOnLine, braking };
    let mut motor = Dq::<C, N>::new(machine, Mains::default(), program).unwrap();
    let (h, dt) = (1e-3, 1e-7);
    let omega = |t: f64| -100.0 * (1.0 - (-t / 0.2f64).exp());
    let mut t = 0.0;
    for checkpoint in [0.013, 0.05, 0.4, 0.7] {
        while t < checkpoint - 1e-12 {
            motor.advance(t, h, omega(t), omega(t + h));
            t += h;
        }
        let rate = motor.moment_rate(t, omega(t));
        let mut ahead = motor.clone();
        ahead.advance(t, dt, omega(t), omega(t + dt));
        let slope = (ahead.outputs(t + dt).m - motor.outputs(t).m) / dt;
        assert!((rate - slope).abs() < 1e-3 * slope.abs().max(100.0), "t = {t}: {rate} against {slope}");
    }
}

#[test]
fn the_moment_rate_is_the_slope_of_the_moment() {
    slopes_agree::<Machine, 4>(Machine::default());
    slopes_agree::<DoubleCage, 6>(DoubleCage::default());
}
