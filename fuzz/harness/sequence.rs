//! Arbitrary sequences of FMI calls with arbitrary arguments on one instance, each checked
//! against the standard's state machine and the modelDescription (see `oracle`).

use super::fmu::*;
use super::input::Input;
use super::oracle::{check, Expect, Function, State, Tally, PARAMETER};
use std::collections::BTreeMap;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::ptr::{null, null_mut};

/// The most calls one case makes, and the most simulated time it steps.
const MAX_CALLS: usize = 96;
const MAX_SIMULATED: f64 = 0.25;
/// Inputs up to this size (in their unit) leave the machine well-behaved.
const MODERATE: f64 = 50.0;

/// What the harness knows of the instance: the part an FMU state records.
#[derive(Clone, Copy, Debug)]
struct Known {
    state: State,
    now: f64,
    stop: Option<f64>,
    /// A parameter differs from its start value: initialization and steps may fail on it.
    perturbed: bool,
    /// An input is large or has a rate: a step may fail on non-finite results.
    wild: bool,
}

impl Known {
    fn started() -> Known {
        Known { state: State::Instantiated, now: 0.0, stop: None, perturbed: false, wild: false }
    }
}

type Handle = *mut c_void;
/// A pointer that no instance ever handed out (aligned, never dereferenced by the FMU).
const FOREIGN: Handle = 0x7f00_0000_0010 as Handle;

pub(super) struct Case<'v> {
    i: Instance,
    vars: &'v [Var],
    known: Known,
    errors_logged: Option<bool>,
    /// Every handle seen, with what it recorded (`None`: freed).
    handles: BTreeMap<usize, Option<Known>>,
    serialized: Vec<(Vec<u8>, Known)>,
    /// The simulated time stepped so far.
    simulated: f64,
    tally: Tally,
}

fn status_ptr(p: &mut c_int, null_it: bool) -> *mut c_int {
    if null_it {
        null_mut()
    } else {
        p
    }
}

impl Case<'_> {
    /// Checks a call and moves the known state; returns the status when the call succeeded.
    fn call(&mut self, function: Function, expect: Expect, status: Status) -> Result<Option<Status>, String> {
        let messages = self.i.take_messages();
        let before = self.known.state;
        let after = check(&mut self.tally, function, expect, before, status, &messages, self.errors_logged)?;
        self.known.state = after;
        Ok((after == before && status != ERROR).then_some(status))
    }

    fn vars_of(&self, kind: Kind, causalities: &[Causality]) -> Vec<Var> {
        self.vars.iter().filter(|v| v.kind == kind && causalities.contains(&v.causality)).copied().collect()
    }

    fn unknown_vr(&self) -> u32 {
        self.vars.iter().map(|v| v.vr).max().unwrap_or(0) + 1000
    }

    /// A handle: NULL, one of ours (live or freed), or foreign.
    fn handle(&self, input: &mut Input) -> (Handle, Option<Known>) {
        let live: Vec<usize> = self.handles.iter().filter(|(_, k)| k.is_some()).map(|(h, _)| *h).collect();
        let freed: Vec<usize> = self.handles.iter().filter(|(_, k)| k.is_none()).map(|(h, _)| *h).collect();
        match input.below(8) {
            0 => (null_mut(), None),
            1 => (FOREIGN, None),
            2 if !freed.is_empty() => (input.pick(&freed) as Handle, None),
            _ if !live.is_empty() => {
                let h = input.pick(&live);
                (h as Handle, self.handles[&h])
            }
            _ => (null_mut(), None),
        }
    }

    fn op(&mut self, input: &mut Input) -> Result<(), String> {
        let c = self.i.c;
        let k = self.known;
        // Two calls in five move the instance on as an importer would, so that every state is
        // reached often; the others are any call with any arguments.
        let op = match (input.below(5), k.state) {
            (0 | 1, State::Instantiated) => 2,
            (0 | 1, State::InitializationMode) => 3,
            (0, State::StepComplete) if input.below(4) == 0 => 4,
            (0 | 1, State::StepComplete) => return self.do_step(input, true),
            (0 | 1, State::Error) | (0, State::Terminated) => 5,
            _ => input.below(24),
        };
        match op {
            0 => self.set_debug_logging(input)?,
            1 => self.setup_experiment(input)?,
            2..=5 => self.change_mode(op)?,
            6 => self.get(input)?,
            7 | 8 => self.set_real(input)?,
            9 => self.set_discrete(input)?,
            10 => self.get_state(input)?,
            11 => self.set_fmu_state(input)?,
            12 => self.free_fmu_state(input)?,
            13 => self.serialize(input)?,
            14 | 15 => self.deserialize(input)?,
            16 => self.derivatives(input)?,
            17 => self.input_derivative(input)?,
            18..=20 => self.do_step(input, false)?,
            21 => {
                // SAFETY: a live instance.
                let s = unsafe { f::fmi2CancelStep(c) };
                self.call(Function::CancelStep, Expect::Is(ERROR), s)?;
            }
            22 => self.status(input)?,
            _ => self.null_component(input)?,
        }
        Ok(())
    }

    /// `fmi2SetDebugLogging` with no, known or unknown categories, or a NULL array.
    fn set_debug_logging(&mut self, input: &mut Input) -> Result<(), String> {
        let on = input.bool();
        let mode = input.below(4);
        let names: &[&CStr] = match mode {
            0 => &[],
            1 => input.pick(&[&[c"logStatusError"][..], &[c"logCalls", c"logEvents"], &[c"logStatusFatal"]]),
            _ => &[c"logEvents", c"logEverything"],
        };
        let pointers: Vec<*const c_char> = names.iter().map(|n| n.as_ptr()).collect();
        let (n, p) = if mode == 3 { (2, null()) } else { (pointers.len(), pointers.as_ptr()) };
        // SAFETY: an array of n strings, or NULL.
        let s = unsafe { f::fmi2SetDebugLogging(self.i.c, c_int::from(on), n, p) };
        let expect = Expect::Is(if mode < 2 { OK } else { ERROR });
        if self.call(Function::SetDebugLogging, expect, s)? == Some(OK)
            && (mode == 0 || names.contains(&c"logStatusError"))
        {
            self.errors_logged = Some(on);
        }
        Ok(())
    }

    /// `fmi2SetupExperiment` with valid and invalid start and stop times.
    fn setup_experiment(&mut self, input: &mut Input) -> Result<(), String> {
        let start = input.pick(&[0.0, 0.0, 1.5, -2.0, f64::NAN, f64::INFINITY]);
        let stop = input.bool().then(|| start + input.pick(&[1.0, 0.05, 0.0, -1.0, f64::NAN]));
        let valid = start.is_finite() && stop.is_none_or(|s| s.is_finite() && s >= start);
        // SAFETY: a live instance.
        let s = unsafe {
            f::fmi2SetupExperiment(self.i.c, 0, f64::NAN, start, c_int::from(stop.is_some()), stop.unwrap_or(f64::NAN))
        };
        if self.call(Function::SetupExperiment, Expect::Is(if valid { OK } else { ERROR }), s)?.is_some() {
            (self.known.now, self.known.stop) = (start, stop);
        }
        Ok(())
    }

    /// The calls that move the instance through its modes: 2 enters and 3 exits
    /// initialization, 4 terminates, 5 resets.
    fn change_mode(&mut self, op: usize) -> Result<(), String> {
        match op {
            2 => {
                // SAFETY: a live instance.
                let s = unsafe { f::fmi2EnterInitializationMode(self.i.c) };
                if self.call(Function::EnterInitializationMode, Expect::Is(OK), s)?.is_some() {
                    self.known.state = State::InitializationMode;
                }
            }
            3 => {
                // SAFETY: a live instance.
                let s = unsafe { f::fmi2ExitInitializationMode(self.i.c) };
                let expect = if self.known.perturbed { Expect::OkOrError } else { Expect::Is(OK) };
                if self.call(Function::ExitInitializationMode, expect, s)?.is_some() {
                    self.known.state = State::StepComplete;
                    self.initial_outputs()?;
                }
            }
            4 => {
                // SAFETY: a live instance.
                let s = unsafe { f::fmi2Terminate(self.i.c) };
                if self.call(Function::Terminate, Expect::Is(OK), s)?.is_some() {
                    self.known.state = State::Terminated;
                }
            }
            _ => {
                // SAFETY: a live instance.
                let s = unsafe { f::fmi2Reset(self.i.c) };
                if self.call(Function::Reset, Expect::Is(OK), s)?.is_some() {
                    self.known = Known::started();
                }
            }
        }
        Ok(())
    }

    /// `fmi2SetFMUstate` with a live, freed or unknown handle.
    fn set_fmu_state(&mut self, input: &mut Input) -> Result<(), String> {
        let (h, recorded) = self.handle(input);
        // SAFETY: a live instance; the handle is looked up, never followed.
        let s = unsafe { f::fmi2SetFMUstate(self.i.c, h) };
        let expect = Expect::Is(if recorded.is_some() { OK } else { ERROR });
        if self.call(Function::SetFmuState, expect, s)?.is_some() {
            self.known = recorded.expect("a live handle");
        }
        Ok(())
    }

    /// `fmi2FreeFMUstate` of a live, freed or unknown handle, or through a NULL pointer.
    fn free_fmu_state(&mut self, input: &mut Input) -> Result<(), String> {
        let (mut h, recorded) = self.handle(input);
        let picked = h as usize;
        let null_arg = input.below(8) == 0;
        let ok = !null_arg && (recorded.is_some() || h.is_null());
        let p: *mut Handle = if null_arg { null_mut() } else { &mut h };
        // SAFETY: a pointer to a handle, or NULL.
        let s = unsafe { f::fmi2FreeFMUstate(self.i.c, p) };
        if self.call(Function::FreeFmuState, Expect::Is(if ok { OK } else { ERROR }), s)?.is_some() {
            if !null_arg && !h.is_null() {
                return Err(format!("fmi2FreeFMUstate left the handle {h:?}, not NULL"));
            }
            if recorded.is_some() {
                self.handles.insert(picked, None);
            }
        }
        Ok(())
    }

    /// `fmi2GetDirectionalDerivative` (not provided) or `fmi2GetRealOutputDerivatives` of none.
    fn derivatives(&mut self, input: &mut Input) -> Result<(), String> {
        if input.bool() {
            // SAFETY: no array is read: directional derivatives are not provided.
            let s = unsafe { f::fmi2GetDirectionalDerivative(self.i.c, null(), 0, null(), 0, null(), null_mut()) };
            self.call(Function::GetDirectionalDerivative, Expect::Is(ERROR), s)?;
        } else {
            // SAFETY: no array is read: none of its zero elements.
            let s = unsafe { f::fmi2GetRealOutputDerivatives(self.i.c, null(), 0, null(), null_mut()) };
            self.call(Function::GetRealOutputDerivatives, Expect::Is(OK), s)?;
        }
        Ok(())
    }
}

mod calls;

/// Runs the calls that `bytes` describe on one instance, then frees it. Returns the calls made,
/// or the first call whose status or messages break the standard.
pub fn run(bytes: &[u8], vars: &[Var]) -> Result<Tally, String> {
    let mut input = Input::new(bytes);
    let logging_on = input.bool();
    // One case in sixteen instantiates with a wrong GUID, which must give NULL.
    if input.below(16) == 0 {
        let wrong = guid().replace(|c: char| c.is_ascii_hexdigit(), "0");
        if Instance::new("wrong guid", &wrong, logging_on).is_some() {
            return Err(format!("fmi2Instantiate with GUID {wrong} returned an instance"));
        }
        return Ok(Tally::default());
    }
    let i = Instance::new("sequence", guid(), logging_on).ok_or("fmi2Instantiate returned NULL")?;
    i.take_messages();
    let mut case = Case {
        i,
        vars,
        known: Known::started(),
        errors_logged: Some(true),
        handles: BTreeMap::new(),
        serialized: Vec::new(),
        simulated: 0.0,
        tally: Tally::default(),
    };
    for n in 0..MAX_CALLS {
        if input.is_empty() {
            break;
        }
        case.op(&mut input).map_err(|e| format!("call {n}: {e}"))?;
    }
    Ok(case.tally)
}
