//! The modes of the non-smooth laws, held fixed within a step (docs/model.md, "Modes").
//!
//! Beside the branches of the literal `sgn` laws, a contact can be *stuck* (a plastic
//! contact at rest holds its penetration with a force between `R²·kc·d` and `kc·d`) and a
//! friction interface can *stick* (no slip while the force needed stays within `mu·ΣF`):
//! these are the sliding modes of the literal laws, made states of their own; so are a held
//! rope and a held bearing.

pub use crate::laws::{Bearing, Contact, Friction, Rope};
use crate::state::{COLUMNS, LAYERS};

/// The modes of the whole machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Modes {
    /// `contact[j][c]`: column j, level c (c = 0 is the sieve under layer 1).
    pub contact: [[Contact; LAYERS]; COLUMNS],
    /// `friction[c]`: interface under layer c + 1.
    pub friction: [Friction; LAYERS],
    pub rope: [Rope; 2],
    /// Rope taut (the spring pulls) or slack.
    pub rope_taut: [bool; 2],
    pub bearing: Bearing,
}

impl Modes {
    /// The modes of the machine at rest: contacts stuck, friction sticking, ropes held.
    pub fn rest() -> Self {
        Modes {
            contact: [[Contact::Stuck; LAYERS]; COLUMNS],
            friction: [Friction::Stick; LAYERS],
            rope: [Rope::Held; 2],
            rope_taut: [true; 2],
            bearing: Bearing::Rest,
        }
    }

    /// Marks the switching functions of the modes that forces bound (stuck contacts, sticking
    /// interfaces, held ropes, a held bearing); the others depend on the motion alone.
    pub fn mark_bounded_by_force(&self, mask: &mut [bool; NG]) {
        for j in 0..COLUMNS {
            for c in 0..LAYERS {
                let stuck = self.contact[j][c] == Contact::Stuck;
                (mask[g_contact(j, c, 0)], mask[g_contact(j, c, 1)]) = (stuck, stuck);
            }
        }
        for c in 0..LAYERS {
            let stick = self.friction[c] == Friction::Stick;
            (mask[g_friction(c, 0)], mask[g_friction(c, 1)]) = (stick, stick);
        }
        for i in 0..2 {
            let held = self.rope[i] == Rope::Held;
            (mask[g_rope(i, 0)], mask[g_rope(i, 1)]) = (held, held);
        }
        let held = self.bearing == Bearing::Held;
        (mask[g_bearing(0)], mask[g_bearing(1)]) = (held, held);
    }

    /// Number of bytes of [`Modes::to_bytes`].
    pub const BYTES: usize = COLUMNS * LAYERS + LAYERS + 2 + 2 + 1;

    pub fn to_bytes(&self) -> [u8; Self::BYTES] {
        let mut out = [0u8; Self::BYTES];
        let mut k = 0;
        for column in &self.contact {
            for c in column {
                out[k] = *c as u8;
                k += 1;
            }
        }
        for f in &self.friction {
            out[k] = *f as u8;
            k += 1;
        }
        for r in &self.rope {
            out[k] = *r as u8;
            k += 1;
        }
        for t in &self.rope_taut {
            out[k] = *t as u8;
            k += 1;
        }
        out[k] = self.bearing as i8 as u8;
        out
    }

    /// The inverse of [`Modes::to_bytes`]; `None` for a byte that names no mode.
    pub fn from_bytes(b: &[u8; Self::BYTES]) -> Option<Self> {
        let contact = |v| match v {
            0 => Some(Contact::Free),
            1 => Some(Contact::Compressing),
            2 => Some(Contact::Restoring),
            3 => Some(Contact::Stuck),
            _ => None,
        };
        let friction = |v| match v {
            0 => Some(Friction::SlipNegative),
            1 => Some(Friction::Stick),
            2 => Some(Friction::SlipPositive),
            _ => None,
        };
        let rope = |v| match v {
            0 => Some(Rope::Loading),
            1 => Some(Rope::Unloading),
            2 => Some(Rope::Held),
            _ => None,
        };
        let flag = |v| match v {
            0 => Some(false),
            1 => Some(true),
            _ => None,
        };
        let mut modes = Modes::rest();
        let mut k = 0;
        for j in 0..COLUMNS {
            for c in 0..LAYERS {
                modes.contact[j][c] = contact(b[k])?;
                k += 1;
            }
        }
        for c in 0..LAYERS {
            modes.friction[c] = friction(b[k])?;
            k += 1;
        }
        for i in 0..2 {
            modes.rope[i] = rope(b[k])?;
            k += 1;
        }
        for i in 0..2 {
            modes.rope_taut[i] = flag(b[k])?;
            k += 1;
        }
        modes.bearing = match b[k] as i8 {
            -1 => Bearing::Negative,
            0 => Bearing::Rest,
            1 => Bearing::Positive,
            2 => Bearing::Held,
            _ => return None,
        };
        Some(modes)
    }
}

/// Index layout of the switching functions: each mode has functions that stay positive
/// while it holds (docs/model.md, "Switching functions").
pub const fn g_contact(j: usize, c: usize, which: usize) -> usize {
    2 * (LAYERS * j + c) + which
}
pub const fn g_friction(c: usize, which: usize) -> usize {
    32 + 2 * c + which
}
/// Rope i: `which` 0 and 1 for its branch, 2 for taut or slack.
pub const fn g_rope(i: usize, which: usize) -> usize {
    40 + 3 * i + which
}
/// The bearing: `which` 0 ends its mode in the positive sense, 1 in the negative.
pub const fn g_bearing(which: usize) -> usize {
    46 + which
}
/// Number of switching functions.
pub const NG: usize = 48;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bytes_round_trip_and_reject_unknown_modes() {
        let mut m = Modes::rest();
        m.contact[2][1] = Contact::Restoring;
        m.friction[3] = Friction::SlipNegative;
        m.rope[1] = Rope::Unloading;
        m.rope_taut[0] = false;
        m.bearing = Bearing::Held;
        let b = m.to_bytes();
        assert_eq!(Modes::from_bytes(&b), Some(m));
        let mut bad = b;
        bad[0] = 7;
        assert_eq!(Modes::from_bytes(&bad), None);
    }
}
