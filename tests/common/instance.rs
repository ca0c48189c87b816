//! One instance of a loaded FMU: each method is one C call and returns its status.

use super::api::*;
use super::logger::{callback, Log, Message};
use super::Fmu;
use std::ffi::{c_int, CString};
use std::ptr;

pub struct Instance<'a> {
    pub fmu: &'a Fmu,
    pub c: Component,
    log: Box<Log>,
    _callbacks: Box<CallbackFunctions>,
}

// SAFETY: an instance may move to another thread; it is used by one thread at a time.
unsafe impl Send for Instance<'_> {}

impl<'a> Instance<'a> {
    /// `fmi2Instantiate` for Co-Simulation; `None` when it returns NULL.
    pub fn new(fmu: &'a Fmu, name: &str, guid: &str, logging_on: bool) -> Option<Instance<'a>> {
        let log = Box::<Log>::default();
        let callbacks = Box::new(CallbackFunctions {
            logger: Some(callback()),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: (&*log as *const Log).cast_mut().cast(),
        });
        let (name, guid) = (CString::new(name).unwrap(), CString::new(guid).unwrap());
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe {
            (fmu.api.fmi2Instantiate)(
                name.as_ptr(),
                CO_SIMULATION,
                guid.as_ptr(),
                c"file:///nowhere".as_ptr(),
                &*callbacks,
                0,
                c_int::from(logging_on),
            )
        };
        (!c.is_null()).then_some(Instance { fmu, c, log, _callbacks: callbacks })
    }

    pub fn api(&self) -> &Api {
        &self.fmu.api
    }

    pub fn messages(&self) -> Vec<Message> {
        self.log.0.lock().unwrap().clone()
    }

    /// The text of the messages with status fmi2Error.
    pub fn errors(&self) -> Vec<String> {
        self.messages().into_iter().filter(|m| m.status == ERROR).map(|m| m.text).collect()
    }

    pub fn clear_messages(&self) {
        self.log.0.lock().unwrap().clear();
    }

    pub fn setup_experiment(&self, start: f64, stop: Option<f64>) -> Status {
        // SAFETY: a live instance (as in every method below).
        unsafe {
            (self.api().fmi2SetupExperiment)(self.c, 0, 0.0, start, c_int::from(stop.is_some()), stop.unwrap_or(0.0))
        }
    }

    pub fn enter_initialization_mode(&self) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.api().fmi2EnterInitializationMode)(self.c) }
    }

    pub fn exit_initialization_mode(&self) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.api().fmi2ExitInitializationMode)(self.c) }
    }

    pub fn terminate(&self) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.api().fmi2Terminate)(self.c) }
    }

    pub fn reset(&self) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.api().fmi2Reset)(self.c) }
    }

    pub fn get_real(&self, vrs: &[u32]) -> (Status, Vec<f64>) {
        let mut values = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        let s = unsafe { (self.api().fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        (s, values)
    }

    /// The values, asserting fmi2OK.
    pub fn reals(&self, vrs: &[u32]) -> Vec<f64> {
        let (s, values) = self.get_real(vrs);
        assert_eq!(s, OK, "fmi2GetReal: {:?}", self.errors());
        values
    }

    pub fn set_real(&self, vrs: &[u32], values: &[f64]) -> Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: arrays of vrs.len() elements.
        unsafe { (self.api().fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn get_integer(&self, vrs: &[u32]) -> (Status, Vec<c_int>) {
        let mut values = vec![0; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        let s = unsafe { (self.api().fmi2GetInteger)(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        (s, values)
    }

    pub fn set_integer(&self, vrs: &[u32], values: &[c_int]) -> Status {
        // SAFETY: arrays of vrs.len() elements.
        unsafe { (self.api().fmi2SetInteger)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn set_boolean(&self, vrs: &[u32], values: &[c_int]) -> Status {
        // SAFETY: arrays of vrs.len() elements.
        unsafe { (self.api().fmi2SetBoolean)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn do_step(&self, t: f64, h: f64) -> Status {
        // SAFETY: a live instance.
        unsafe { (self.api().fmi2DoStep)(self.c, t, h, 1) }
    }

    pub fn get_state(&self) -> (Status, FmuState) {
        let mut state = ptr::null_mut();
        // SAFETY: an output argument.
        let s = unsafe { (self.api().fmi2GetFMUstate)(self.c, &mut state) };
        (s, state)
    }

    pub fn set_state(&self, state: FmuState) -> Status {
        // SAFETY: a live instance; the handle is checked by the FMU.
        unsafe { (self.api().fmi2SetFMUstate)(self.c, state) }
    }

    pub fn free_state(&self, state: &mut FmuState) -> Status {
        // SAFETY: an in-out argument.
        unsafe { (self.api().fmi2FreeFMUstate)(self.c, state) }
    }

    pub fn serialize(&self, state: FmuState) -> (Status, Vec<u8>) {
        let mut size = 0;
        // SAFETY: an output argument.
        let s = unsafe { (self.api().fmi2SerializedFMUstateSize)(self.c, state, &mut size) };
        if s != OK {
            return (s, Vec::new());
        }
        let mut bytes = vec![0u8; size];
        // SAFETY: a buffer of the size the FMU asked for.
        let s = unsafe { (self.api().fmi2SerializeFMUstate)(self.c, state, bytes.as_mut_ptr().cast(), size) };
        (s, bytes)
    }

    pub fn deserialize(&self, bytes: &[u8]) -> (Status, FmuState) {
        let mut state = ptr::null_mut();
        // SAFETY: a buffer of bytes.len() bytes and an output argument.
        let s = unsafe { (self.api().fmi2DeSerializeFMUstate)(self.c, bytes.as_ptr().cast(), bytes.len(), &mut state) };
        (s, state)
    }

    /// Steps of `h` from `t0`, asserting each; returns the outputs after every step.
    pub fn run(&self, t0: f64, h: f64, steps: usize, outputs: &[u32]) -> Vec<Vec<f64>> {
        (0..steps)
            .map(|n| {
                let t = t0 + n as f64 * h;
                assert_eq!(self.do_step(t, h), OK, "step at {t}: {:?}", self.errors());
                self.reals(outputs)
            })
            .collect()
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: the instance is live and not used after this.
        unsafe { (self.api().fmi2FreeInstance)(self.c) }
    }
}
