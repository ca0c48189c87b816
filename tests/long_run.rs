//! A long run: hours of simulated time with a randomly changing drive moment keep the memory
//! constant, and once the drive is removed the machine returns to its rest state.
//!
//! The library is linked, so that a counting allocator sees every byte the FMU holds: after a
//! warm-up, the bytes in use must be the same at every check, through steps, input changes and
//! FMU states taken, serialized and freed; the resident set must not grow either.
//! `LONG_RUN_SECONDS` sets the driven time (default 120 s; `scripts/long-run` runs 3600 s).

use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::CString;
use std::ptr::null_mut;
use std::sync::atomic::{AtomicIsize, Ordering};
use SuspendedScreen::fmi2::*;
use SuspendedScreen::variables::DESCRIPTION;

struct Counting;

static IN_USE: AtomicIsize = AtomicIsize::new(0);

// SAFETY: forwards to the system allocator; only counts on the side.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        IN_USE.fetch_add(layout.size() as isize, Ordering::Relaxed);
        // SAFETY: the caller's layout, passed on.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        IN_USE.fetch_sub(layout.size() as isize, Ordering::Relaxed);
        // SAFETY: memory from System.alloc with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn vr(name: &str) -> u32 {
    DESCRIPTION.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no {name}")).vr
}

/// The resident set size of this process, bytes.
fn resident() -> usize {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: usize = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4096
}

/// SplitMix64, for a reproducible random drive.
struct Random(u64);

impl Random {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

unsafe extern "C" fn quiet(_: *mut std::ffi::c_void, _: *const i8, _: i32, _: *const i8, _: *const i8) {}

const H: f64 = 1e-3;
/// The coordinates and their rates, read at every check.
const WATCHED: [&str; 8] = ["x", "y", "alpha", "phi", "omega", "x_dot", "y_dot", "alpha_dot"];

/// An instance stepping by `H` from 0, the drive moment `M` set before each step. The callbacks
/// and the GUID live as long as the instance.
struct Run {
    c: fmi2_export::c_types::Fmi2Component,
    m: u32,
    t: f64,
    k: u64,
    _callbacks: Box<fmi2_export::c_types::Fmi2CallbackFunctions>,
    _guid: CString,
}

impl Run {
    /// An instance through its initialization, with a logger that says nothing.
    fn initialized() -> Run {
        type Fixed = unsafe extern "C" fn(*mut std::ffi::c_void, *const i8, i32, *const i8, *const i8);
        // SAFETY: the logger ignores its variadic tail (see tests/common/logger.rs for the convention).
        let logger = unsafe { std::mem::transmute::<Fixed, fmi2_export::c_types::Fmi2CallbackLogger>(quiet) };
        let callbacks = Box::new(fmi2_export::c_types::Fmi2CallbackFunctions {
            logger: Some(logger),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: null_mut(),
        });
        let guid = CString::new(DESCRIPTION.guid).unwrap();
        // SAFETY: valid strings and callbacks, which outlive the instance (fields of the run).
        unsafe {
            let c = fmi2Instantiate(c"long".as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &*callbacks, 0, 0);
            assert!(!c.is_null());
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(fmi2EnterInitializationMode(c), 0);
            assert_eq!(fmi2ExitInitializationMode(c), 0);
            Run { c, m: vr("M"), t: 0.0, k: 0, _callbacks: callbacks, _guid: guid }
        }
    }

    /// One step with the drive moment `moment`.
    fn step(&mut self, moment: f64) {
        // SAFETY: a live instance, a value reference and a value of one element each.
        unsafe {
            assert_eq!(fmi2SetReal(self.c, &self.m, 1, &moment), 0);
            assert_eq!(fmi2DoStep(self.c, self.t, H, 1), 0, "step at t = {}", self.t);
        }
        self.k += 1;
        self.t = self.k as f64 * H;
    }

    fn get(&self, vrs: &[u32], values: &mut [f64]) {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: a live instance, arrays of vrs.len() elements.
        unsafe { assert_eq!(fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()), 0) };
    }

    /// An FMU state taken, serialized and freed.
    fn state_round_trip(&self) {
        let mut state = null_mut();
        let mut size = 0;
        // SAFETY: a live instance; the state is freed here, the buffer has its size.
        unsafe {
            assert_eq!(fmi2GetFMUstate(self.c, &mut state), 0);
            assert_eq!(fmi2SerializedFMUstateSize(self.c, state, &mut size), 0);
            let mut bytes = vec![0u8; size];
            assert_eq!(fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr().cast(), size), 0);
            drop(bytes);
            assert_eq!(fmi2FreeFMUstate(self.c, &mut state), 0);
        }
    }
}

impl Drop for Run {
    fn drop(&mut self) {
        // SAFETY: the live instance, not used after this.
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// `driven` seconds of a random moment: every 10 s an FMU state taken, serialized and freed,
/// then the memory checked against the warm-up's (bytes in use equal, resident set within 1 MiB).
fn drive_randomly(run: &mut Run, driven: f64) {
    let watched = WATCHED.map(vr);
    let mut now = [0.0; 8];
    let mut random = Random(7);
    let (mut moment, mut next_change) = (0.0, 0.0);
    let warm_up = (driven / 10.0).max(10.0);
    let mut baseline: Option<(isize, usize)> = None;
    let mut checks = 0;
    let mut top_speed = 0.0f64;
    while run.t < driven {
        if run.t >= next_change {
            // A new moment in [-50, 50] N·m, held for 0.2 to 5 s.
            moment = 100.0 * random.unit() - 50.0;
            next_change = run.t + 0.2 + 4.8 * random.unit();
        }
        run.step(moment);
        if run.k.is_multiple_of(10_000) {
            run.state_round_trip();
            run.get(&watched, &mut now);
            top_speed = top_speed.max(now[4].abs());
            let (t, usage) = (run.t, (IN_USE.load(Ordering::Relaxed), resident()));
            match baseline {
                None if t >= warm_up => baseline = Some(usage),
                None => {}
                Some((bytes, rss)) => {
                    checks += 1;
                    assert_eq!(usage.0, bytes, "bytes in use at t = {t} s, after {bytes} at warm-up");
                    assert!(usage.1 <= rss + (1 << 20), "resident set {} B at t = {t} s, {rss} B at warm-up", usage.1);
                }
            }
        }
    }
    assert!(checks >= 2, "only {checks} memory checks after the warm-up");
    assert!(top_speed > 10.0, "the random drive never moved the vibrator: {top_speed} rad/s");
}

/// The drive removed: the machine coasts until `end`; its mechanical energy never rises. Returns
/// the energy at removal and at the end, and the means after `from` of x, y, alpha and of the
/// cosine and sine of phi's offset from `rest`.
fn coast(run: &mut Run, from: f64, end: f64, rest: &[f64; 8]) -> (f64, f64, [f64; 5]) {
    let watched = WATCHED.map(vr);
    let mut now = [0.0; 8];
    let energy = [vr("E_mech")];
    let mut e = [0.0];
    run.get(&energy, &mut e);
    let (e_removed, mut e_last) = (e[0], e[0]);
    let mut sums = [0.0; 5];
    let mut samples = 0.0;
    while run.t < end {
        run.step(0.0);
        let t = run.t;
        if run.k.is_multiple_of(1000) {
            run.get(&energy, &mut e);
            assert!(e[0] <= e_last + 1e-9 * e_last.abs(), "E_mech rose from {e_last} J to {} J at t = {t} s", e[0]);
            e_last = e[0];
        }
        if t > from && run.k.is_multiple_of(10) {
            run.get(&watched, &mut now);
            let dphi = now[3] - rest[3];
            for (sum, value) in sums.iter_mut().zip([now[0], now[1], now[2], dphi.cos(), dphi.sin()]) {
                *sum += value;
            }
            samples += 1.0;
        }
    }
    (e_removed, e_last, sums.map(|s| s / samples))
}

#[test]
fn hours_of_random_drive_keep_memory_constant_and_the_rest_state() {
    let driven: f64 = std::env::var("LONG_RUN_SECONDS").ok().and_then(|s| s.parse().ok()).unwrap_or(120.0);
    let settle = 120.0;
    let mut run = Run::initialized();
    let mut rest = [0.0; 8];
    run.get(&WATCHED.map(vr), &mut rest);
    drive_randomly(&mut run, driven);

    // The drive removed: the machine coasts. Its mechanical energy only falls (it has no lower
    // bound at the rest state: the feed transported down the slope took potential energy), and
    // it swings about the rest state it started from: the means of the coordinates over the
    // last `WINDOW` seconds are the rest values (the rope-pendulum mode and the swinging
    // unbalance are barely damped, so the swing itself outlasts any practical wait).
    const WINDOW: f64 = 60.0;
    let (e_removed, e_last, mean) = coast(&mut run, driven + settle, driven + settle + WINDOW, &rest);
    let phi_offset = mean[4].atan2(mean[3]);
    println!("E_mech {e_removed} J at removal, {e_last} J at the end; rest {:?}; means x {:.3e} y {:.3e} alpha {:.3e}, phi offset {phi_offset:.3e}", &rest[..3], mean[0] - rest[0], mean[1] - rest[1], mean[2] - rest[2]);
    assert!(e_last < e_removed, "the coasting machine lost no energy: {e_removed} J -> {e_last} J");
    // Tolerances: the remaining swing biases the means (x, y by about A²/4l for a swing of
    // amplitude A on ropes of length l), and a rope at rest holds any elongation between its
    // hysteresis branches, so the rest position is a small set, not a point.
    let tolerances = [("x", 2e-3), ("y", 2e-3), ("alpha", 2e-4)];
    for (n, (name, tolerance)) in tolerances.iter().enumerate() {
        let offset = mean[n] - rest[n];
        assert!(
            offset.abs() <= *tolerance,
            "{name}: mean {} vs rest {}: offset {offset:e} > {tolerance}",
            mean[n],
            rest[n]
        );
    }
    assert!(phi_offset.abs() <= 0.05, "the unbalance swings about {phi_offset} rad off its rest angle");
}
