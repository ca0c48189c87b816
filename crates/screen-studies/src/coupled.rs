//! The dq induction motor inside the screen's own integrator: the monolithic reference that
//! shows the error of a co-simulation (no communication step between motor and machine).

use drives::dq::InductionMotor;
use drives::Phase;

use screen_model::integrate::{Dopri5, Failure, Hybrid};
use screen_model::measure::running::{Measured, Measures};
use screen_model::modes::{Modes, NG};
use screen_model::rest::rest_state;
use screen_model::rhs::{evaluate, Form, Motion};
use screen_model::state::*;
use screen_model::switching::resolve;
use screen_model::system::error_scale;
use screen_model::{Model, ModelError, Outputs, Params, Settings, StepError};

/// The screen's vector followed by the motor's four flux linkages.
pub const NC: usize = N + 4;

struct Coupled<'a> {
    model: &'a Model,
    motor: &'a InductionMotor,
    /// Start of the supply segment being integrated: its regime holds to the segment's end.
    segment: f64,
    scale: &'a [f64; NC],
}

impl Coupled<'_> {
    fn phase(&self, t: f64) -> Phase {
        self.motor.program().phase_in_segment(t, self.segment)
    }

    fn split(y: &[f64; NC]) -> (State, [f64; 4]) {
        let mut screen = [0.0; N];
        screen.copy_from_slice(&y[..N]);
        (screen, [y[N], y[N + 1], y[N + 2], y[N + 3]])
    }

    fn load(&self, psi: &[f64; 4]) -> Load {
        Load { m: self.motor.moment(psi), q_x: 0.0, q_y: 0.0 }
    }
}

impl Hybrid<NC, NG> for Coupled<'_> {
    type Modes = Modes;

    fn eval(&self, t: f64, y: &[f64; NC], modes: &Modes, dy: &mut [f64; NC], g: &mut [f64; NG]) {
        let (screen, psi) = Self::split(y);
        let mut d = [0.0; N];
        evaluate(self.model, &screen, Form::Modal(modes), &self.load(&psi), &mut d, g);
        dy[..N].copy_from_slice(&d);
        let mut dpsi = [0.0; 4];
        self.motor.rates(self.phase(t), &psi, y[PHI + RATE], &mut dpsi);
        dy[N..].copy_from_slice(&dpsi);
    }

    fn resolve(
        &self,
        t: f64,
        y: &mut [f64; NC],
        modes: &mut Modes,
        dy: &mut [f64; NC],
        g: &mut [f64; NG],
        known: Option<&[f64; NG]>,
    ) -> Result<u64, Failure> {
        let (mut screen, psi) = Self::split(y);
        let mut d = [0.0; N];
        let resolved = resolve(self.model, t, &mut screen, modes, &self.load(&psi), &mut d, g, known)
            .map_err(|e| Failure::Inconsistent { t: e.t })?;
        y[..N].copy_from_slice(&screen);
        self.eval(t, y, modes, dy, g);
        Ok(resolved.evaluations + 1)
    }

    fn switching_of_state(&self, _: f64, y: &[f64; NC], modes: &Modes, g: &mut [f64; NG]) {
        Motion::of(self.model, coordinates(&Self::split(y).0)).switching(self.model, modes, g);
    }

    fn bounded_by_force(&self, modes: &Modes, mask: &mut [bool; NG]) {
        modes.mark_bounded_by_force(mask);
    }

    fn error_scale(&self) -> &[f64; NC] {
        self.scale
    }
}

/// The machine and the motor integrated together from the machine's rest state.
pub struct CoupledRun {
    model: Model,
    motor: InductionMotor,
    t: f64,
    y: [f64; NC],
    modes: Modes,
    integrator: Box<Dopri5<NC, NG>>,
    scale: [f64; NC],
    measures: Box<Measures>,
}

impl CoupledRun {
    pub fn new(params: Params, settings: Settings, motor: InductionMotor) -> Result<Self, ModelError> {
        settings.validate().map_err(ModelError::Param)?;
        let model = Model::new(params).map_err(ModelError::Param)?;
        let (screen, modes) = rest_state(&model);
        let mut y = [0.0; NC];
        y[..N].copy_from_slice(&screen);
        y[N..].copy_from_slice(&motor.state());
        let mut scale = [0.0; NC];
        scale[..N].copy_from_slice(&error_scale());
        // Flux linkages of about 1 V·s at rated voltage.
        scale[N..].fill(1e-2);
        Ok(CoupledRun {
            model,
            motor,
            t: 0.0,
            y,
            modes,
            integrator: Box::new(Dopri5::new(settings.tolerance, settings.max_step)),
            scale,
            measures: Box::new(Measures::new(&screen, settings.t_since)),
        })
    }

    pub fn time(&self) -> f64 {
        self.t
    }

    /// Advances by `h`, cutting the integration at the supply's switching instants; at a
    /// disconnection the stator current is set to zero.
    pub fn advance(&mut self, h: f64) -> Result<(), StepError> {
        let t_end = self.t + h;
        while self.t < t_end {
            let segment = self.t;
            let stop = self.motor.program().next_switch(segment).min(t_end);
            let sys = Coupled { model: &self.model, motor: &self.motor, segment, scale: &self.scale };
            if sys.phase(segment) == Phase::Off {
                let mut psi = [self.y[N], self.y[N + 1], self.y[N + 2], self.y[N + 3]];
                self.motor.open_stator(&mut psi);
                self.y[N..].copy_from_slice(&psi);
            }
            let measures = &mut self.measures;
            let mut observe = |dense: &Dopri5<NC, NG>, t0, h, end| measures.observe(dense, t0, h, end);
            self.integrator
                .advance(&sys, &mut self.t, &mut self.y, &mut self.modes, stop, &mut observe)
                .map_err(|failure| StepError::Integration { t: segment, failure })?;
        }
        Ok(())
    }

    /// The running measures of the machine, as the simulator's.
    pub fn measures(&self) -> Measured {
        self.measures.read()
    }

    /// The machine's outputs and the motor's moment, N·m.
    pub fn outputs(&self) -> (Outputs, f64) {
        let sys = Coupled { model: &self.model, motor: &self.motor, segment: self.t, scale: &self.scale };
        let (screen, psi) = Coupled::split(&self.y);
        let load = sys.load(&psi);
        let (mut d, mut g) = ([0.0; N], [0.0; NG]);
        let forces = evaluate(&self.model, &screen, Form::Modal(&self.modes), &load, &mut d, &mut g);
        (Outputs::new(&self.model, &screen, &d, &forces), if sys.phase(self.t) == Phase::Off { 0.0 } else { load.m })
    }
}
