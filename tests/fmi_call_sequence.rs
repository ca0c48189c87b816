//! Every function in every reachable state returns the status of the FMI 2.0 Co-Simulation
//! state machine (standard, section 4.2.4); an illegal call logs the function and the state.

mod common;

use common::*;
use std::ptr;

#[derive(Clone, Copy, Debug, PartialEq)]
enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
}

const ALL: [State; 5] =
    [State::Instantiated, State::InitializationMode, State::StepComplete, State::Terminated, State::Error];

impl State {
    /// The standard's name, as the FMU's messages use it.
    fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::Terminated => "terminated",
            State::Error => "error",
        }
    }
}

/// A fresh instance brought into `state` by the shortest legal sequence.
fn reach(fmu: &Fmu, state: State) -> Instance<'_> {
    let i = fmu.instantiate("cell");
    if state != State::Instantiated {
        assert_eq!(i.setup_experiment(0.0, None), OK);
        assert_eq!(i.enter_initialization_mode(), OK);
    }
    if matches!(state, State::StepComplete | State::Terminated | State::Error) {
        assert_eq!(i.exit_initialization_mode(), OK);
        assert_eq!(i.do_step(0.0, 1e-3), OK);
    }
    match state {
        State::Terminated => assert_eq!(i.terminate(), OK),
        // Any fmi2Error leads to the error state.
        State::Error => assert_eq!(i.do_step(1e-3, -1.0), ERROR),
        _ => {}
    }
    i.clear_messages();
    i
}

type Call = fn(&Instance) -> Status;

/// The standard's table: the states that allow each function, and the status a valid call
/// returns there (`ERROR` for the functions this FMU does not provide).
fn table() -> Vec<(&'static str, &'static [State], Status, Call)> {
    use State::*;
    const ANY: &[State] = &[Instantiated, InitializationMode, StepComplete, Terminated, Error];
    const SETTABLE: &[State] = &[Instantiated, InitializationMode, StepComplete];
    const GETTABLE: &[State] = &[InitializationMode, StepComplete, Terminated, Error];
    const STATUS: &[State] = &[StepComplete, Terminated];
    // SAFETY (every closure): a live instance, and arrays of the stated lengths.
    vec![
        ("fmi2SetDebugLogging", ANY, OK, |i| unsafe { (i.api().fmi2SetDebugLogging)(i.c, 1, 0, ptr::null()) }),
        ("fmi2SetupExperiment", &[Instantiated], OK, |i| i.setup_experiment(0.0, Some(10.0))),
        ("fmi2EnterInitializationMode", &[Instantiated], OK, |i| i.enter_initialization_mode()),
        ("fmi2ExitInitializationMode", &[InitializationMode], OK, |i| i.exit_initialization_mode()),
        ("fmi2Terminate", &[StepComplete], OK, |i| i.terminate()),
        ("fmi2Reset", ANY, OK, |i| i.reset()),
        ("fmi2GetReal", GETTABLE, OK, |i| i.get_real(&i.fmu.outputs()).0),
        ("fmi2GetInteger", GETTABLE, OK, |i| unsafe { (i.api().fmi2GetInteger)(i.c, ptr::null(), 0, ptr::null_mut()) }),
        ("fmi2GetBoolean", GETTABLE, OK, |i| unsafe { (i.api().fmi2GetBoolean)(i.c, ptr::null(), 0, ptr::null_mut()) }),
        ("fmi2GetString", GETTABLE, OK, |i| unsafe { (i.api().fmi2GetString)(i.c, ptr::null(), 0, ptr::null_mut()) }),
        ("fmi2SetReal", SETTABLE, OK, |i| i.set_real(&[i.fmu.vr(subject(i).input)], &[-1.0])),
        ("fmi2SetInteger", SETTABLE, OK, |i| i.set_integer(&[], &[])),
        ("fmi2SetBoolean", SETTABLE, OK, |i| i.set_boolean(&[], &[])),
        ("fmi2SetString", SETTABLE, OK, |i| unsafe { (i.api().fmi2SetString)(i.c, ptr::null(), 0, ptr::null()) }),
        ("fmi2GetFMUstate", ANY, OK, |i| i.get_state().0),
        ("fmi2SetFMUstate", ANY, OK, |i| i.set_state(state_of(i))),
        ("fmi2FreeFMUstate", ANY, OK, |i| i.free_state(&mut state_of(i))),
        ("fmi2SerializedFMUstateSize", ANY, OK, |i| unsafe {
            (i.api().fmi2SerializedFMUstateSize)(i.c, state_of(i), &mut 0)
        }),
        ("fmi2SerializeFMUstate", ANY, OK, |i| i.serialize(state_of(i)).0),
        ("fmi2DeSerializeFMUstate", ANY, OK, |i| i.deserialize(&bytes_of(i)).0),
        ("fmi2GetDirectionalDerivative", GETTABLE, ERROR, |i| unsafe {
            (i.api().fmi2GetDirectionalDerivative)(i.c, ptr::null(), 0, ptr::null(), 0, ptr::null(), ptr::null_mut())
        }),
        ("fmi2SetRealInputDerivatives", SETTABLE, OK, |i| unsafe {
            (i.api().fmi2SetRealInputDerivatives)(i.c, &i.fmu.vr(subject(i).input), 1, &1, &0.5)
        }),
        ("fmi2GetRealOutputDerivatives", &[StepComplete, Terminated, Error], OK, |i| unsafe {
            (i.api().fmi2GetRealOutputDerivatives)(i.c, &i.fmu.vr(subject(i).output), 1, &1, &mut 0.0)
        }),
        ("fmi2DoStep", &[StepComplete], OK, |i| i.do_step(1e-3, 1e-3)),
        // Allowed only in stepInProgress, which a synchronous FMU never enters.
        ("fmi2CancelStep", &[], ERROR, |i| unsafe { (i.api().fmi2CancelStep)(i.c) }),
        ("fmi2GetStatus", STATUS, DISCARD, |i| unsafe { (i.api().fmi2GetStatus)(i.c, DO_STEP_STATUS, &mut 0) }),
        ("fmi2GetRealStatus", STATUS, OK, |i| unsafe {
            (i.api().fmi2GetRealStatus)(i.c, LAST_SUCCESSFUL_TIME, &mut 0.0)
        }),
        ("fmi2GetIntegerStatus", STATUS, DISCARD, |i| unsafe {
            (i.api().fmi2GetIntegerStatus)(i.c, DO_STEP_STATUS, &mut 0)
        }),
        ("fmi2GetBooleanStatus", STATUS, OK, |i| unsafe { (i.api().fmi2GetBooleanStatus)(i.c, TERMINATED, &mut 0) }),
        ("fmi2GetStringStatus", STATUS, DISCARD, |i| unsafe {
            (i.api().fmi2GetStringStatus)(i.c, PENDING_STATUS, &mut ptr::null())
        }),
    ]
}

/// The shared tests' variables of the instance's FMU.
fn subject(i: &Instance) -> &'static Subject {
    SUBJECTS.iter().find(|s| s.model == i.fmu.model_identifier).expect("a subject")
}

/// An FMU state of the instance, recorded without changing its state.
fn state_of(i: &Instance) -> FmuState {
    let (status, state) = i.get_state();
    assert_eq!(status, OK, "{:?}", i.errors());
    i.clear_messages();
    state
}

fn bytes_of(i: &Instance) -> Vec<u8> {
    let (status, bytes) = i.serialize(state_of(i));
    assert_eq!(status, OK, "{:?}", i.errors());
    i.clear_messages();
    bytes
}

#[test]
fn every_function_in_every_state() {
    for_each_fmu(|fmu, _| {
        let table = table();
        assert_eq!(
            table.len(),
            30,
            "the 34 functions but fmi2Instantiate, fmi2FreeInstance, fmi2GetVersion, fmi2GetTypesPlatform"
        );
        let mut failures = Vec::new();
        for (name, allowed, expected, call) in &table {
            for state in ALL {
                let i = reach(fmu, state);
                let status = call(&i);
                let errors = i.errors();
                if allowed.contains(&state) {
                    if status != *expected || (*expected != ERROR && !errors.is_empty()) {
                        failures.push(format!("{name} in {state:?}: status {status}, expected {expected}; {errors:?}"));
                    }
                    if *expected == ERROR && !errors.iter().any(|e| e.starts_with(name) && e.contains("not provided")) {
                        failures.push(format!("{name} in {state:?}: no 'not provided' message: {errors:?}"));
                    }
                } else {
                    let message = format!("{name}: illegal call sequence: not allowed in state {}", state.name());
                    if status != ERROR || !errors.contains(&message) {
                        failures.push(format!(
                            "{name} in {state:?}: status {status}, expected an error {message:?}; got {errors:?}"
                        ));
                    }
                }
            }
        }
        assert!(failures.is_empty(), "{} cells differ:\n{}", failures.len(), failures.join("\n"));
    });
}

#[test]
fn after_an_error_only_reset_brings_the_instance_back() {
    for_each_fmu(|fmu, _| {
        let i = reach(fmu, State::Error);
        assert_eq!(i.do_step(1e-3, 1e-3), ERROR, "stepping is illegal in the error state");
        assert_eq!(i.reset(), OK);
        assert_eq!(i.setup_experiment(0.0, None), OK);
        assert_eq!(i.enter_initialization_mode(), OK);
        assert_eq!(i.exit_initialization_mode(), OK);
        assert_eq!(i.do_step(0.0, 1e-3), OK, "{:?}", i.errors());
    });
}
