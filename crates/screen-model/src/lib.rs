//! The suspended vibrating screen with its layered feed: the model of docs/model.md (the paper
//! "Feed material influence on the dynamics of the suspended screen"), its rest state, and
//! integrators that resolve the contacts, friction and rope hysteresis exactly.
//!
//! Where each equation lives (`docs/model.md` states each with its number, its form and its
//! home, function by function):
//! - eq. 2a–2f (body and vibrator, `P_x`, `P_y` eliminated) and its solution under held
//!   constraints: [`body`]
//! - eq. 2g (bearing), eq. 6 (rope hysteresis), eq. 12–17 (impact law, friction), each law
//!   with its relation (what it reads of the motion, where its forces act, what it stores and
//!   dissipates), modes, switching functions, transitions and holds, behind one interface: [`laws`]
//! - eq. 7–11 (rope elongation, swing, force components): [`ropes`]
//! - eq. 18–19 (feed elements and layers): [`feed`]; what the laws act on and read back:
//!   [`assembly`]; the right-hand side in its stages, naming no law: [`rhs`]
//! - the machine's list of laws, their modes and accounts: [`modes`]; the consistency rounds:
//!   [`switching`]
//! - the coordinates: [`layout`]; the state with its accounts: [`state`]
//! - the rest state: [`rest`]; energy: [`energy`]
#![forbid(unsafe_code)]
// The kernels index states, stages and columns the way the equations do.
#![allow(clippy::needless_range_loop)]

pub mod assembly;
pub mod body;
pub mod energy;
pub mod feed;
pub mod integrate;
pub mod laws;
pub mod layout;
pub mod measure;
pub mod model;
pub mod modes;
mod outputs;
mod params;
pub mod rest;
pub mod rhs;
pub mod ropes;
mod settings;
mod simulator;
mod snapshot;
pub mod state;
pub mod switching;
pub mod system;

pub use integrate::Stats;
pub use model::Model;
pub use outputs::Outputs;
pub use params::{ParamError, Params, Shares};
pub use settings::{LawForm, Method, Settings};
pub use simulator::{ModelError, Simulator, StepError};
pub use snapshot::{SnapshotError, SNAPSHOT_LEN};
pub use state::Inputs;
