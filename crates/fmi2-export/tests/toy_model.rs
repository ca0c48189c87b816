//! The layer around a toy model (y' = u, panicking on u = 13 in every call that reads it)
//! through the exported functions that `export_fmi2!` generates: a panic becomes fmi2Fatal with
//! a message naming the function, never an unwind into the caller.

use fmi2_export::c_types::*;
use fmi2_export::*;
use std::ffi::{c_void, CStr};
use std::fmt;
use std::ptr;
use std::sync::Mutex;

#[derive(Clone, Copy, Debug)]
enum Var {
    U,
    /// The time the model last stepped to.
    Reached,
}

#[derive(Debug)]
struct ToyError(String);

impl fmt::Display for ToyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl From<Unsupported> for ToyError {
    fn from(e: Unsupported) -> Self {
        ToyError(e.to_string())
    }
}

const SETTABLE: States = States::of(&[State::Instantiated, State::InitializationMode, State::StepComplete]);

const DESCRIPTION: Description<Var> = Description {
    model_identifier: "Toy",
    guid: "{toy}",
    capabilities: Capabilities {
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: false,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        max_output_derivative_order: 1,
    },
    variables: &[
        Variable {
            var: Var::U,
            name: "u",
            vr: 1,
            kind: Kind::Real,
            causality: Causality::Input,
            settable: SETTABLE,
            start: Start::Real(0.0),
            min: -100.0,
            max: 100.0,
        },
        Variable {
            var: Var::Reached,
            name: "reached",
            vr: 2,
            kind: Kind::Real,
            causality: Causality::Output,
            settable: States::NONE,
            start: Start::None,
            min: f64::NEG_INFINITY,
            max: f64::INFINITY,
        },
    ],
};

struct Toy {
    u: f64,
    y: f64,
    /// The end of the last step, from the times the layer passed to `do_step`.
    reached: f64,
}

impl Slave for Toy {
    type Var = Var;
    type Error = ToyError;
    const DESCRIPTION: &'static Description<Var> = &DESCRIPTION;

    fn new() -> Self {
        Toy { u: f64::NAN, y: 0.0, reached: f64::NAN }
    }
    fn get_real(&mut self, var: Var) -> Result<f64, ToyError> {
        Ok(match var {
            Var::U => self.u,
            Var::Reached => self.reached,
        })
    }
    fn set_real(&mut self, var: Var, value: f64) -> Result<(), ToyError> {
        match var {
            Var::U => self.u = value,
            Var::Reached => return Err(ToyError("reached is an output".into())),
        }
        Ok(())
    }
    /// The time reached goes on at one second per second.
    fn get_real_output_derivative(&mut self, _var: Var, _order: i32) -> Result<f64, ToyError> {
        assert!(self.u != 13.0, "unlucky input");
        Ok(1.0)
    }
    fn exit_initialization_mode(&mut self) -> Result<(), ToyError> {
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ToyError> {
        assert!(self.u != 13.0, "unlucky input");
        self.y += self.u * h;
        self.reached = t + h;
        Ok(())
    }
    fn write_state(&self, out: &mut Vec<u8>) {
        assert!(self.u != 13.0, "unlucky input");
        Writer(out).f64(self.y);
    }
    fn read_state(&mut self, bytes: &[u8]) -> Result<(), ToyError> {
        let mut r = Reader::new(bytes);
        let y = r.f64().map_err(|e| ToyError(e.to_string()))?;
        r.finish().map_err(|e| ToyError(e.to_string()))?;
        self.y = y;
        Ok(())
    }
}

export_fmi2!(Toy);

type Log = Mutex<Vec<(Fmi2Status, String, String)>>;

/// Receives "%s" and its argument as fixed parameters: on x86-64 System V a variadic caller
/// passes these six pointer-class arguments in the same registers.
unsafe extern "C" fn record(
    env: *mut c_void,
    _: Fmi2String,
    status: Fmi2Status,
    category: Fmi2String,
    format: Fmi2String,
    message: Fmi2String,
) {
    // SAFETY: NUL-terminated strings from the layer; the environment is the test's Log.
    unsafe {
        assert_eq!(CStr::from_ptr(format), c"%s");
        let text = |s| CStr::from_ptr(s).to_string_lossy().into_owned();
        (*env.cast::<Log>()).lock().unwrap().push((status, text(category), text(message)));
    }
}

#[cfg(not(all(target_arch = "x86_64", target_os = "linux")))]
compile_error!("the test logger relies on the x86-64 System V calling convention");

type Fixed = unsafe extern "C" fn(*mut c_void, Fmi2String, Fmi2Status, Fmi2String, Fmi2String, Fmi2String);

fn callbacks(log: &Log) -> Fmi2CallbackFunctions {
    Fmi2CallbackFunctions {
        // SAFETY: see `record`.
        logger: Some(unsafe { std::mem::transmute::<Fixed, Fmi2CallbackLogger>(record) }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: (log as *const Log).cast_mut().cast(),
    }
}

/// An instance in step mode at t = 0.1.
///
/// # Safety
/// `callbacks` outlives the instance.
unsafe fn initialized(callbacks: &Fmi2CallbackFunctions) -> Fmi2Component {
    // SAFETY: valid strings and callbacks.
    unsafe {
        let c =
            fmi2::fmi2Instantiate(c"toy".as_ptr(), FMI2_CO_SIMULATION, c"{toy}".as_ptr(), ptr::null(), callbacks, 0, 0);
        assert!(!c.is_null());
        assert_eq!(fmi2::fmi2SetupExperiment(c, 0, 0.0, 0.1, 0, 0.0), 0);
        assert_eq!(fmi2::fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2::fmi2ExitInitializationMode(c), 0);
        c
    }
}

#[test]
fn a_panic_becomes_fatal_and_leaves_only_free() {
    let log = Log::default();
    let callbacks = callbacks(&log);
    // SAFETY: valid callbacks and arrays; the instance is freed at the end.
    unsafe {
        let c = initialized(&callbacks);
        // The layer keeps time as t0 + n·h: after 1000 steps of 1 ms the model was called at
        // exactly that time, which summing the steps would miss.
        for n in 0..1000 {
            assert_eq!(fmi2::fmi2DoStep(c, 0.1 + n as f64 * 1e-3, 1e-3, 1), 0);
        }
        let mut t = 0.0;
        assert_eq!(fmi2::fmi2GetReal(c, &2, 1, &mut t), 0);
        assert_eq!(t, 0.1 + 1000.0 * 1e-3);
        let mut rate = 0.0;
        assert_eq!(fmi2::fmi2GetRealOutputDerivatives(c, &2, 1, &1, &mut rate), 0);
        assert_eq!(rate, 1.0);
        assert_eq!(fmi2::fmi2SetReal(c, &1, 1, &13.0), 0);
        assert_eq!(fmi2::fmi2DoStep(c, t, 1e-3, 1), Status::Fatal.code());
        assert_eq!(fmi2::fmi2GetReal(c, &2, 1, &mut t), Status::Error.code());
        assert_eq!(fmi2::fmi2Reset(c), Status::Error.code());
        fmi2::fmi2FreeInstance(c);
    }
    let log = log.lock().unwrap();
    assert!(
        log.contains(&(4, "logStatusFatal".into(), "fmi2DoStep: internal failure: unlucky input".into())),
        "{log:?}"
    );
    assert!(log.contains(&(
        3,
        "logStatusError".into(),
        "fmi2Reset: illegal call sequence: not allowed in state fatal".into()
    )));
}

/// Functions whose bodies never name the guard: the macro puts each export inside it.
#[test]
fn a_panic_in_any_model_call_is_caught_and_logged_with_its_function() {
    // SAFETY (each): a live instance and arrays of the stated lengths.
    type Call = fn(Fmi2Component) -> Fmi2Status;
    let calls: [(&str, Call); 3] = [
        ("fmi2GetFMUstate", |c| unsafe { fmi2::fmi2GetFMUstate(c, &mut ptr::null_mut()) }),
        ("fmi2GetRealOutputDerivatives", |c| unsafe { fmi2::fmi2GetRealOutputDerivatives(c, &2, 1, &1, &mut 0.0) }),
        ("fmi2DoStep", |c| unsafe { fmi2::fmi2DoStep(c, 0.1, 1e-3, 1) }),
    ];
    for (name, call) in calls {
        let log = Log::default();
        let callbacks = callbacks(&log);
        // SAFETY: valid callbacks and arrays; the instance is freed before the log.
        unsafe {
            let c = initialized(&callbacks);
            assert_eq!(fmi2::fmi2SetReal(c, &1, 1, &13.0), 0);
            assert_eq!(call(c), Status::Fatal.code(), "{name}");
            assert_eq!(fmi2::fmi2DoStep(c, 0.1, 1e-3, 1), Status::Error.code(), "after {name}: fatal");
            fmi2::fmi2FreeInstance(c);
        }
        let expected = (4, "logStatusFatal".to_string(), format!("{name}: internal failure: unlucky input"));
        let log = log.lock().unwrap();
        assert!(log.contains(&expected), "{name}: {log:?}");
    }
}
