//! The double-cage rotor: two rotor circuits per axis in parallel behind the main field, the
//! outer (starting) cage of high resistance and small leakage, the inner (running) cage of
//! low resistance and large leakage. At standstill the rotor current flows in the outer cage,
//! near synchronous speed in the inner one: the current displacement that a single cage lacks
//! (README, "Double cage").

use crate::{require_positive, Circuit, ParamError};

/// Index of `ψ_r2α`, the inner cage's flux linkage, α component, in the six-state array, V·s
/// (`ψ_s` and the outer cage's `ψ_r1` are at `dq::PSI_S_ALPHA` … `dq::PSI_R_BETA`).
pub const PSI_R2_ALPHA: usize = 4;
/// Index of `ψ_r2β`, V·s.
pub const PSI_R2_BETA: usize = 5;

/// Equivalent-circuit constants of a double-cage induction machine, per phase, star
/// equivalent, rotor referred to the stator. Its own values: nothing is shared with
/// [`Machine`](crate::Machine).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DoubleCage {
    /// `R_s`: stator resistance, Ω.
    pub r_s: f64,
    /// `L_ls`: stator leakage inductance, H.
    pub l_ls: f64,
    /// `L_m`: magnetising inductance, H.
    pub l_m: f64,
    /// `R_r1`: outer (starting) cage resistance, Ω.
    pub r_r1: f64,
    /// `L_lr1`: outer cage leakage inductance, H.
    pub l_lr1: f64,
    /// `R_r2`: inner (running) cage resistance, Ω.
    pub r_r2: f64,
    /// `L_lr2`: inner cage leakage inductance, H.
    pub l_lr2: f64,
    /// `p`: number of pole pairs, 1.
    pub p: u32,
}

impl Default for DoubleCage {
    fn default() -> Self {
        Self::four_a_112ma6()
    }
}

impl DoubleCage {
    /// The 4A112MA6: the single-cage fit's stator constants, the two cages fitted by least
    /// squares to the data sheet (README, "Double cage"; `cargo run -p drives --example
    /// double_cage_fit`).
    pub fn four_a_112ma6() -> Self {
        DoubleCage { r_s: 1.9, l_ls: 0.0119, l_m: 0.173, r_r1: 3.25, l_lr1: 0.0061, r_r2: 2.70, l_lr2: 0.0393, p: 3 }
    }
}

impl Circuit<6> for DoubleCage {
    fn pole_pairs(&self) -> f64 {
        f64::from(self.p)
    }
    fn l_m(&self) -> f64 {
        self.l_m
    }
    fn resistance(&self, w: usize) -> f64 {
        [self.r_s, self.r_r1, self.r_r2][w]
    }
    fn leakage(&self, w: usize) -> f64 {
        [self.l_ls, self.l_lr1, self.l_lr2][w]
    }
    fn validate(&self) -> Result<(), ParamError> {
        require_positive(&[
            ("R_s", self.r_s),
            ("L_ls", self.l_ls),
            ("L_m", self.l_m),
            ("R_r1", self.r_r1),
            ("L_lr1", self.l_lr1),
            ("R_r2", self.r_r2),
            ("L_lr2", self.l_lr2),
            ("p", f64::from(self.p)),
        ])
    }
}
