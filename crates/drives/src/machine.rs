//! The constants of the single-cage machine (per phase, star equivalent, referred to the stator)
//! and the catalogue data they were derived from (README, "Source of the machine constants"). The
//! double cage has its own constants (`double_cage`).

use crate::{require_positive, Circuit, ParamError};

/// Equivalent-circuit constants of a three-phase squirrel-cage induction machine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Machine {
    /// `R_s`: stator resistance per phase, Ω.
    pub r_s: f64,
    /// `R_r`: rotor resistance per phase referred to the stator, Ω.
    pub r_r: f64,
    /// `L_ls`: stator leakage inductance per phase, H.
    pub l_ls: f64,
    /// `L_lr`: rotor leakage inductance per phase referred to the stator, H.
    pub l_lr: f64,
    /// `L_m`: magnetising (main-field) inductance per phase, H.
    pub l_m: f64,
    /// `p`: number of pole pairs, 1.
    pub p: u32,
    /// `J_r`: moment of inertia of the rotor, kg·m² (used only by the stand-alone run-up).
    pub j_r: f64,
}

impl Default for Machine {
    fn default() -> Self {
        Self::four_a_112ma6()
    }
}

impl Machine {
    /// The 3 kW, 6-pole, 380 V, 50 Hz motor 4A112MA6 (README: fitted to its catalogue data).
    pub fn four_a_112ma6() -> Self {
        Machine { r_s: 1.9, r_r: 1.59, l_ls: 0.0119, l_lr: 0.0119, l_m: 0.173, p: 3, j_r: 0.017 }
    }

    /// Checks that the constants describe a machine; the first offending one is named.
    pub fn validate(&self) -> Result<(), ParamError> {
        require_positive(&[
            ("R_s", self.r_s),
            ("R_r", self.r_r),
            ("L_ls", self.l_ls),
            ("L_lr", self.l_lr),
            ("L_m", self.l_m),
            ("p", f64::from(self.p)),
            ("J_r", self.j_r),
        ])
    }

    /// `p` as a real number.
    pub fn pole_pairs(&self) -> f64 {
        f64::from(self.p)
    }

    /// `L_s = L_ls + L_m`: stator self-inductance, H.
    pub fn l_s(&self) -> f64 {
        self.l_ls + self.l_m
    }

    /// `L_r = L_lr + L_m`: rotor self-inductance, H.
    pub fn l_r(&self) -> f64 {
        self.l_lr + self.l_m
    }
}

/// The single cage: the stator and one rotor circuit.
impl Circuit<4> for Machine {
    fn pole_pairs(&self) -> f64 {
        Machine::pole_pairs(self)
    }
    fn l_m(&self) -> f64 {
        self.l_m
    }
    fn resistance(&self, w: usize) -> f64 {
        [self.r_s, self.r_r][w]
    }
    fn leakage(&self, w: usize) -> f64 {
        [self.l_ls, self.l_lr][w]
    }
    fn validate(&self) -> Result<(), ParamError> {
        Machine::validate(self)
    }
}

/// Catalogue (data-sheet) values of a motor, the targets of the constants' derivation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Catalogue {
    /// `P_n`: rated output, W.
    pub p_n: f64,
    /// `n_n`: rated speed, rpm (display unit of the data sheet).
    pub n_n: f64,
    /// `U_n`: rated line voltage, V rms.
    pub u_n: f64,
    /// `f_n`: rated frequency, Hz.
    pub f_n: f64,
    /// `eta_n`: rated efficiency, 1.
    pub eta_n: f64,
    /// `cos_phi_n`: rated power factor, 1.
    pub cos_phi_n: f64,
    /// `M_start/M_n`: starting (locked-rotor) moment ratio, 1.
    pub start_ratio: f64,
    /// `M_max/M_n`: breakdown moment ratio, 1.
    pub breakdown_ratio: f64,
    /// `I_start/I_n`: starting current ratio, 1.
    pub start_current_ratio: f64,
}

impl Catalogue {
    /// The data sheet of the 4A112MA6 (README, "Source of the machine constants").
    pub fn four_a_112ma6() -> Self {
        Catalogue {
            p_n: 3000.0,
            n_n: 955.0,
            u_n: 380.0,
            f_n: 50.0,
            eta_n: 0.81,
            cos_phi_n: 0.76,
            start_ratio: 2.0,
            breakdown_ratio: 2.2,
            start_current_ratio: 6.0,
        }
    }

    /// `M_n = P_n/omega_n`: rated moment, N·m.
    pub fn m_n(&self) -> f64 {
        self.p_n / (self.n_n * std::f64::consts::PI / 30.0)
    }

    /// `I_n = P_n/(√3·U_n·eta_n·cos_phi_n)`: rated current, A rms.
    pub fn i_n(&self) -> f64 {
        self.p_n / (3f64.sqrt() * self.u_n * self.eta_n * self.cos_phi_n)
    }

    /// `s_n = 1 − n_n/n_sync`: rated slip for `p` pole pairs, 1.
    pub fn s_n(&self, p: u32) -> f64 {
        1.0 - self.n_n * f64::from(p) / (60.0 * self.f_n)
    }
}
