//! The machine's parameters (docs/model.md, "Parameters and defaults"), validated once.

/// A parameter that cannot describe a machine: its name, value and why.
pub use param_error::ParamError;

use crate::layout::{COLUMNS, LAYERS, PAPER_LAYOUT, SHARE_NAMES};

/// The feed's share of each column, indexed by column (a type of its own: a struct field of a
/// const-sized array type copied by `..base` in a closure stops rustc 1.95 with a broken MIR).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shares(pub [f64; COLUMNS]);

impl Shares {
    /// The feed spread evenly over the columns.
    pub fn even() -> Self {
        Shares([1.0 / COLUMNS as f64; COLUMNS])
    }
}

impl std::ops::Index<usize> for Shares {
    type Output = f64;
    fn index(&self, j: usize) -> &f64 {
        &self.0[j]
    }
}

impl std::ops::IndexMut<usize> for Shares {
    fn index_mut(&mut self, j: usize) -> &mut f64 {
        &mut self.0[j]
    }
}

/// How far the feed shares may sum away from 1.
pub const SHARE_SUM_TOLERANCE: f64 = 1e-9;

/// Every parameter of the model, in SI units. Symbols are the paper's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// `m_o`: mass of the body (riddle) without the unbalance, kg.
    pub m_o: f64,
    /// `J_co`: central moment of inertia of the body, kg·m².
    pub j_co: f64,
    /// `m_n`: unbalanced mass of the vibrator, kg.
    pub m_n: f64,
    /// `e`: eccentricity of the unbalance, m.
    pub e: f64,
    /// `J_rotor`: moment of inertia of the motor's rotor and the coupling, reduced to the vibrator shaft, kg·m².
    pub j_rotor: f64,
    /// `H_o`: height of the vibrator axis above the mass centre `c_o`, m.
    pub h_o: f64,
    /// `h`: height of the rope attachments above `c_o`, m.
    pub h: f64,
    /// `a`: half distance between the rope attachments along the riddle, m.
    pub a: f64,
    /// `k`: stiffness of each rope spring, N/m.
    pub k: f64,
    /// `l1`: length of rope 1 at the static balance point, m.
    pub l1: f64,
    /// `l2`: length of rope 2 at the static balance point, m.
    pub l2: f64,
    /// `beta`: inclination of the riddle to the horizontal, rad.
    pub beta: f64,
    /// `psi`: hysteresis (absorption) coefficient of the rope springs, 1.
    pub psi: f64,
    /// `c`: bearing resistance coefficient of eq. 2g, N·m·s².
    pub c: f64,
    /// `M_r`: constant part of the bearing resistance, N·m.
    pub m_r: f64,
    /// `feed_ratio`: feed mass as a fraction of `m_o`, 1.
    pub feed_ratio: f64,
    /// `k0`: contact stiffness between the sieve and layer 1, N/m.
    pub k0: f64,
    /// `k1`: contact stiffness between neighbouring layers, N/m.
    pub k1: f64,
    /// `R`: coefficient of restitution of the impact law, 1.
    pub r: f64,
    /// `mu`: Coulomb friction coefficient of the feed, 1.
    pub mu: f64,
    /// `d1`: distance of the inner feed columns from `c_o` along the riddle, m.
    pub d1: f64,
    /// `d2`: distance of the outer feed columns from `c_o` along the riddle, m.
    pub d2: f64,
    /// `riddle_length`: length of the riddle the feed covers, in C equal segments with a column
    /// at the centre of each (every layout but the paper's 4 × 4, whose columns `d1`, `d2`
    /// place), m.
    pub riddle_length: f64,
    /// `feed_share_j`: the share of the feed that column j carries (column 1 at the discharge
    /// end), 1; the shares sum to 1.
    pub feed_share: Shares,
    /// `w`: depth of the sieve surface below `c_o`, m.
    pub w: f64,
    /// `d0`: offset of the feed columns' centre from `c_o` along the riddle, positive up the
    /// slope (towards the feed end), m.
    pub d0: f64,
    /// `g`: gravitational acceleration, m/s².
    pub g: f64,
}

impl Default for Params {
    fn default() -> Self {
        Self::throw_3_2()
    }
}

impl Params {
    /// The case "throw 3.2" of the paper: `m_n` = 11 kg.
    pub fn throw_3_2() -> Self {
        Params {
            m_o: 400.0,
            j_co: 150.0,
            m_n: 11.0,
            e: 0.1,
            j_rotor: 0.09,
            h_o: 0.1,
            h: 0.05,
            a: 0.8,
            k: 87_600.0,
            l1: 0.85,
            l2: 0.85,
            beta: 15f64.to_radians(),
            psi: 0.1,
            c: 2.3e-4,
            m_r: 0.0,
            feed_ratio: 0.2,
            k0: 1e7,
            k1: 1e7,
            r: 0.0,
            mu: 0.4,
            d1: 0.3,
            d2: 0.9,
            riddle_length: 2.4,
            feed_share: Shares::even(),
            w: 0.15,
            d0: 0.0,
            g: 9.81,
        }
    }

    /// The case "throw 5.4" of the paper: `m_n` = 20 kg.
    pub fn throw_5_4() -> Self {
        Params { m_n: 20.0, ..Self::throw_3_2() }
    }

    /// How many scalar parameters there are (the layout's, `riddle_length` and the feed
    /// shares, apart).
    pub const COUNT: usize = 25;

    /// Every parameter with its symbol, in the order of the paper's list (`d0` after `w`).
    pub fn named(&self) -> [(&'static str, f64); Self::COUNT] {
        [
            ("m_o", self.m_o),
            ("J_co", self.j_co),
            ("m_n", self.m_n),
            ("e", self.e),
            ("J_rotor", self.j_rotor),
            ("H_o", self.h_o),
            ("h", self.h),
            ("a", self.a),
            ("k", self.k),
            ("l1", self.l1),
            ("l2", self.l2),
            ("beta", self.beta),
            ("psi", self.psi),
            ("c", self.c),
            ("M_r", self.m_r),
            ("feed_ratio", self.feed_ratio),
            ("k0", self.k0),
            ("k1", self.k1),
            ("R", self.r),
            ("mu", self.mu),
            ("d1", self.d1),
            ("d2", self.d2),
            ("w", self.w),
            ("d0", self.d0),
            ("g", self.g),
        ]
    }

    /// The inverse of [`Params::named`], with the layout's parameters apart.
    pub fn from_values(v: [f64; Self::COUNT], riddle_length: f64, feed_share: Shares) -> Self {
        let [m_o, j_co, m_n, e, j_rotor, h_o, h, a, k, l1, l2, beta, psi, c, m_r, feed_ratio, k0, k1, r, mu, d1, d2, w, d0, g] =
            v;
        Params {
            m_o,
            j_co,
            m_n,
            e,
            j_rotor,
            h_o,
            h,
            a,
            k,
            l1,
            l2,
            beta,
            psi,
            c,
            m_r,
            feed_ratio,
            k0,
            k1,
            r,
            mu,
            d1,
            d2,
            riddle_length,
            feed_share,
            w,
            d0,
            g,
        }
    }

    /// Checks that the parameters describe a machine; the first offending one is named.
    pub fn validate(&self) -> Result<(), ParamError> {
        let err = |name, value, reason: &'static str| Err(ParamError { name, value, reason: reason.into() });
        for (name, value) in self.named() {
            if !value.is_finite() {
                return err(name, value, "is not finite");
            }
        }
        let positive = [
            ("m_o", self.m_o),
            ("J_co", self.j_co),
            ("m_n", self.m_n),
            ("e", self.e),
            ("J_rotor", self.j_rotor),
            ("k", self.k),
            ("l1", self.l1),
            ("l2", self.l2),
            ("a", self.a),
            ("k0", self.k0),
            ("k1", self.k1),
            ("g", self.g),
        ];
        for (name, value) in positive {
            if value <= 0.0 {
                return err(name, value, "must be positive");
            }
        }
        let non_negative =
            [("H_o", self.h_o), ("c", self.c), ("M_r", self.m_r), ("mu", self.mu), ("d1", self.d1), ("w", self.w)];
        for (name, value) in non_negative {
            if value < 0.0 {
                return err(name, value, "must not be negative");
            }
        }
        if PAPER_LAYOUT && self.d2 <= self.d1 {
            return err("d2", self.d2, "must exceed d1");
        }
        let placed = self.riddle_length.is_finite() && self.riddle_length > 0.0;
        if !PAPER_LAYOUT && !placed {
            return err("riddle_length", self.riddle_length, "must be positive and finite");
        }
        for (name, &value) in SHARE_NAMES.iter().zip(&self.feed_share.0) {
            if !value.is_finite() || value < 0.0 {
                return err(name, value, "must be finite and not negative");
            }
        }
        if !(0.0..=1.0).contains(&self.psi) {
            return err("psi", self.psi, "must lie in [0, 1]");
        }
        if !(0.0..=1.0).contains(&self.r) {
            return err("R", self.r, "must lie in [0, 1]");
        }
        if !(self.feed_ratio > 0.0 && self.feed_ratio <= 1.0) {
            return err("feed_ratio", self.feed_ratio, "must lie in (0, 1]");
        }
        // The feed must rest at standstill: below the angle of friction, or on a level riddle.
        if !(self.beta == 0.0 || (self.beta > 0.0 && self.beta < self.mu.atan())) {
            let reason =
                format!("must lie in [0, atan(mu)) = [0, {:.4}): the feed must rest at standstill", self.mu.atan());
            return Err(ParamError { name: "beta", value: self.beta, reason: reason.into() });
        }
        Ok(())
    }

    /// The feed shares sum to 1: the profile of the feed along the riddle (checked apart from
    /// [`Params::validate`], when a run starts: while they are being set, one share's change
    /// shows in the initial values before the others follow).
    pub fn validate_profile(&self) -> Result<(), ParamError> {
        let sum: f64 = self.feed_share.0.iter().sum();
        if (sum - 1.0).abs() > SHARE_SUM_TOLERANCE {
            let reason = "is the sum of the feed shares, which must be 1 within 1e-9";
            return Err(ParamError { name: "feed_share", value: sum, reason: reason.into() });
        }
        Ok(())
    }

    /// `m = m_o + m_n` (eq. 5): the suspended mass that sets the ropes' static tension.
    pub fn m(&self) -> f64 {
        self.m_o + self.m_n
    }

    /// `J_cn = J_rotor + 0.3·m_n·e²`: the central inertia of the unbalance with the reduced rotor
    /// and coupling, so that it follows the unbalance (docs/model.md, "Parameters and defaults").
    pub fn j_cn(&self) -> f64 {
        self.j_rotor + 0.3 * self.m_n * self.e * self.e
    }

    /// `m_f = feed_ratio·m_o`: mass of the feed, kg.
    pub fn m_feed(&self) -> f64 {
        self.feed_ratio * self.m_o
    }

    /// `m_ij = feed_share_j·m_f / L`: mass of one feed element of column j, kg.
    pub fn m_element(&self, j: usize) -> f64 {
        self.m_feed() * self.feed_share[j] / LAYERS as f64
    }

    /// `p_j`: the lever of each feed column about `c_o` (column 1 at the lower end; `d0` = 0 is
    /// symmetric about `c_o`). The paper's 4 × 4: `(d0 − d2, d0 − d1, d0 + d1, d0 + d2)`; every
    /// other layout: the centres of C equal segments of `riddle_length` about `d0`.
    pub fn p(&self) -> [f64; COLUMNS] {
        if PAPER_LAYOUT {
            let paper = [self.d0 - self.d2, self.d0 - self.d1, self.d0 + self.d1, self.d0 + self.d2];
            return std::array::from_fn(|j| paper[j]);
        }
        let segment = self.riddle_length / COLUMNS as f64;
        std::array::from_fn(|j| self.d0 + (j as f64 + 0.5 - 0.5 * COLUMNS as f64) * segment)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        Params::throw_3_2().validate().unwrap();
        Params::throw_5_4().validate().unwrap();
    }

    /// The unbalance's inertia follows `m_n`: the 20-kg machine differs from the 11-kg one by
    /// `m_n` alone and still has the 0.15 kg·m² of docs/model.md.
    #[test]
    fn j_cn_follows_the_unbalance() {
        assert!((Params::throw_3_2().j_cn() - 0.123).abs() < 1e-12);
        assert!((Params::throw_5_4().j_cn() - 0.15).abs() < 1e-12);
    }

    #[test]
    fn bad_values_name_the_parameter() {
        type Spoil = fn(&mut Params);
        let cases: [(Spoil, &str); 6] = [
            (|p| p.m_o = -1.0, "m_o"),
            (|p| p.k = 0.0, "k"),
            (|p| p.feed_ratio = 1.5, "feed_ratio"),
            (|p| p.feed_ratio = 0.0, "feed_ratio"),
            (|p| p.beta = 0.4f64.atan(), "beta"),
            (|p| p.g = f64::NAN, "g"),
        ];
        for (spoil, name) in cases {
            let mut p = Params::default();
            spoil(&mut p);
            let e = p.validate().unwrap_err();
            assert_eq!(e.name, name, "{e}");
            assert!(e.to_string().contains(name));
        }
    }
}
