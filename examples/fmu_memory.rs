//! Drives an unpacked FMU's library through its C API, for the memory checks of
//! `scripts/valgrind`: `cycles N` makes N instantiate/initialize/step/free cycles of any FMU
//! (start values, one step of 1 ms, every other instance terminated first); `transient T_ON
//! T_END` co-simulates the Kloss drive of docs/model.md (synchronous speed 104.72 rad/s, breakdown
//! moment 60 N·m at slip 0.25, negative sense) with the screen (input M, output omega) from
//! rest, switched off at T_ON and coasting to T_END, at a communication step of 1 ms. The
//! moment and the speed form an algebraic loop broken with a zero-order hold (the speed at t_k
//! gives the moment over [t_k, t_k + h]). Every status is checked; any failure exits non-zero.
//!
//! Usage: fmu_memory <unpacked FMU directory> cycles N | transient T_ON T_END

use std::ffi::{c_char, c_int, c_void, CString};
use std::path::Path;
use std::process::exit;

type Component = *mut c_void;
type Logger = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

#[repr(C)]
struct Callbacks {
    logger: Option<Logger>,
    allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, c_int)>,
    component_environment: *mut c_void,
}

/// Ignores messages (the FMU passes its text as the argument of "%s"; nothing is read here).
unsafe extern "C" fn quiet(_: *mut c_void, _: *const c_char, _: c_int, _: *const c_char, _: *const c_char) {}

type Fixed = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

struct Fmi {
    instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const Callbacks,
        c_int,
        c_int,
    ) -> Component,
    free: unsafe extern "C" fn(Component),
    setup: unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> c_int,
    enter: unsafe extern "C" fn(Component) -> c_int,
    exit_init: unsafe extern "C" fn(Component) -> c_int,
    terminate: unsafe extern "C" fn(Component) -> c_int,
    set_real: unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> c_int,
    get_real: unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> c_int,
    do_step: unsafe extern "C" fn(Component, f64, f64, c_int) -> c_int,
    _library: libloading::Library,
}

fn fail(message: String) -> ! {
    eprintln!("fmu_memory: {message}");
    exit(1)
}

/// The attribute `name="..."` of the element that declares `variable`, from the modelDescription.
fn attribute<'a>(xml: &'a str, anchor: &str, name: &str) -> &'a str {
    let at = xml.find(anchor).unwrap_or_else(|| fail(format!("no {anchor} in modelDescription.xml")));
    let rest = &xml[at..];
    let key = format!(" {name}=\"");
    let start = rest.find(&key).unwrap_or_else(|| fail(format!("no {name} after {anchor}"))) + key.len();
    &rest[start..start + rest[start..].find('"').expect("a closing quote")]
}

fn load(dir: &Path) -> (Fmi, String, String, String) {
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap_or_else(|e| fail(format!("{e}")));
    let id = attribute(&xml, "<CoSimulation", "modelIdentifier").to_owned();
    let guid = attribute(&xml, "<fmiModelDescription", "guid").to_owned();
    let library_path = dir.join("binaries/linux64").join(format!("{id}.so"));
    // SAFETY: loading the FMU's library runs only its initialisers.
    let library = unsafe { libloading::Library::new(&library_path) }.unwrap_or_else(|e| fail(format!("{e}")));
    macro_rules! get {
        ($name:literal) => {
            // SAFETY: the symbol has the type of the FMI 2.0 header.
            *unsafe { library.get(concat!($name, "\0").as_bytes()) }.unwrap_or_else(|e| fail(format!("{e}")))
        };
    }
    let fmi = Fmi {
        instantiate: get!("fmi2Instantiate"),
        free: get!("fmi2FreeInstance"),
        setup: get!("fmi2SetupExperiment"),
        enter: get!("fmi2EnterInitializationMode"),
        exit_init: get!("fmi2ExitInitializationMode"),
        terminate: get!("fmi2Terminate"),
        set_real: get!("fmi2SetReal"),
        get_real: get!("fmi2GetReal"),
        do_step: get!("fmi2DoStep"),
        _library: library,
    };
    (fmi, id, guid, xml)
}

fn vr(xml: &str, name: &str) -> u32 {
    attribute(xml, &format!("name=\"{name}\""), "valueReference").parse().expect("a number")
}

fn ok(what: &str, status: c_int) {
    if status != 0 {
        fail(format!("{what} returned status {status}"));
    }
}

/// A new instance, initialized with the start values.
fn initialized(fmi: &Fmi, guid: &CString, callbacks: &Callbacks) -> Component {
    // SAFETY: valid strings and callbacks that outlive the instance.
    unsafe {
        let c = (fmi.instantiate)(c"memory".as_ptr(), 1, guid.as_ptr(), std::ptr::null(), callbacks, 0, 0);
        if c.is_null() {
            fail("fmi2Instantiate returned NULL".into());
        }
        ok("fmi2SetupExperiment", (fmi.setup)(c, 0, 0.0, 0.0, 0, 0.0));
        ok("fmi2EnterInitializationMode", (fmi.enter)(c));
        ok("fmi2ExitInitializationMode", (fmi.exit_init)(c));
        c
    }
}

/// The Kloss moment at shaft speed `omega` (docs/model.md, "Drives"), N·m.
fn kloss(omega: f64) -> f64 {
    let (omega_s, m_k, s_k) = (-104.72, -60.0, 0.25);
    let s = (omega_s - omega) / omega_s;
    2.0 * m_k * s * s_k / (s * s + s_k * s_k)
}

fn usage() -> ! {
    fail("usage: fmu_memory <unpacked FMU directory> cycles N | transient T_ON T_END".into())
}

fn number<T: std::str::FromStr>(s: &str) -> T {
    s.parse().unwrap_or_else(|_| usage())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 4 {
        usage();
    }
    let (fmi, id, guid, xml) = load(Path::new(&args[1]));
    let guid = CString::new(guid).expect("a GUID without NUL");
    // SAFETY: the two function types differ only in the variadic tail, which `quiet` never reads.
    let logger = unsafe { std::mem::transmute::<Fixed, Logger>(quiet) };
    let callbacks = Callbacks {
        logger: Some(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    match args[2].as_str() {
        "cycles" => {
            let n: usize = number(&args[3]);
            for k in 0..n {
                let c = initialized(&fmi, &guid, &callbacks);
                // SAFETY: a live instance, freed at the end of the cycle.
                unsafe {
                    ok("fmi2DoStep", (fmi.do_step)(c, 0.0, 1e-3, 1));
                    if k % 2 == 0 {
                        ok("fmi2Terminate", (fmi.terminate)(c));
                    }
                    (fmi.free)(c);
                }
            }
            println!("{id}: {n} instantiate/initialize/step/free cycles");
        }
        "transient" if args.len() == 5 => {
            let (t_on, t_end): (f64, f64) = (number(&args[3]), number(&args[4]));
            let (m, omega) = (vr(&xml, "M"), vr(&xml, "omega"));
            let h = 1e-3;
            let c = initialized(&fmi, &guid, &callbacks);
            let (mut speed, mut top) = (0.0, 0.0f64);
            let steps = (t_end / h).round() as usize;
            for k in 0..steps {
                let t = k as f64 * h;
                let moment = if t < t_on { kloss(speed) } else { 0.0 };
                // SAFETY: a live instance and one value each.
                unsafe {
                    ok("fmi2SetReal", (fmi.set_real)(c, &m, 1, &moment));
                    ok("fmi2DoStep", (fmi.do_step)(c, t, h, 1));
                    ok("fmi2GetReal", (fmi.get_real)(c, &omega, 1, &mut speed));
                }
                top = top.max(speed.abs());
            }
            // SAFETY: a live instance, not used after this.
            unsafe {
                ok("fmi2Terminate", (fmi.terminate)(c));
                (fmi.free)(c);
            }
            println!(
                "{id}: transient to {t_end} s, drive off at {t_on} s: top speed {top:.2} rad/s, final {speed:.3} rad/s"
            );
            if top < 50.0 {
                fail(format!("the drive never ran the vibrator up (top speed {top} rad/s)"));
            }
        }
        _ => usage(),
    }
}
