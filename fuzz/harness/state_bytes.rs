//! Arbitrary bytes for `fmi2DeSerializeFMUstate`: raw, resealed with the format's checksum so
//! that the parser behind it is reached, and forged from a real state (edits in the model's part
//! or in the simulator's snapshot at its end, the checksum resealed). Whatever is accepted must restore,
//! step or fail cleanly, and serialize back to the same bytes.

use super::fmu::*;
use super::input::Input;
use super::oracle::{check, Expect, Function, State, Tally};
use std::ffi::{c_char, c_void};
use std::ptr::null_mut;
use std::sync::OnceLock;

const CHECKSUM: usize = 16;
const MAGIC: &[u8] = b"FMI2STAT";
const FORMAT_VERSION: u32 = 5;
/// The modelIdentifier the envelope names after the GUID.
const IDENTIFIER: &str = "SuspendedScreen";

/// FNV-1a 128, the checksum of the FMU state format.
pub fn fnv1a_128(bytes: &[u8]) -> u128 {
    bytes.iter().fold(0x6c62272e07bb014262b821756295c58d, |h, &b| {
        (h ^ u128::from(b)).wrapping_mul(0x0000000001000000000000000000013b)
    })
}

fn reseal(body: &mut Vec<u8>) {
    let checksum = fnv1a_128(body);
    body.extend_from_slice(&checksum.to_le_bytes());
}

fn u32_at(b: &[u8], at: usize) -> Option<usize> {
    Some(u32::from_le_bytes(b.get(at..at + 4)?.try_into().ok()?) as usize)
}

/// A real state: an instance driven for 50 ms, serialized; with where its model part and the
/// simulator's snapshot start.
pub struct Real {
    pub bytes: Vec<u8>,
    pub model_at: usize,
    pub snapshot_at: usize,
}

pub fn real_state() -> &'static Real {
    static REAL: OnceLock<Real> = OnceLock::new();
    REAL.get_or_init(|| {
        let i = Instance::new("source", guid(), false).expect("instantiation");
        let m = variables().into_iter().find(|v| v.causality == Causality::Input).expect("an input").vr;
        let mut state = null_mut();
        let mut size = 0;
        // SAFETY: a live instance, valid arrays and output arguments.
        let bytes = unsafe {
            assert_eq!(f::fmi2SetupExperiment(i.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(f::fmi2EnterInitializationMode(i.c), OK);
            assert_eq!(f::fmi2ExitInitializationMode(i.c), OK);
            assert_eq!(f::fmi2SetReal(i.c, &m, 1, &-20.0), OK);
            for n in 0..50 {
                assert_eq!(f::fmi2DoStep(i.c, f64::from(n) * 1e-3, 1e-3, 1), OK);
            }
            assert_eq!(f::fmi2GetFMUstate(i.c, &mut state), OK);
            assert_eq!(f::fmi2SerializedFMUstateSize(i.c, state, &mut size), OK);
            let mut bytes = vec![0u8; size];
            assert_eq!(f::fmi2SerializeFMUstate(i.c, state, bytes.as_mut_ptr().cast(), size), OK);
            bytes
        };
        let body = bytes.len() - CHECKSUM;
        let model_at =
            (MAGIC.len()..body).find(|&p| u32_at(&bytes, p) == Some(body - p - 4)).expect("a model part") + 4;
        // The simulator's snapshot, of a fixed length, ends the model part.
        let snapshot_at = body - screen_model::SNAPSHOT_LEN;
        assert!(snapshot_at > model_at, "a snapshot at the end of the model part");
        Real { bytes, model_at, snapshot_at }
    })
}

/// Special values written over eight bytes of a forged state.
const SPECIAL: [f64; 10] = [f64::NAN, f64::INFINITY, -f64::INFINITY, 0.0, -0.0, 1e308, -1e308, 5e-324, 1e6, -1.0];

/// The bytes a case hands to `fmi2DeSerializeFMUstate`, whether their envelope is valid, and
/// what was forged in a real state (offsets from the start of the model part or the snapshot).
fn bytes_of(input: &mut Input) -> (Vec<u8>, bool, String) {
    let mut forged = String::new();
    match input.below(5) {
        0 => (input.rest().to_vec(), false, forged),
        1 => {
            let mut b = input.rest().to_vec();
            reseal(&mut b);
            (b, false, forged)
        }
        2 => {
            let mut b = MAGIC.to_vec();
            b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
            b.extend_from_slice(&(guid().len() as u32).to_le_bytes());
            b.extend_from_slice(guid().as_bytes());
            b.extend_from_slice(&(IDENTIFIER.len() as u32).to_le_bytes());
            b.extend_from_slice(IDENTIFIER.as_bytes());
            b.extend_from_slice(input.rest());
            reseal(&mut b);
            (b, false, forged)
        }
        mode => {
            let real = real_state();
            let mut b = real.bytes[..real.bytes.len() - CHECKSUM].to_vec();
            let (from, to) = if mode == 3 { (real.model_at, real.snapshot_at) } else { (real.snapshot_at, b.len()) };
            for _ in 0..input.below(4) {
                let at = from + usize::from(u16::from_le_bytes([input.byte(), input.byte()])) % (to - from);
                let value = if input.bool() { input.pick(&SPECIAL).to_le_bytes() } else { [input.byte(); 8] };
                let end = (at + 8).min(to);
                b[at..end].copy_from_slice(&value[..end - at]);
                let part = if mode == 3 { "model part" } else { "snapshot" };
                forged += &format!(
                    "{part}[{}..{}] = {:?} ({:e}); ",
                    at - from,
                    end - from,
                    &value[..end - at],
                    f64::from_le_bytes(value)
                );
            }
            reseal(&mut b);
            (b, true, forged)
        }
    }
}

/// A fresh instance, the oracle's tally of its calls and the state the oracle follows.
struct Case {
    i: Instance,
    tally: Tally,
    state: State,
}

impl Case {
    /// `s`, the status of `function`, checked against `expect` and the instance's log.
    fn checked(&mut self, function: Function, expect: Expect, s: Status) -> Result<Status, String> {
        self.state = check(&mut self.tally, function, expect, self.state, s, &self.i.take_messages(), Some(true))?;
        Ok(s)
    }

    /// Through initialization, unchecked (a valid sequence).
    fn initialize(&mut self) {
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(f::fmi2SetupExperiment(self.i.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(f::fmi2EnterInitializationMode(self.i.c), OK);
            assert_eq!(f::fmi2ExitInitializationMode(self.i.c), OK);
        }
        self.i.take_messages();
        self.state = State::StepComplete;
    }

    /// `fmi2DeSerializeFMUstate` of `bytes`: its status and the handle it gave.
    fn deserialize(&mut self, bytes: &[u8], envelope_valid: bool) -> Result<(Status, *mut c_void), String> {
        let mut handle = null_mut();
        // SAFETY: `bytes.len()` bytes and an output argument.
        let s =
            unsafe { f::fmi2DeSerializeFMUstate(self.i.c, bytes.as_ptr().cast::<c_char>(), bytes.len(), &mut handle) };
        let expect = Expect::Is(if envelope_valid { OK } else { ERROR });
        if bytes.len() > CHECKSUM
            && fnv1a_128(&bytes[..bytes.len() - CHECKSUM]).to_le_bytes() == bytes[bytes.len() - CHECKSUM..]
        {
            // Resealed bytes that happen to form a valid envelope may be accepted.
            self.checked(Function::DeSerializeFmuState, if envelope_valid { expect } else { Expect::OkOrError }, s)?;
        } else {
            self.checked(Function::DeSerializeFmuState, expect, s)?;
        }
        Ok((s, handle))
    }

    /// The state of `handle` serialized again: its bytes.
    fn serialized(&mut self, handle: *mut c_void) -> Result<Vec<u8>, String> {
        let mut size = 0;
        // SAFETY: an output argument and a buffer of `size` bytes.
        unsafe {
            let s = f::fmi2SerializedFMUstateSize(self.i.c, handle, &mut size);
            self.checked(Function::SerializedFmuStateSize, Expect::Is(OK), s)?;
            let mut copy = vec![0u8; size];
            let s = f::fmi2SerializeFMUstate(self.i.c, handle, copy.as_mut_ptr().cast(), size);
            self.checked(Function::SerializeFmuState, Expect::Is(OK), s)?;
            Ok(copy)
        }
    }

    /// After a restore: the outputs read and a step taken, four times; each output finite.
    fn read_and_step(&mut self, unchanged: bool, forged: &str) -> Result<(), String> {
        let outputs: Vec<u32> = variables().iter().filter(|v| v.causality == Causality::Output).map(|v| v.vr).collect();
        let mut values = vec![0.0; outputs.len()];
        let mut now = 0.0;
        // SAFETY: an output argument.
        let s = unsafe { f::fmi2GetRealStatus(self.i.c, 2, &mut now) };
        self.checked(Function::GetRealStatus, Expect::Is(OK), s)?;
        let expect = if unchanged { Expect::Is(OK) } else { Expect::OkOrError };
        for n in 0..4 {
            // SAFETY: arrays of outputs.len() elements.
            let s = unsafe { f::fmi2GetReal(self.i.c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()) };
            if self.checked(Function::GetReal, expect, s)? == OK {
                if let Some((vr, x)) = outputs.iter().zip(&values).find(|(_, x)| !x.is_finite()) {
                    return Err(format!("after {n} steps from a restored state, output {vr} = {x}; forged: {forged}"));
                }
            }
            if self.state != State::StepComplete {
                break;
            }
            // SAFETY: a live instance.
            let s = unsafe { f::fmi2DoStep(self.i.c, now, 1e-3, 0) };
            if self.checked(Function::DoStep, expect, s)? == OK {
                now += 1e-3;
            }
        }
        Ok(())
    }
}

/// One case: deserialize into a fresh instance (initialized or not), restore, read, step.
pub fn run(bytes: &[u8]) -> Result<Tally, String> {
    let mut input = Input::new(bytes);
    let initialized = input.bool();
    let (bytes, envelope_valid, forged) = bytes_of(&mut input);
    let i = Instance::new("deserialize", guid(), false).ok_or("fmi2Instantiate returned NULL")?;
    let mut case = Case { i, tally: Tally::default(), state: State::Instantiated };
    if initialized {
        case.initialize();
    }
    let (s, handle) = case.deserialize(&bytes, envelope_valid)?;
    if s != OK {
        return Ok(case.tally);
    }
    if case.serialized(handle)? != bytes {
        return Err("a deserialized state does not serialize back to its bytes".into());
    }
    // SAFETY: a handle of this instance.
    let s = unsafe { f::fmi2SetFMUstate(case.i.c, handle) };
    let unchanged = bytes == real_state().bytes;
    case.checked(Function::SetFmuState, if unchanged { Expect::Is(OK) } else { Expect::OkOrError }, s)?;
    if s != OK {
        return Ok(case.tally);
    }
    // The envelope of a real state says stepComplete; what follows must read and step cleanly.
    case.state = State::StepComplete;
    case.read_and_step(unchanged, &forged)?;
    Ok(case.tally)
}
