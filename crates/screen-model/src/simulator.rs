//! The simulator: the machine's state, its modes and an integrator, advanced step by step
//! with the inputs a co-simulation master sends.

use crate::integrate::{Dopri5, Failure, Rk4, Stats, StepMemory};
use crate::measure::running::{Measured, Measures, Running, SAMPLE};
use crate::model::Model;
use crate::modes::{Modes, NG};
use crate::outputs::Outputs;
use crate::params::{ParamError, Params};
use crate::rest::rest_state;
use crate::rhs::{evaluate, Form};
use crate::settings::{Method, Settings};
use crate::state::*;
use crate::switching::modes_from_rates;
use crate::system::{error_scale, Driven, Excitation, Given, ScreenSystem};

/// A machine that cannot be simulated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// A parameter or setting out of its range.
    #[error(transparent)]
    Param(ParamError),
    /// Parameters within their ranges whose rest state is not finite (absurd magnitudes).
    #[error("the parameters give no finite rest state (absurd magnitudes?)")]
    NoRestState,
}

/// A step that could not be taken; the simulator is left as it was before it.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StepError {
    #[error("step size {h} s is not positive and finite")]
    BadStep { h: f64 },
    #[error(
        "inputs are not finite: M = {}, Q_x = {}, Q_y = {} (rates {}, {}, {})",
        .inputs.m, .inputs.q_x, .inputs.q_y, .inputs.m_rate, .inputs.q_x_rate, .inputs.q_y_rate
    )]
    BadInputs { inputs: Inputs },
    #[error("step from t = {t} s: {failure}")]
    Integration { t: f64, failure: Failure },
}

#[derive(Clone, Debug)]
enum Integrator {
    Events(Box<Dopri5<N, NG>>),
    Rk4(Box<Rk4<N, NG>>),
}

impl Integrator {
    fn new(s: &Settings) -> Self {
        match s.method {
            Method::Events => Integrator::Events(Box::new(Dopri5::new(s.tolerance, s.max_step))),
            Method::Rk4 => Integrator::Rk4(Box::new(Rk4::new(s.rk4_step))),
        }
    }

    fn stats(&self) -> Stats {
        match self {
            Integrator::Events(i) => i.stats,
            Integrator::Rk4(i) => i.stats,
        }
    }
}

/// What a step changes: kept to restore it when the step fails, and read from snapshots.
#[derive(Clone, Copy)]
pub(crate) struct Checkpoint {
    pub t: f64,
    pub y: State,
    pub modes: Modes,
    /// The step the event integrator proposes next, and the steps it remembers.
    pub h: f64,
    pub memory: StepMemory,
    pub stats: Stats,
}

#[derive(Clone, Debug)]
pub struct Simulator {
    pub(crate) model: Model,
    pub(crate) settings: Settings,
    pub(crate) t: f64,
    pub(crate) y: State,
    pub(crate) modes: Modes,
    pub(crate) inputs: Inputs,
    integrator: Integrator,
    scale: State,
    pub(crate) measures: Running,
}

impl Simulator {
    /// A machine at its rest state at `t = 0`.
    pub fn new(params: Params, settings: Settings) -> Result<Self, ModelError> {
        settings.validate().map_err(ModelError::Param)?;
        let model = Model::new(params).map_err(ModelError::Param)?;
        let (y, modes) = rest_state(&model);
        let measures = Box::new(Measures::new(&y, settings.t_since));
        let sim = Simulator {
            model,
            settings,
            t: 0.0,
            y,
            modes,
            inputs: Inputs::default(),
            integrator: Integrator::new(&settings),
            scale: error_scale(),
            measures: Running::new(measures),
        };
        if !sim.is_finite() {
            return Err(ModelError::NoRestState);
        }
        Ok(sim)
    }

    /// The same machine in the same state, continued with other integration settings.
    pub fn with_settings(&self, settings: Settings) -> Result<Self, ModelError> {
        settings.validate().map_err(ModelError::Param)?;
        let c = Checkpoint { h: settings.max_step.min(1e-4), stats: Stats::default(), ..self.checkpoint() };
        let measures = Box::new(*self.measures.committed());
        Ok(Simulator::rebuild(self.model.clone(), settings, self.inputs, &c, measures))
    }

    pub fn params(&self) -> &Params {
        &self.model.p
    }

    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    pub fn time(&self) -> f64 {
        self.t
    }

    /// The integrated vector: the 48 states and the energy accounts.
    pub fn state(&self) -> &State {
        &self.y
    }

    /// Replaces the state (for tests and studies that start elsewhere than at rest): the modes
    /// follow its rates, and the next step checks their forces. The running measures go on
    /// (their deviations from the rest state the simulator was built at).
    pub fn set_state(&mut self, y: State) {
        self.y = y;
        modes_from_rates(&self.model, &self.y, &mut self.modes);
    }

    pub fn modes(&self) -> &Modes {
        &self.modes
    }

    pub fn stats(&self) -> Stats {
        self.integrator.stats()
    }

    /// Takes the present state into the running maxima: the instant of a communication point,
    /// which lies between the measures' samples where the step is not a multiple of theirs.
    pub fn bound_maxima(&mut self) {
        self.measures.bound(self.t, &self.y);
    }

    /// The running measures at the last instant of their sampling grid (every
    /// [`SAMPLE`](crate::measure::running::SAMPLE) s).
    pub fn measures(&self) -> Measured {
        self.measures.committed().read()
    }

    /// Moves the running measures' `t_since` in place to a time after the current one (else
    /// an error, and nothing changes): the run goes on as if it had had that value from the start.
    pub fn set_t_since(&mut self, t_since: f64) -> Result<(), ParamError> {
        let settings = Settings { t_since, ..self.settings };
        settings.validate()?;
        if !(t_since > self.t && self.measures.set_t_since(t_since)) {
            return Err(ParamError {
                name: "t_since",
                value: t_since,
                reason: "must lie after the current time".into(),
            });
        }
        self.settings = settings;
        Ok(())
    }

    /// Advances by `h` with `inputs` starting at their values and changing at their rates.
    /// On error nothing changes.
    pub fn step(&mut self, h: f64, inputs: &Inputs) -> Result<(), StepError> {
        if !inputs.is_finite() {
            return Err(StepError::BadInputs { inputs: *inputs });
        }
        self.advance(h, Given { inputs: *inputs, t0: self.t })?;
        let end = inputs.at(h);
        self.inputs = Inputs { m: end.m, q_x: end.q_x, q_y: end.q_y, ..*inputs };
        Ok(())
    }

    /// Advances by `h` with the drive moment `M = drive(t, phid)` evaluated within the
    /// integrator: a drive and the machine integrated as one system.
    pub fn step_driven<F: Fn(f64, f64) -> f64>(&mut self, h: f64, drive: F) -> Result<(), StepError> {
        self.advance(h, Driven(&drive))?;
        self.inputs = Inputs::held(drive(self.t, self.y[PHI + RATE]));
        Ok(())
    }

    fn advance<E: Excitation>(&mut self, h: f64, excitation: E) -> Result<(), StepError> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(StepError::BadStep { h });
        }
        let saved = self.checkpoint();
        let t_end = self.t + h;
        let sys = ScreenSystem { model: &self.model, law_form: self.settings.law_form, excitation, scale: &self.scale };
        let (t, y, modes, measures) = (&mut self.t, &mut self.y, &mut self.modes, &mut self.measures);
        let result = match &mut self.integrator {
            Integrator::Events(i) => {
                i.advance(&sys, t, y, modes, t_end, &mut |dense, t0, h, end| measures.observe(dense, t0, h, end))
            }
            // The fixed-step method stops at every instant of the sampling grid.
            Integrator::Rk4(i) => {
                let mut result = Ok(());
                while *t < t_end && result.is_ok() {
                    let next = measures.next_time();
                    let on_grid = next <= t_end + 1e-9 * SAMPLE;
                    result = i.advance(&sys, t, y, modes, if on_grid { next.min(t_end) } else { t_end });
                    if on_grid && result.is_ok() {
                        measures.push(y);
                    }
                }
                result
            }
        };
        match result {
            Ok(()) => {
                self.measures.commit();
                Ok(())
            }
            Err(failure) => {
                self.restore(&saved);
                self.measures.roll_back();
                Err(StepError::Integration { t: saved.t, failure })
            }
        }
    }

    /// The state and every output are finite.
    pub(crate) fn is_finite(&self) -> bool {
        let o = self.outputs();
        let values = [o.energy, o.s1, o.s2, o.bearing_load, o.sieve_force];
        self.y.iter().chain(values.iter()).all(|v| v.is_finite())
    }

    /// Sets the inputs the outputs are computed with, as an importer does between steps.
    pub fn set_inputs(&mut self, inputs: &Inputs) {
        self.inputs = *inputs;
    }

    /// The outputs at the current state, with the inputs as they stand at the end of the
    /// last step or as last set.
    pub fn outputs(&self) -> Outputs {
        let (mut dy, mut g) = ([0.0; N], [0.0; NG]);
        let form = Form::of(self.settings.law_form, &self.modes);
        let forces = evaluate(&self.model, &self.y, form, &self.inputs.at(0.0), &mut dy, &mut g);
        Outputs::new(&self.model, &self.y, &dy, &forces)
    }

    pub(crate) fn checkpoint(&self) -> Checkpoint {
        let (h, memory, stats) = match &self.integrator {
            Integrator::Events(i) => (i.h, i.memory, i.stats),
            Integrator::Rk4(i) => (i.step, StepMemory::default(), i.stats),
        };
        Checkpoint { t: self.t, y: self.y, modes: self.modes, h, memory, stats }
    }

    fn restore(&mut self, c: &Checkpoint) {
        self.t = c.t;
        self.y = c.y;
        self.modes = c.modes;
        match &mut self.integrator {
            Integrator::Events(i) => {
                i.h = c.h;
                i.memory = c.memory;
                i.stats = c.stats;
            }
            Integrator::Rk4(i) => i.stats = c.stats,
        }
    }

    pub(crate) fn rebuild(
        model: Model,
        settings: Settings,
        inputs: Inputs,
        c: &Checkpoint,
        measures: Box<Measures>,
    ) -> Self {
        let mut sim = Simulator {
            model,
            settings,
            t: c.t,
            y: c.y,
            modes: c.modes,
            inputs,
            integrator: Integrator::new(&settings),
            scale: error_scale(),
            measures: Running::new(measures),
        };
        sim.restore(c);
        sim
    }
}
