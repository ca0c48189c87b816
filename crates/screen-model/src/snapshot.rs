//! A pointer-free byte form of what a run changes in a simulator, so that a state saved in one
//! process continues bit-identically in another.
//!
//! Only the payload's layout lives here: the container that carries it (the FMU state) holds
//! the magic, the format version and the checksum, and the parameters, settings and inputs
//! once, as its variables' values; a restored simulator is built from those
//! ([`Simulator::from_snapshot`]). A change of this layout bumps that container's version.
//! Layout (little endian): time, state (`N` f64: the coordinates, the drive's work, the laws'
//! accounts), modes, proposed step, remembered steps
//! ([`StepMemory`]), work counters (6 u64),
//! running measures (`Measures::VALUES` f64).

use crate::integrate::{step_memory, Stats, StepMemory};
use crate::measure::running::Measures;
use crate::model::Model;
use crate::modes::Modes;
use crate::params::Params;
use crate::settings::Settings;
use crate::simulator::{Checkpoint, Simulator};
use crate::state::{Inputs, N};

/// Length of a snapshot in bytes.
pub const SNAPSHOT_LEN: usize = 8 + N * 8 + Modes::BYTES + 8 + step_memory::BYTES + 6 * 8 + Measures::VALUES * 8;

/// Why bytes are not a snapshot of this model.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SnapshotError {
    #[error("serialized state has {found} bytes, expected {expected}")]
    Length { expected: usize, found: usize },
    #[error("serialized state is invalid: {0}")]
    Invalid(String),
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take<const K: usize>(&mut self) -> [u8; K] {
        let mut out = [0u8; K];
        out.copy_from_slice(&self.bytes[self.at..self.at + K]);
        self.at += K;
        out
    }
    fn f64(&mut self) -> f64 {
        f64::from_le_bytes(self.take())
    }
    fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.take())
    }
}

impl Simulator {
    /// Appends the snapshot's [`SNAPSHOT_LEN`] bytes to `out`.
    pub fn write_snapshot(&self, out: &mut Vec<u8>) {
        let mut put = |v: f64| out.extend_from_slice(&v.to_le_bytes());
        put(self.t);
        self.y.iter().for_each(|&v| put(v));
        out.extend_from_slice(&self.modes.to_bytes());
        let c = self.checkpoint();
        out.extend_from_slice(&c.h.to_le_bytes());
        c.memory.to_bytes(out);
        let st = c.stats;
        for c in [st.rhs_evals, st.steps, st.rejected, st.events, st.locating, st.probes] {
            out.extend_from_slice(&c.to_le_bytes());
        }
        let mut measures = *self.measures.committed();
        measures.visit(&mut |v| out.extend_from_slice(&v.to_le_bytes()));
    }

    /// The simulator of `params` and `settings`, with the inputs `inputs`, in the run that
    /// `bytes` saved.
    pub fn from_snapshot(
        params: Params,
        settings: Settings,
        inputs: Inputs,
        bytes: &[u8],
    ) -> Result<Simulator, SnapshotError> {
        if bytes.len() != SNAPSHOT_LEN {
            return Err(SnapshotError::Length { expected: SNAPSHOT_LEN, found: bytes.len() });
        }
        let invalid = |why: String| SnapshotError::Invalid(why);
        settings.validate().map_err(|e| invalid(e.to_string()))?;
        let model = Model::new(params).map_err(|e| invalid(e.to_string()))?;
        let mut r = Reader { bytes, at: 0 };
        let t = r.f64();
        let mut y = [0.0; N];
        y.iter_mut().for_each(|v| *v = r.f64());
        let modes = Modes::from_bytes(&r.take()).ok_or_else(|| invalid("unknown mode".into()))?;
        let h = r.f64();
        let memory =
            StepMemory::from_bytes(&r.take()).ok_or_else(|| invalid("a remembered step out of range".into()))?;
        let stats = Stats {
            rhs_evals: r.u64(),
            steps: r.u64(),
            rejected: r.u64(),
            events: r.u64(),
            locating: r.u64(),
            probes: r.u64(),
        };
        let mut measures = Box::new(Measures::new(&y, settings.t_since));
        if !measures.visit(&mut |v| *v = r.f64()) {
            return Err(invalid("running measures out of range".into()));
        }
        if !(t.is_finite() && h > 0.0 && y.iter().all(|v| v.is_finite())) {
            return Err(invalid("non-finite time, step or state".into()));
        }
        if !inputs.is_finite() {
            return Err(invalid("non-finite inputs".into()));
        }
        let restored =
            Simulator::rebuild(model, settings, inputs, &Checkpoint { t, y, modes, h, memory, stats }, measures);
        if !restored.is_finite() {
            return Err(invalid("the state gives non-finite outputs".into()));
        }
        Ok(restored)
    }
}
