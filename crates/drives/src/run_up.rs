//! The stand-alone motor: the dq model with the rotor's inertia as a fifth state, for runs
//! without the screen (inside the screen the rotor is part of `J_cn`).

use crate::rk4::rk4_step;
use crate::{InductionMotor, Outputs, Phase};

/// Index of `omega`, the shaft speed, in the five-state array, rad/s.
pub const OMEGA: usize = 4;

/// `J·d(omega)/dt = M + M_load(omega)` on top of the four flux equations.
#[derive(Clone, Debug, PartialEq)]
pub struct RunUp {
    motor: InductionMotor,
    /// `J`: moment of inertia on the shaft, kg·m².
    j: f64,
    omega: f64,
}

impl RunUp {
    /// The motor at rest with the inertia `j` (kg·m²; e.g. the rotor's, `Machine::j_r`).
    pub fn new(motor: InductionMotor, j: f64) -> Self {
        RunUp { motor, j, omega: 0.0 }
    }

    /// The motor inside.
    pub fn motor(&self) -> &InductionMotor {
        &self.motor
    }

    /// `omega`: shaft speed, rad/s.
    pub fn omega(&self) -> f64 {
        self.omega
    }

    /// `[ψ_sα, ψ_sβ, ψ_rα, ψ_rβ, omega]` (an FMU snapshot).
    pub fn state(&self) -> [f64; 5] {
        let psi = self.motor.state();
        [psi[0], psi[1], psi[2], psi[3], self.omega]
    }

    /// Restores a state taken by [`state`](Self::state).
    pub fn set_state(&mut self, x: [f64; 5]) {
        self.motor.set_state([x[0], x[1], x[2], x[3]]);
        self.omega = x[OMEGA];
    }

    /// The motor's outputs at time `t`.
    pub fn outputs(&self, t: f64) -> Outputs {
        self.motor.outputs(t)
    }

    /// Advances all five states from `t` by `h`; `load(omega)` is the external moment on the
    /// shaft (negative of a resistance for positive `omega`), N·m.
    pub fn advance(&mut self, t: f64, h: f64, load: impl Fn(f64) -> f64) {
        let motor = &self.motor;
        let program = motor.program();
        // The speed bound of the sub-step: the current speed or synchronous speed, if higher.
        let omega_bound = self.omega.abs().max(motor.mains().omega_e() / motor.machine().pole_pairs());
        let mut x = self.state();
        program.sub_steps(t, h, motor.max_sub_step(omega_bound), |t0, dt, from| {
            let phase = |tau| program.phase_in_segment(tau, from);
            if phase(t0) == Phase::Off {
                let mut psi = [x[0], x[1], x[2], x[3]];
                motor.open_stator(&mut psi);
                x[..4].copy_from_slice(&psi);
            }
            let rates = |tau: f64, x: &[f64; 5], dx: &mut [f64; 5]| {
                let psi = [x[0], x[1], x[2], x[3]];
                let mut dpsi = [0.0; 4];
                let now = phase(tau);
                motor.rates(now, &psi, x[OMEGA], &mut dpsi);
                dx[..4].copy_from_slice(&dpsi);
                let m = if now == Phase::Off { 0.0 } else { motor.moment(&psi) };
                dx[OMEGA] = (m + load(x[OMEGA])) / self.j;
            };
            rk4_step(rates, t0, dt, &mut x);
        });
        self.set_state(x);
    }
}
