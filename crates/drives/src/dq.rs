//! The fifth-order induction-machine model in the stationary (αβ) frame, docs/model.md,
//! "Drives": the flux linkages of the stator and of each rotor circuit are the states; the
//! shaft speed `omega` is an input. One model for the single and the double cage
//! ([`Circuit`]): they differ only in their rotor circuits.
//!
//! Amplitude-invariant αβ quantities: a balanced phase current of amplitude `Î` is a vector of
//! length `Î`, so powers and moments carry the factor 3/2.
//!
//! `dψ_s/dt = v_s − R_s·i_s`, `dψ_rk/dt = −R_rk·i_rk + j·p·omega·ψ_rk`,
//! `ψ_w = L_σw·i_w + L_m·Σ i`, `M = (3/2)·p·(ψ_s × i_s)`.

use crate::circuit::{self, Circuit};
use crate::rk4::rk4_step;
use crate::{DoubleCage, Machine, Mains, ParamError, Phase, Program};

/// Index of `ψ_sα`, stator flux linkage, α component, in the state, V·s.
pub const PSI_S_ALPHA: usize = 0;
/// Index of `ψ_sβ`, stator flux linkage, β component, V·s.
pub const PSI_S_BETA: usize = 1;
/// Index of `ψ_rα`, (first) rotor flux linkage referred to the stator, α component, V·s.
pub const PSI_R_ALPHA: usize = 2;
/// Index of `ψ_rβ`, (first) rotor flux linkage referred to the stator, β component, V·s.
pub const PSI_R_BETA: usize = 3;

/// Sub-steps satisfy `h·(electrical rate + omega_e + p·|omega|) ≤ SUB_STEP_SCALE`: the sum
/// bounds the electrical eigenvalues' modulus (README, "Sub-steps"); RK4 is stable to about
/// 2.8 there, and 0.3 keeps the error of the 50 Hz steady state below 1e-4.
pub const SUB_STEP_SCALE: f64 = 0.3;

/// The outputs of the drive at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// `M`: electromagnetic moment on the shaft, N·m.
    pub m: f64,
    /// `I_s = |i_s|/√2`: stator current, A rms (of a balanced phase current; during DC
    /// injection the line current is `√2·I_s`).
    pub i_s: f64,
    /// `P_el = (3/2)·v_s·i_s`: electrical power drawn from the supply, W.
    pub p_el: f64,
}

/// The dq induction motor: circuit constants, supply, program and the `N` flux linkages.
#[derive(Clone, Debug, PartialEq)]
pub struct Dq<C, const N: usize> {
    machine: C,
    mains: Mains,
    program: Program,
    psi: [f64; N],
}

/// The single-cage motor: four flux states.
pub type InductionMotor = Dq<Machine, 4>;
/// The double-cage motor: six flux states (`double_cage::PSI_R2_ALPHA`, `…_BETA` last).
pub type DoubleCageMotor = Dq<DoubleCage, 6>;

impl<C: Circuit<N>, const N: usize> Dq<C, N> {
    /// A de-energised motor (all fluxes zero) after checking every parameter.
    pub fn new(machine: C, mains: Mains, program: Program) -> Result<Self, ParamError> {
        machine.validate()?;
        mains.validate()?;
        program.validate()?;
        Ok(Dq { machine, mains, program, psi: [0.0; N] })
    }

    /// The circuit constants.
    pub fn machine(&self) -> &C {
        &self.machine
    }

    /// The mains.
    pub fn mains(&self) -> &Mains {
        &self.mains
    }

    /// The supply program.
    pub fn program(&self) -> &Program {
        &self.program
    }

    /// The supply program, to move its tunable switch-off.
    pub fn program_mut(&mut self) -> &mut Program {
        &mut self.program
    }

    /// The state `[ψ_sα, ψ_sβ, ψ_rα, ψ_rβ, …]`, V·s (an FMU snapshot).
    pub fn state(&self) -> [f64; N] {
        self.psi
    }

    /// The state as a slice (for a snapshot of any circuit).
    pub fn fluxes(&self) -> &[f64] {
        &self.psi
    }

    /// Restores a state taken by [`state`](Self::state).
    pub fn set_state(&mut self, psi: [f64; N]) {
        self.psi = psi;
    }

    /// The winding currents of state `x` with the stator connected, A (same layout).
    pub fn currents(&self, x: &[f64; N]) -> [f64; N] {
        circuit::currents(&self.machine, x, 0)
    }

    /// The stator voltage vector for `phase`, or `None` when the stator is disconnected, V.
    pub fn stator_voltage(&self, phase: Phase) -> Option<[f64; 2]> {
        match phase {
            Phase::Off => None,
            Phase::Ac { amplitude, electrical_time, .. } => {
                let theta = self.mains.sense.sign() * self.mains.omega_e() * electrical_time;
                let v = amplitude * self.mains.v_hat();
                Some([v * theta.cos(), v * theta.sin()])
            }
            // Terminal a against b and c joined: v_a = (2/3)·U_dc, v_b = v_c = −U_dc/3.
            Phase::Dc { u_dc } => Some([2.0 / 3.0 * u_dc, 0.0]),
        }
    }

    /// `dx/dt` at time `t`, state `x` and shaft speed `omega` (rad/s), written into `out`.
    pub fn derivatives(&self, t: f64, x: &[f64; N], omega: f64, out: &mut [f64; N]) {
        self.rates(self.program.phase(t), x, omega, out);
    }

    /// `dx/dt` under `phase` (for an integrator that cuts its steps at the switching instants
    /// and holds each segment's regime, see [`Program::phase_in_segment`]).
    pub fn rates(&self, phase: Phase, x: &[f64; N], omega: f64, out: &mut [f64; N]) {
        let m = &self.machine;
        let omega_r = m.pole_pairs() * omega;
        let v_s = self.stator_voltage(phase);
        // Open stator: i_s = 0, the rotor circuits alone carry the main field.
        let first = if v_s.is_some() { 0 } else { 1 };
        let i = circuit::currents(m, x, first);
        for w in 1..N / 2 {
            let (a, b) = (2 * w, 2 * w + 1);
            out[a] = -m.resistance(w) * i[a] - omega_r * x[b];
            out[b] = -m.resistance(w) * i[b] + omega_r * x[a];
        }
        let [a, b] = match v_s {
            Some(v) => [v[0] - m.resistance(0) * i[PSI_S_ALPHA], v[1] - m.resistance(0) * i[PSI_S_BETA]],
            // ψ_s = ψ_m on the open-stator manifold, and ψ_m is linear in the rotor fluxes.
            None => circuit::magnetising_flux(m, out, 1),
        };
        out[PSI_S_ALPHA] = a;
        out[PSI_S_BETA] = b;
    }

    /// `M = (3/2)·p·(ψ_sα·i_sβ − ψ_sβ·i_sα)` of state `x`, N·m.
    pub fn moment(&self, x: &[f64; N]) -> f64 {
        let i = self.currents(x);
        1.5 * self.machine.pole_pairs() * (x[PSI_S_ALPHA] * i[PSI_S_BETA] - x[PSI_S_BETA] * i[PSI_S_ALPHA])
    }

    /// `dM/dt` of the present state at time `t` and shaft speed `omega`, from the state's
    /// derivatives (the currents are linear in the fluxes), N·m/s; 0 with the stator open.
    pub fn moment_rate(&self, t: f64, omega: f64) -> f64 {
        if self.stator_voltage(self.program.phase(t)).is_none() {
            return 0.0;
        }
        let mut rate = [0.0; N];
        self.derivatives(t, &self.psi, omega, &mut rate);
        let (x, dx) = (&self.psi, &rate);
        let (i, di) = (self.currents(x), self.currents(dx));
        let (a, b) = (PSI_S_ALPHA, PSI_S_BETA);
        1.5 * self.machine.pole_pairs() * (dx[a] * i[b] + x[a] * di[b] - dx[b] * i[a] - x[b] * di[a])
    }

    /// Moment, current and electrical power of the present state at time `t`.
    pub fn outputs(&self, t: f64) -> Outputs {
        let Some(v) = self.stator_voltage(self.program.phase(t)) else {
            return Outputs::default();
        };
        let i = self.currents(&self.psi);
        let i_s = [i[PSI_S_ALPHA], i[PSI_S_BETA]];
        Outputs {
            m: self.moment(&self.psi),
            i_s: i_s[0].hypot(i_s[1]) / std::f64::consts::SQRT_2,
            p_el: 1.5 * (v[0] * i_s[0] + v[1] * i_s[1]),
        }
    }

    /// The longest sub-step at shaft speed `omega`, s (see [`SUB_STEP_SCALE`]).
    pub fn max_sub_step(&self, omega: f64) -> f64 {
        let m = &self.machine;
        SUB_STEP_SCALE / (circuit::electrical_rate(m) + self.mains.omega_e() + m.pole_pairs() * omega.abs())
    }

    /// Advances the fluxes from `t` by `h` while the shaft speed goes linearly from
    /// `omega_start` to `omega_end` (equal values hold it). RK4 sub-steps no longer than
    /// [`max_sub_step`](Self::max_sub_step), ending at every switching instant of the program.
    pub fn advance(&mut self, t: f64, h: f64, omega_start: f64, omega_end: f64) {
        let omega_at = |tau: f64| omega_start + (omega_end - omega_start) * ((tau - t) / h);
        let max_step = self.max_sub_step(omega_start.abs().max(omega_end.abs()));
        let mut psi = self.psi;
        self.program.sub_steps(t, h, max_step, |t0, dt, from| {
            let phase = |tau| self.program.phase_in_segment(tau, from);
            if phase(t0) == Phase::Off {
                self.open_stator(&mut psi);
            }
            rk4_step(|tau, x, dx| self.rates(phase(tau), x, omega_at(tau), dx), t0, dt, &mut psi);
        });
        self.psi = psi;
    }

    /// Puts the state on the open-stator manifold `i_s = 0`, `ψ_s = ψ_m` (the instant of
    /// disconnection).
    pub fn open_stator(&self, psi: &mut [f64; N]) {
        let [a, b] = circuit::magnetising_flux(&self.machine, psi, 1);
        psi[PSI_S_ALPHA] = a;
        psi[PSI_S_BETA] = b;
    }
}
