//! Where the events of steady operation fall (docs/performance.md, "What is left of an event's
//! cost"): the time from each event to the next, the laws whose modes it changes, and
//! whether the right-hand side after it is the one before it. The
//! run is the one of [`crate::scenarios::steady`]: the same integrator, settings and drive, its
//! consistency rounds looked at through a system that passes everything on.

use std::cell::RefCell;

use screen_model::integrate::{Dopri5, Failure, Hybrid};
use screen_model::measure::running::WINDOW_TIME;
use screen_model::modes::{each_law, EachLaw, Member, Modes, NG};
use screen_model::state::*;
use screen_model::system::{error_scale, Driven, ScreenSystem};
use screen_model::{Method, Model, ModelError, ParamError, Params, Settings, Simulator};

use crate::scenarios::{Drive, ScenarioError};

/// Bounds of the gaps counted, s: the location width of an event (1e-11 s) and decades above.
pub const GAP_BOUNDS: [f64; 6] = [1e-11, 1e-9, 1e-7, 1e-6, 1e-5, 1e-4];

/// The events of the steady window.
#[derive(Clone, Debug, Default)]
pub struct EventGaps {
    pub events: usize,
    /// Events followed by the next one within each of [`GAP_BOUNDS`].
    pub within: [usize; GAP_BOUNDS.len()],
    /// Events that change a mode of each law, by the law's name in the order of [`each_law`]
    /// (an event may change several).
    pub by_law: Vec<(&'static str, usize)>,
    /// Events after which the right-hand side is the one before, bit for bit: where the first
    /// stage of the next step could be the last of the step the event cut.
    pub continuous: usize,
    pub window: f64,
}

/// An event as logged.
struct Switching {
    t: f64,
    before: Modes,
    after: Modes,
    continuous: bool,
}

/// A screen whose events are logged.
struct Logged<'a, E> {
    inner: ScreenSystem<'a, E>,
    log: RefCell<Vec<Switching>>,
}

impl<E: screen_model::system::Excitation> Hybrid<N, NG> for Logged<'_, E> {
    type Modes = Modes;

    fn eval(&self, t: f64, y: &State, modes: &Modes, dy: &mut State, g: &mut [f64; NG]) {
        self.inner.eval(t, y, modes, dy, g);
    }

    fn resolve(
        &self,
        t: f64,
        y: &mut State,
        modes: &mut Modes,
        dy: &mut State,
        g: &mut [f64; NG],
        known: Option<&[f64; NG]>,
    ) -> Result<u64, Failure> {
        // An event is a resolution with the switching functions of a located crossing.
        if known.is_none() {
            return self.inner.resolve(t, y, modes, dy, g, known);
        }
        let (before, mut before_dy) = (*modes, [0.0; N]);
        self.inner.eval(t, y, modes, &mut before_dy, &mut [0.0; NG]);
        let evaluations = self.inner.resolve(t, y, modes, dy, g, known)?;
        self.log.borrow_mut().push(Switching { t, before, after: *modes, continuous: *dy == before_dy });
        Ok(evaluations)
    }

    fn switching_of_state(&self, t: f64, y: &State, modes: &Modes, g: &mut [f64; NG]) {
        self.inner.switching_of_state(t, y, modes, g);
    }

    fn bounded_by_force(&self, modes: &Modes, mask: &mut [bool; NG]) {
        self.inner.bounded_by_force(modes, mask);
    }

    fn error_scale(&self) -> &State {
        self.inner.error_scale()
    }
}

/// Runs `duration` of the drive from rest, as [`crate::scenarios::steady`] does, and looks at
/// the events of the last 2 s.
pub fn event_gaps(params: Params, settings: Settings, drive: Drive, duration: f64) -> Result<EventGaps, ScenarioError> {
    settings.validate().map_err(ModelError::Param)?;
    if settings.method != Method::Events {
        let reason = "must be the event integrator: rk4 locates no events";
        return Err(ModelError::Param(ParamError { name: "method", value: 1.0, reason: reason.into() }).into());
    }
    // The simulator's own start: its checks, and the rest state it starts from.
    let start = Simulator::new(params, settings)?;
    let (mut y, mut modes) = (*start.state(), *start.modes());
    let model = Model::new(params).map_err(ModelError::Param)?;
    let scale = error_scale();
    let driven = |_: f64, omega: f64| drive(omega);
    let inner = ScreenSystem { model: &model, law_form: settings.law_form, excitation: Driven(&driven), scale: &scale };
    let sys = Logged { inner, log: RefCell::new(Vec::new()) };
    let mut integrator: Dopri5<N, NG> = Dopri5::new(settings.tolerance, settings.max_step);
    let mut t = 0.0;
    let window_start = duration - WINDOW_TIME;
    let fail = |t0: f64, failure| ScenarioError::Step(screen_model::StepError::Integration { t: t0, failure });
    let ignore = &mut |_: &Dopri5<N, NG>, _, _, _| {};
    integrator.advance(&sys, &mut t, &mut y, &mut modes, window_start, ignore).map_err(|f| fail(0.0, f))?;
    sys.log.borrow_mut().clear();
    integrator.advance(&sys, &mut t, &mut y, &mut modes, duration, ignore).map_err(|f| fail(window_start, f))?;
    let log = sys.log.into_inner();
    Ok(summarize(&log, WINDOW_TIME))
}

fn summarize(log: &[Switching], window: f64) -> EventGaps {
    let mut gaps = EventGaps { events: log.len(), window, ..EventGaps::default() };
    for pair in log.windows(2) {
        let gap = pair[1].t - pair[0].t;
        for (count, bound) in gaps.within.iter_mut().zip(GAP_BOUNDS) {
            *count += usize::from(gap <= bound);
        }
    }
    gaps.continuous = log.iter().filter(|s| s.continuous).count();
    let mut by_law = ByLaw(log, Vec::new());
    each_law(&mut by_law);
    gaps.by_law = by_law.1;
    gaps
}

/// The events that change a mode of each law.
struct ByLaw<'a>(&'a [Switching], Vec<(&'static str, usize)>);

impl EachLaw for ByLaw<'_> {
    fn law<L: Member>(&mut self) {
        let changed = self.0.iter().filter(|s| L::of(&s.before) != L::of(&s.after)).count();
        self.1.push((L::NAME, changed));
    }
}
