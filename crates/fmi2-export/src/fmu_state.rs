//! FMU states: the byte format (the same for `fmi2GetFMUstate` and for serialization, so a
//! serialized state is a copy of the bytes) and the states an instance has handed out.
//!
//! Format, little-endian: magic `FMI2STAT`, format version (u32), the model's GUID and its
//! modelIdentifier (each a u32 length and bytes), the instance state (u8), the clock, the model's bytes (u32 length and bytes),
//! then the FNV-1a 128 checksum of everything before it.

use crate::bytes::{ReadError, Reader, Writer};
use crate::c_types::Fmi2FmuState;
use crate::clock::Clock;
use crate::hash::fnv1a_128;
use crate::state::State;

const MAGIC: &[u8; 8] = b"FMI2STAT";
/// 2: the model's bytes carry the screen simulator's snapshot without a magic, version or
/// checksum of its own. 3: the parameters, settings and inputs once, the snapshot only what a
/// run changes (FMU version 0.4.0). 4: the modelIdentifier after the GUID, so that a state of
/// another model (another feed layout of the screen) is refused naming it (0.5.0). 5: the
/// screen's energy accounts in the order of its list of laws (0.5.1).
pub const FORMAT_VERSION: u32 = 5;
const CHECKSUM_LEN: usize = 16;

/// What a serialized FMU state holds besides the model's own bytes.
pub struct Envelope<'a> {
    pub state: State,
    pub clock: Clock,
    pub model: &'a [u8],
}

/// Why bytes are not an FMU state of this model.
#[derive(Debug, PartialEq, Eq)]
pub enum EnvelopeError {
    Bytes(ReadError),
    /// A state of another GUID: its model's identifier as the bytes name it, and this model's.
    WrongModel {
        found: String,
        ours: String,
    },
    /// A state of another format version than [`FORMAT_VERSION`], the one this build reads.
    Version(u32),
}

impl From<ReadError> for EnvelopeError {
    fn from(e: ReadError) -> Self {
        EnvelopeError::Bytes(e)
    }
}

/// Replaces `out` with the FMU state; `write_model` appends the model's bytes.
pub fn write(out: &mut Vec<u8>, model: Model, state: State, clock: &Clock, write_model: impl FnOnce(&mut Vec<u8>)) {
    out.clear();
    out.extend_from_slice(MAGIC);
    let mut w = Writer(out);
    w.u32(FORMAT_VERSION);
    w.bytes(model.guid.as_bytes());
    w.bytes(model.identifier.as_bytes());
    w.u8(state as u8);
    clock.write(&mut w);
    // The model's length is patched in once its bytes are written.
    let length_at = out.len();
    Writer(out).u32(0);
    write_model(out);
    let model_len = u32::try_from(out.len() - length_at - 4).expect("a model state is far below 4 GiB");
    out[length_at..length_at + 4].copy_from_slice(&model_len.to_le_bytes());
    let checksum = fnv1a_128(out);
    out.extend_from_slice(&checksum.to_le_bytes());
}

/// The model whose states these are.
#[derive(Clone, Copy)]
pub struct Model<'a> {
    pub guid: &'a str,
    pub identifier: &'a str,
}

/// Checks every part of `bytes` for `model`.
pub fn read<'a>(bytes: &'a [u8], model: Model) -> Result<Envelope<'a>, EnvelopeError> {
    let body_len = bytes.len().checked_sub(CHECKSUM_LEN).ok_or(ReadError::Truncated {
        offset: 0,
        needed: CHECKSUM_LEN,
        length: bytes.len(),
    })?;
    let (body, checksum) = bytes.split_at(body_len);
    if fnv1a_128(body).to_le_bytes() != checksum {
        return Err(ReadError::Invalid { offset: body_len, what: "checksum" }.into());
    }
    let mut r = Reader::new(body);
    if r.take(MAGIC.len())? != MAGIC {
        return Err(r.invalid_before(MAGIC.len(), "magic").into());
    }
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(EnvelopeError::Version(version));
    }
    let guid = r.bytes()?;
    let identifier = String::from_utf8_lossy(r.bytes()?).into_owned();
    if guid != model.guid.as_bytes() {
        return Err(EnvelopeError::WrongModel { found: identifier, ours: model.identifier.to_string() });
    }
    let state = *State::ALL
        .get(usize::from(r.u8()?))
        .filter(|s| **s != State::Fatal)
        .ok_or_else(|| r.invalid_before(1, "instance state"))?;
    let clock = Clock::read(&mut r)?;
    let model = r.bytes()?;
    r.finish()?;
    Ok(Envelope { state, clock, model })
}

/// The FMU states an instance has handed out. The importer holds their addresses as handles;
/// a handle is looked up here before use, so a foreign or freed one is rejected, not followed.
#[derive(Default)]
pub struct FmuStates {
    // Boxed so that a handle stays valid while others are added and removed.
    #[allow(clippy::vec_box)]
    states: Vec<Box<Vec<u8>>>,
}

impl FmuStates {
    fn handle(bytes: &Vec<u8>) -> Fmi2FmuState {
        (bytes as *const Vec<u8>).cast_mut().cast()
    }

    fn position(&self, handle: Fmi2FmuState) -> Option<usize> {
        self.states.iter().position(|b| Self::handle(b) == handle)
    }

    /// A new, empty state.
    pub fn create(&mut self) -> (Fmi2FmuState, &mut Vec<u8>) {
        self.states.push(Box::default());
        let bytes = self.states.last_mut().expect("just pushed");
        (Self::handle(bytes), bytes)
    }

    pub fn get(&self, handle: Fmi2FmuState) -> Option<&[u8]> {
        self.position(handle).map(|i| self.states[i].as_slice())
    }

    pub fn get_mut(&mut self, handle: Fmi2FmuState) -> Option<&mut Vec<u8>> {
        self.position(handle).map(|i| &mut *self.states[i])
    }

    /// Whether the handle was one of ours.
    pub fn free(&mut self, handle: Fmi2FmuState) -> bool {
        self.position(handle).map(|i| self.states.swap_remove(i)).is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MODEL: Model = Model { guid: "{guid}", identifier: "Model" };

    fn sample() -> Vec<u8> {
        let mut out = vec![9; 3];
        let clock = Clock::new(0.0, Some(1.0)).after(0.5);
        write(&mut out, MODEL, State::StepComplete, &clock, |m| m.extend_from_slice(b"model"));
        out
    }

    #[test]
    fn reads_back_what_was_written() {
        let bytes = sample();
        let e = read(&bytes, MODEL).unwrap();
        assert_eq!(e.state, State::StepComplete);
        assert_eq!(e.clock.now(), 0.5);
        assert_eq!(e.model, b"model");
    }

    #[test]
    fn rejects_every_truncation_and_every_flipped_bit() {
        let bytes = sample();
        for n in 0..bytes.len() {
            assert!(read(&bytes[..n], MODEL).is_err(), "truncated to {n}");
        }
        for bit in 0..bytes.len() * 8 {
            let mut spoiled = bytes.clone();
            spoiled[bit / 8] ^= 1 << (bit % 8);
            assert!(read(&spoiled, MODEL).is_err(), "bit {bit} flipped");
        }
    }

    #[test]
    fn rejects_another_model() {
        let other = Model { guid: "{other}", identifier: "Other" };
        assert_eq!(
            read(&sample(), other).err(),
            Some(EnvelopeError::WrongModel { found: "Model".into(), ours: "Other".into() })
        );
    }

    #[test]
    fn handles_are_looked_up_not_followed() {
        let mut states = FmuStates::default();
        let (a, _) = states.create();
        let (b, bytes) = states.create();
        bytes.push(1);
        assert_eq!(states.get(b), Some(&[1u8][..]));
        assert!(states.free(a));
        assert!(!states.free(a), "freed twice");
        assert_eq!(states.get(b), Some(&[1u8][..]), "b survives the removal of a");
        assert!(states.get(std::ptr::null_mut()).is_none());
    }
}
