//! The step path does not allocate: fmi2SetReal, fmi2DoStep and fmi2GetReal, called through the
//! exported functions of the library (linked, so that this binary's allocator counts).

mod common;

use common::logger::counter;
use common::CallbackFunctions;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};
use SuspendedScreen::fmi2::*;
use SuspendedScreen::variables::DESCRIPTION;

struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator; only counts on the side.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCATIONS.with(|n| n.set(n.get() + 1));
        }
        // SAFETY: the caller's layout, passed on.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: memory from System.alloc with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn vr(name: &str) -> u32 {
    DESCRIPTION.variables.iter().find(|v| v.name == name).unwrap().vr
}

#[test]
fn stepping_and_reading_do_not_allocate() {
    let messages = AtomicUsize::new(0);
    let callbacks = CallbackFunctions {
        logger: Some(counter()),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: (&messages as *const AtomicUsize).cast_mut().cast(),
    };
    let outputs: Vec<u32> =
        DESCRIPTION.variables.iter().filter(|v| v.causality == fmi2_export::Causality::Output).map(|v| v.vr).collect();
    let mut values = vec![0.0; outputs.len()];
    let guid = std::ffi::CString::new(DESCRIPTION.guid).unwrap();
    let m = vr("M");
    // SAFETY: valid strings, callbacks and arrays; the instance is freed at the end.
    unsafe {
        let c = fmi2Instantiate(
            c"counted".as_ptr(),
            1,
            guid.as_ptr(),
            std::ptr::null(),
            (&callbacks as *const CallbackFunctions).cast(),
            0,
            1,
        );
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        COUNTING.with(|on| on.set(true));
        for n in 0..200 {
            let moment = -20.0 - 0.01 * n as f64;
            assert_eq!(fmi2SetReal(c, &m, 1, &moment), 0);
            assert_eq!(fmi2DoStep(c, n as f64 * 1e-3, 1e-3, 1), 0);
            assert_eq!(fmi2GetReal(c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()), 0);
        }
        COUNTING.with(|on| on.set(false));
        fmi2FreeInstance(c);
    }
    assert!(messages.load(Ordering::Relaxed) >= 600, "every call was logged on the way");
    assert_eq!(ALLOCATIONS.with(Cell::get), 0, "allocations in the step path");
}
