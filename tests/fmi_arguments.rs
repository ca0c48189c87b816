//! Bad arguments and bad values get the standard's status and a message naming the cause.

mod common;

use common::*;
use std::ffi::CString;
use std::ptr;

fn assert_error(i: &Instance, status: Status, expected: &str) {
    assert_eq!(status, ERROR, "expected an error {expected:?}");
    let errors = i.errors();
    assert!(errors.iter().any(|e| e.contains(expected)), "expected {expected:?} in {errors:?}");
}

#[test]
fn instantiation_checks_guid_type_name_and_callbacks() {
    for_each_fmu(|fmu, _| {
        let guid = fmu.guid();
        assert!(Instance::new(fmu, "ok", &guid, false).is_some());
        assert!(Instance::new(fmu, "bad guid", "{00000000-0000-0000-0000-000000000000}", false).is_none());
        assert!(Instance::new(fmu, "", &guid, false).is_none(), "an empty instance name");
        assert!(Instance::new(fmu, "  ", &guid, false).is_none(), "a blank instance name");

        let name = CString::new("raw").unwrap();
        let guid = CString::new(guid).unwrap();
        let log = Box::<logger::Log>::default();
        let callbacks = CallbackFunctions {
            logger: Some(logger::callback()),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: (&*log as *const logger::Log).cast_mut().cast(),
        };
        let no_logger = CallbackFunctions { logger: None, ..callbacks };
        let api = &fmu.api;
        // SAFETY: valid or NULL strings and callbacks that outlive the calls.
        unsafe {
            let url = c"file:///nowhere".as_ptr();
            assert!(
                (api.fmi2Instantiate)(name.as_ptr(), CO_SIMULATION, guid.as_ptr(), url, ptr::null(), 0, 0).is_null()
            );
            assert!((api.fmi2Instantiate)(name.as_ptr(), CO_SIMULATION, guid.as_ptr(), url, &no_logger, 0, 0).is_null());
            assert!((api.fmi2Instantiate)(ptr::null(), CO_SIMULATION, guid.as_ptr(), url, &callbacks, 0, 0).is_null());
            assert!(
                (api.fmi2Instantiate)(name.as_ptr(), MODEL_EXCHANGE, guid.as_ptr(), url, &callbacks, 0, 0).is_null()
            );
            assert!((api.fmi2Instantiate)(name.as_ptr(), CO_SIMULATION, ptr::null(), url, &callbacks, 0, 0).is_null());
            // Any resource location, NULL included, is accepted.
            let c = (api.fmi2Instantiate)(name.as_ptr(), CO_SIMULATION, guid.as_ptr(), ptr::null(), &callbacks, 0, 0);
            assert!(!c.is_null());
            (api.fmi2FreeInstance)(c);
        }
        let texts: Vec<String> = log.0.lock().unwrap().iter().map(|m| m.text.clone()).collect();
        for expected in [
            "instanceName is NULL, empty or blank",
            "fmuType 0 is not fmi2CoSimulation",
            "GUID \"NULL\" does not match",
        ] {
            assert!(texts.iter().any(|t| t.contains(expected)), "expected {expected:?} in {texts:?}");
        }
    });
}

#[test]
fn a_null_component_is_an_error() {
    for_each_fmu(|fmu, _| {
        let api = &fmu.api;
        let c = ptr::null_mut();
        // SAFETY: NULL components are checked before use; the other arguments are never read.
        unsafe {
            assert_eq!((api.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0), ERROR);
            assert_eq!((api.fmi2EnterInitializationMode)(c), ERROR);
            assert_eq!((api.fmi2DoStep)(c, 0.0, 1e-3, 0), ERROR);
            assert_eq!((api.fmi2GetReal)(c, &0, 1, &mut 0.0), ERROR);
            assert_eq!((api.fmi2SetFMUstate)(c, ptr::null_mut()), ERROR);
            assert_eq!((api.fmi2Reset)(c), ERROR);
            (api.fmi2FreeInstance)(c);
        }
    });
}

#[test]
fn null_arrays_unknown_and_mistyped_references() {
    for_each_fmu(|fmu, s| {
        let (output, input, enumeration) = (fmu.vr(s.output), fmu.vr(s.input), fmu.vr(s.enumeration.0));
        type Call = fn(&Instance, [u32; 3]) -> Status;
        let cases: [(String, Call); 6] = [
            // SAFETY (each): a live instance; NULL arrays are checked before use.
            ("vr[] is NULL".into(), |i, _| unsafe { (i.api().fmi2GetReal)(i.c, ptr::null(), 1, &mut 0.0) }),
            ("value[] is NULL".into(), |i, [x, ..]| unsafe { (i.api().fmi2GetReal)(i.c, &x, 1, ptr::null_mut()) }),
            ("value[] is NULL".into(), |i, [_, u, _]| unsafe { (i.api().fmi2SetReal)(i.c, &u, 1, ptr::null()) }),
            ("unknown value reference 999".into(), |i, _| i.get_real(&[999]).0),
            (format!("variable {} is a Real, not a Integer", s.output), |i, [x, ..]| i.get_integer(&[x]).0),
            (format!("variable {} is a Integer, not a Real", s.enumeration.0), |i, [.., e]| i.get_real(&[e]).0),
        ];
        for (expected, call) in cases {
            let i = fmu.initialized("arrays");
            assert_error(&i, call(&i, [output, input, enumeration]), &expected);
        }
        let i = fmu.initialized("empty");
        // SAFETY: no element is read when the count is zero.
        assert_eq!(unsafe { (i.api().fmi2GetReal)(i.c, ptr::null(), 0, ptr::null_mut()) }, OK);
    });
}

#[test]
fn values_are_checked_when_set() {
    for_each_fmu(|fmu, s| {
        let (input, (fixed, value)) = (fmu.vr(s.input), s.fixed);
        let i = fmu.initialized("fixed");
        assert_error(
            &i,
            i.set_real(&[fmu.vr(fixed)], &[value]),
            &format!("variable {fixed} cannot be set in state stepComplete"),
        );
        for (value, expected) in [
            (f64::NAN, format!("variable {} = NaN is not finite", s.input)),
            (1e30, format!("variable {} = 1000000000000000000000000000000 is outside its range", s.input)),
        ] {
            let i = fmu.initialized("inputs");
            assert_error(&i, i.set_real(&[input], &[value]), &expected);
        }
        let (parameter, _, _) = s.invalid[0];
        let i = fmu.instantiate("range");
        assert_error(
            &i,
            i.set_real(&[fmu.vr(parameter)], &[-1.0]),
            &format!("variable {parameter} = -1 is outside its range [0, inf]"),
        );
        let i = fmu.instantiate("enumeration");
        let (name, range) = s.enumeration;
        assert_error(
            &i,
            i.set_integer(&[fmu.vr(name)], &[7]),
            &format!("variable {name} = 7 is outside its range {range}"),
        );
    });
}

#[test]
fn parameters_are_checked_at_initialization() {
    for_each_fmu(|fmu, s| {
        for &(name, value, expected) in s.invalid {
            let i = fmu.instantiate("parameters");
            assert_eq!(i.set_real(&[fmu.vr(name)], &[value]), OK, "parameters are settable after instantiation");
            assert_eq!(i.setup_experiment(0.0, None), OK);
            assert_eq!(i.enter_initialization_mode(), OK);
            assert_error(&i, i.exit_initialization_mode(), &format!("parameter {expected} = {value}"));
            // The instance still serves a reset, after which the start values hold again.
            assert_eq!(i.reset(), OK);
            assert_eq!(i.setup_experiment(0.0, None), OK);
            assert_eq!(i.enter_initialization_mode(), OK);
            assert_eq!(i.exit_initialization_mode(), OK, "{:?}", i.errors());
        }
    });
}

#[test]
fn steps_must_start_now_be_positive_and_end_before_the_stop_time() {
    for_each_fmu(|fmu, _| {
        let cases: [(f64, f64, &str); 5] = [
            (0.0, 0.0, "communication step size 0 is not a positive finite number"),
            (0.0, -1e-3, "communication step size -0.001 is not a positive finite number"),
            (0.0, f64::NAN, "communication step size NaN"),
            (0.5, 1e-3, "communication point 0.5 is not the current time 0"),
            (0.0, 2.0, "step to 2 goes past the stop time 1"),
        ];
        for (t, h, expected) in cases {
            let i = fmu.instantiate("steps");
            assert_eq!(i.setup_experiment(0.0, Some(1.0)), OK);
            assert_eq!(i.enter_initialization_mode(), OK);
            assert_eq!(i.exit_initialization_mode(), OK);
            assert_error(&i, i.do_step(t, h), expected);
        }
        // A communication point off by less than the tolerance is the current time.
        let i = fmu.initialized("jitter");
        assert_eq!(i.do_step(0.0, 0.1), OK);
        assert_eq!(i.do_step(0.1 + 1e-17, 0.1), OK, "{:?}", i.errors());
    });
}

#[test]
fn messages_are_data_and_categories_are_honoured() {
    for_each_fmu(|fmu, s| {
        let i = Instance::new(fmu, "%s%n%x", &fmu.guid(), false).unwrap();
        assert!(i.messages().is_empty(), "no debug messages without loggingOn");
        assert_eq!(i.get_real(&[fmu.vr(s.output)]).0, ERROR, "illegal before initialization");
        let messages = i.messages();
        assert_eq!(messages.len(), 1);
        assert_eq!(messages[0].format, "%s", "the message is an argument, never the format");
        assert_eq!(messages[0].instance, "%s%n%x");
        assert_eq!(messages[0].category, "logStatusError");

        let set = |i: &Instance, on: i32, names: &[&std::ffi::CStr]| {
            let pointers: Vec<Str> = names.iter().map(|n| n.as_ptr()).collect();
            // SAFETY: an array of NUL-terminated strings.
            unsafe { (i.api().fmi2SetDebugLogging)(i.c, on, pointers.len(), pointers.as_ptr()) }
        };
        let i = fmu.instantiate("categories");
        assert_eq!(set(&i, 0, &[c"logStatusError"]), OK);
        assert_eq!(i.get_real(&[999]).0, ERROR);
        assert!(i.messages().iter().any(|m| m.text == "fmi2GetReal"), "logCalls stays on");
        assert!(!i.messages().iter().any(|m| m.category == "logStatusError"), "logStatusError was switched off");

        let i = Instance::new(fmu, "calls", &fmu.guid(), false).unwrap();
        assert_eq!(set(&i, 1, &[c"logCalls"]), OK);
        i.enter_initialization_mode();
        assert!(i.messages().iter().any(|m| m.category == "logCalls" && m.text == "fmi2EnterInitializationMode"));
        assert!(!i.messages().iter().any(|m| m.category == "logEvents"), "logEvents stays off");
        assert_error(&i, set(&i, 1, &[c"logEverything"]), "unknown log category \"logEverything\"");
    });
}
