//! Helpers shared by the physics tests: the Kloss drive, the conservative machine, start-up
//! runs, simulators continued from a common point under other settings, and distances
//! between states.
#![allow(dead_code)]

use drives::Kloss;
use screen_model::state::*;
use screen_model::{Params, Settings, Simulator};

/// The Kloss drive of docs/model.md at its defaults (negative sense): `M(omega)`, N·m.
pub fn kloss(omega: f64) -> f64 {
    Kloss::default().moment(omega)
}

/// The machine without dissipation (docs/model.md, "Energy"): level riddle and
/// no friction (`beta = 0`, `mu = 0`), no rope hysteresis, no bearing resistance, elastic
/// contacts (`R = 1`).
pub fn conservative(feed_ratio: f64) -> Params {
    Params { beta: 0.0, mu: 0.0, psi: 0.0, c: 0.0, m_r: 0.0, r: 1.0, feed_ratio, ..Params::throw_3_2() }
}

/// A simulator (default settings) after `seconds` of Kloss start-up from the rest state, in
/// one step with the drive inside the integrator.
pub fn started(params: Params, seconds: f64) -> Simulator {
    let mut sim = Simulator::new(params, Settings::default()).unwrap();
    sim.step_driven(seconds, |_, omega| kloss(omega)).unwrap();
    sim
}

/// The same machine at the same instant, state and modes, continued with other settings.
pub fn with_settings(sim: &Simulator, settings: Settings) -> Simulator {
    sim.with_settings(settings).unwrap()
}

/// Largest difference of the body's position between two states, m: `x`, `y`, and the
/// rotation `alpha` taken at the rope attachments' lever `a`.
pub fn body_distance(p: &Params, u: &State, v: &State) -> f64 {
    let dx = (u[X] - v[X]).abs();
    let dy = (u[Y] - v[Y]).abs();
    let da = (u[ALPHA] - v[ALPHA]).abs() * p.a;
    dx.max(dy).max(da)
}

/// Runs `sim` for `span` in communication steps `h` with the drive `M(omega)` inside the
/// integrator, calling `each` after every step.
pub fn drive_for(sim: &mut Simulator, span: f64, h: f64, drive: impl Fn(f64) -> f64, mut each: impl FnMut(&Simulator)) {
    let n = (span / h).round() as usize;
    for _ in 0..n {
        sim.step_driven(h, |_, omega| drive(omega)).unwrap();
        each(sim);
    }
}

/// A small deterministic generator of uniform numbers (xorshift64*), for property tests over
/// states that need no external crate.
pub struct Uniform(u64);

impl Uniform {
    pub fn new(seed: u64) -> Self {
        Uniform(seed.max(1))
    }

    /// A number uniform in `[lo, hi)`.
    pub fn in_range(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let bits = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11;
        lo + (hi - lo) * (bits as f64 / (1u64 << 53) as f64)
    }
}
