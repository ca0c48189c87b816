//! The scenarios of docs/model.md run natively, with the drive inside the integrator: steady
//! state, start-up through resonance and coasting, and the first half-turn.

use screen_model::measure::running::WINDOW_TIME;
use screen_model::measure::throw_coefficient;
use screen_model::{Inputs, ModelError, Outputs, Params, Settings, Simulator, StepError};

use crate::coupled::CoupledRun;

/// A drive's moment at the vibrator speed `omega` while its supply is on, N·m.
pub type Drive<'a> = &'a dyn Fn(f64) -> f64;

#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error(transparent)]
    Step(#[from] StepError),
}

/// Steady operation: amplitudes, speed, throw and transport.
#[derive(Clone, Copy, Debug)]
pub struct Steady {
    /// `A_x`, `A_y`: amplitudes of the body along and normal to the riddle, m.
    pub a_x: f64,
    pub a_y: f64,
    /// Mean vibrator speed over the window, rad/s.
    pub omega: f64,
    /// `k_p`: coefficient of throw.
    pub k_p: f64,
    /// Mean transport velocity of the four layers, positive down the slope, m/s.
    pub v_transport: f64,
    /// Right-hand sides evaluated per simulated second.
    pub rhs_per_second: f64,
    pub events_per_second: f64,
    /// Right-hand sides per simulated second spent locating events.
    pub locating_per_second: f64,
    /// Points of the dense output probed per simulated second to locate events.
    pub probes_per_second: f64,
    /// Steps per simulated second (accepted, and rejected).
    pub steps_per_second: f64,
    pub rejected_per_second: f64,
    /// Wall time per simulated second over the window, s.
    pub wall_per_second: f64,
}

/// Runs `duration` of the drive from rest; measures over the last 2 s (docs/model.md: 12 s, 2 s)
/// with the simulator's running measures, and counts the integrator's work over that window.
pub fn steady(params: Params, settings: Settings, drive: Drive, duration: f64) -> Result<Steady, ScenarioError> {
    let window = WINDOW_TIME;
    let mut sim = Simulator::new(params, settings)?;
    let driven = |_: f64, omega: f64| drive(omega);
    sim.step_driven(duration - window, driven)?;
    let work_before = sim.stats();
    let clock = std::time::Instant::now();
    sim.step_driven(window, driven)?;
    let wall_per_second = clock.elapsed().as_secs_f64() / window;
    let work = sim.stats();
    let m = sim.measures();
    Ok(Steady {
        a_x: m.a_x,
        a_y: m.a_y,
        omega: m.omega,
        k_p: throw_coefficient(m.a_y, m.omega, params.g, params.beta),
        v_transport: m.v_transport,
        rhs_per_second: (work.rhs_evals - work_before.rhs_evals) as f64 / window,
        events_per_second: (work.events - work_before.events) as f64 / window,
        locating_per_second: (work.locating - work_before.locating) as f64 / window,
        probes_per_second: (work.probes - work_before.probes) as f64 / window,
        steps_per_second: (work.steps - work_before.steps) as f64 / window,
        rejected_per_second: (work.rejected - work_before.rejected) as f64 / window,
        wall_per_second,
    })
}

/// Start-up through resonance, switch-off and coasting to the first reversal of the vibrator.
#[derive(Clone, Copy, Debug)]
pub struct Transient {
    /// Maxima of `|x − x0|`, `|y − y0|`, `|alpha − alpha0|` during start-up, m, m, rad.
    pub start_up: [f64; 3],
    /// The same during coasting.
    pub coasting: [f64; 3],
    /// Time from switch-off to the first change of sign of `phid`, s.
    pub coasting_time: f64,
}

/// Sampling interval of the transient maxima, s.
const TRANSIENT_SAMPLE: f64 = 5e-4;

/// A machine with its drive, advanced by the scenarios.
pub trait Drivetrain {
    /// Advances by `h`; the drive's supply is on while `on`.
    fn advance(&mut self, h: f64, on: bool) -> Result<(), StepError>;
    fn outputs(&self) -> Outputs;
}

/// The simulator with a static drive characteristic inside its integrator.
pub struct WithCharacteristic<'a> {
    pub sim: Simulator,
    pub drive: Drive<'a>,
}

impl Drivetrain for WithCharacteristic<'_> {
    fn advance(&mut self, h: f64, on: bool) -> Result<(), StepError> {
        if on {
            let drive = self.drive;
            self.sim.step_driven(h, |_, omega| drive(omega))
        } else {
            self.sim.step(h, &Default::default())
        }
    }
    fn outputs(&self) -> Outputs {
        self.sim.outputs()
    }
}

impl Drivetrain for CoupledRun {
    /// The motor's own supply program switches it; `on` is the program's business here.
    fn advance(&mut self, h: f64, _on: bool) -> Result<(), StepError> {
        CoupledRun::advance(self, h)
    }
    fn outputs(&self) -> Outputs {
        CoupledRun::outputs(self).0
    }
}

/// Kloss start-up from rest, supply off at `t_off`, coasting until `phid` changes sign
/// (at most `t_max`).
pub fn transient(
    params: Params,
    settings: Settings,
    drive: Drive,
    t_off: f64,
    t_max: f64,
) -> Result<Transient, ScenarioError> {
    let mut run = WithCharacteristic { sim: Simulator::new(params, settings)?, drive };
    transient_of(&mut run, t_off, t_max)
}

/// Start-up, switch-off at `t_off` and coasting of any drivetrain from its rest state.
pub fn transient_of(run: &mut dyn Drivetrain, t_off: f64, t_max: f64) -> Result<Transient, ScenarioError> {
    let rest = run.outputs();
    let deviation = |o: &Outputs| [(o.x - rest.x).abs(), (o.y - rest.y).abs(), (o.alpha - rest.alpha).abs()];
    let mut start_up = [0.0f64; 3];
    let steps = (t_off / TRANSIENT_SAMPLE).round() as usize;
    for _ in 0..steps {
        run.advance(TRANSIENT_SAMPLE, true)?;
        let d = deviation(&run.outputs());
        (0..3).for_each(|k| start_up[k] = start_up[k].max(d[k]));
    }
    let mut coasting = [0.0f64; 3];
    let sense = run.outputs().omega.signum();
    let mut t = steps as f64 * TRANSIENT_SAMPLE;
    while t < t_max {
        run.advance(TRANSIENT_SAMPLE, false)?;
        t += TRANSIENT_SAMPLE;
        let o = run.outputs();
        let d = deviation(&o);
        (0..3).for_each(|k| coasting[k] = coasting[k].max(d[k]));
        if o.omega * sense <= 0.0 {
            break;
        }
    }
    Ok(Transient { start_up, coasting, coasting_time: t - t_off })
}

/// Whether a constant moment of magnitude `m` (in the drive sense `sense`) lifts the unbalance
/// over the top from rest within `t_max`.
pub fn half_turn_succeeds(
    params: Params,
    settings: Settings,
    m: f64,
    sense: f64,
    t_max: f64,
) -> Result<bool, ScenarioError> {
    let mut sim = Simulator::new(params, settings)?;
    // The unbalance hangs at phi + beta = −pi/2; over the top is half a turn on.
    let top = -std::f64::consts::FRAC_PI_2 - params.beta + sense * std::f64::consts::PI;
    let step = 1e-3;
    while sim.time() < t_max {
        sim.step(step, &Inputs::held(sense * m))?;
        let o = sim.outputs();
        if (o.phi - top) * sense >= 0.0 {
            return Ok(true);
        }
        // Swinging back: with a constant moment the energy `E − M·phi` only decreases, so no
        // later swing reaches further.
        if o.omega * sense < 0.0 {
            return Ok(false);
        }
    }
    Ok(false)
}

/// The "increased resistance" of the first-half-turn study (Table 3): `M_r` by unbalance.
pub fn increased_resistance(params: &Params) -> f64 {
    if params.m_n > 15.0 {
        0.3
    } else {
        0.2
    }
}

/// The minimal constant moment that performs the first half-turn, by bisection to `resolution`.
pub fn minimal_half_turn_moment(
    params: Params,
    settings: Settings,
    sense: f64,
    resolution: f64,
) -> Result<f64, ScenarioError> {
    let static_moment = params.m_n * params.g * params.e;
    let (mut lo, mut hi) = (0.5 * static_moment, 1.2 * static_moment + params.m_r);
    while hi - lo > resolution {
        let mid = 0.5 * (lo + hi);
        if half_turn_succeeds(params, settings, mid, sense, 10.0)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(hi)
}
