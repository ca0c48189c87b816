//! The parameters with the constants derived from them once, shared by every evaluation.

use crate::feed::Stack;
use crate::layout::{COLUMNS, CONTACTS, LAYERS};
use crate::params::{ParamError, Params};

/// The area of one column's contacts against one of the paper's four columns, whose contacts
/// `k0` and `k1` give: a column covers 1/C of the riddle, and a contact's stiffness goes with
/// its area, so that the bed as a whole is as stiff in every layout (1 for the paper's 4 × 4).
const COLUMN_AREA: f64 = 4.0 / COLUMNS as f64;

/// A validated machine: parameters and the constants every right-hand side needs.
#[derive(Clone, Debug)]
pub struct Model {
    pub p: Params,
    /// `sin(beta)`, `cos(beta)`.
    pub sin_beta: f64,
    pub cos_beta: f64,
    /// `s0 = m·g/(2k)`: the static elongation of each rope (eq. 6), m.
    pub s0: f64,
    /// `m_ij`: mass of one feed element of column j, kg.
    pub m_elem: [f64; COLUMNS],
    /// `M_i = Σ_j m_ij = m_f / L`: mass of one feed layer, kg.
    pub m_layer: f64,
    /// The blocks of n = 1..L elements of each column and of layers.
    pub elements: [Stack; COLUMNS],
    pub layers: Stack,
    /// `kc` of each contact level: `k0` under layer 1, `k1` between layers, scaled by a
    /// column's share of the paper's contact area, `4/C`, N/m.
    pub kc: [f64; LAYERS],
    /// `p_j`: lever of feed column j about `c_o`, m.
    pub lever: [f64; COLUMNS],
    /// Velocity hysteresis of the switching functions, m/s or rad/s.
    pub eps_v: f64,
    /// Force hysteresis of the switching functions: 1e-7 of a mean element's weight, N.
    pub eps_f: f64,
    /// Force hysteresis of a held rope: 1e-9 of the suspended weight, N.
    pub eps_rope: f64,
    /// Moment hysteresis of a held bearing: 1e-9 of the unbalance's static moment `m_n·g·e`, N·m.
    pub eps_moment: f64,
}

impl Model {
    pub fn new(p: Params) -> Result<Self, ParamError> {
        p.validate()?;
        let m_elem = std::array::from_fn(|j| p.m_element(j));
        let m_layer = p.m_feed() / LAYERS as f64;
        Ok(Model {
            p,
            sin_beta: p.beta.sin(),
            cos_beta: p.beta.cos(),
            s0: p.m() * p.g / (2.0 * p.k),
            m_elem,
            m_layer,
            elements: m_elem.map(Stack::of),
            layers: Stack::of(m_layer),
            kc: std::array::from_fn(|c| COLUMN_AREA * if c == 0 { p.k0 } else { p.k1 }),
            lever: p.p(),
            eps_v: 1e-10,
            eps_f: 1e-7 * (p.m_feed() / CONTACTS as f64) * p.g,
            eps_rope: 1e-9 * p.m() * p.g,
            eps_moment: 1e-9 * p.m_n * p.g * p.e,
        })
    }

    /// `R = 1`: the impact law is a plain spring, compression and restitution alike.
    pub fn elastic_contacts(&self) -> bool {
        self.p.r >= 1.0
    }

    /// Stiffness of contact level `c`: `k0` under layer 1, `k1` between layers.
    pub fn contact_stiffness(&self, c: usize) -> f64 {
        self.kc[c]
    }
}
