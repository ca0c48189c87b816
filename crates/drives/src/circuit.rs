//! The equivalent circuit that the single and the double cage share: windings (the stator and
//! one or more rotor circuits), each with its own resistance and leakage inductance, all
//! linked by the one main field `L_m`. Per axis `ψ_w = L_σw·i_w + ψ_m`, `ψ_m = L_m·Σ i_w`.
//!
//! The state is flat, one αβ pair per winding: `[ψ_sα, ψ_sβ, ψ_r1α, ψ_r1β, …]`, so a circuit
//! of `N/2` windings has `N` states. Winding 0 is the stator.

use crate::ParamError;

/// The constants of a star-coupled circuit with `N/2` windings.
pub trait Circuit<const N: usize>: Copy + std::fmt::Debug + PartialEq {
    /// `p`: pole pairs, as a real number.
    fn pole_pairs(&self) -> f64;
    /// `L_m`: magnetising inductance, H.
    fn l_m(&self) -> f64;
    /// Resistance of winding `w` (0: `R_s`), Ω.
    fn resistance(&self, w: usize) -> f64;
    /// Leakage inductance of winding `w` (0: `L_ls`), H.
    fn leakage(&self, w: usize) -> f64;
    /// Checks that the constants describe a machine; the first offending one is named.
    fn validate(&self) -> Result<(), ParamError>;
}

/// `S = 1/L_m + Σ_{w ≥ first} 1/L_σw`, 1/H: the windings from `first` on with the main field.
fn admittance_sum<C: Circuit<N>, const N: usize>(c: &C, first: usize) -> f64 {
    1.0 / c.l_m() + (first..N / 2).map(|w| 1.0 / c.leakage(w)).sum::<f64>()
}

/// `ψ_m = (Σ_{w ≥ first} ψ_w/L_σw)/S`: the main-field flux when only the windings from `first`
/// on carry current (`first` = 1: the stator open), V·s per axis. Linear in `psi`.
pub fn magnetising_flux<C: Circuit<N>, const N: usize>(c: &C, psi: &[f64; N], first: usize) -> [f64; 2] {
    let s = admittance_sum(c, first);
    let axis = |a: usize| (first..N / 2).map(|w| psi[2 * w + a] / c.leakage(w)).sum::<f64>() / s;
    [axis(0), axis(1)]
}

/// `i_w = (ψ_w − ψ_m)/L_σw` for the windings from `first` on, zero below: the inverse of the
/// inductance matrix (Sherman–Morrison on `diag(L_σ) + L_m·1·1ᵀ`), A.
pub fn currents<C: Circuit<N>, const N: usize>(c: &C, psi: &[f64; N], first: usize) -> [f64; N] {
    let m = magnetising_flux(c, psi, first);
    std::array::from_fn(|k| if k / 2 < first { 0.0 } else { (psi[k] - m[k % 2]) / c.leakage(k / 2) })
}

/// `Σ_w R_w·(L⁻¹)_ww`, 1/s: the trace of `R·L⁻¹`, whose eigenvalues are real and positive, so
/// a bound on the decay rates of the electrical transients at standstill.
pub fn electrical_rate<C: Circuit<N>, const N: usize>(c: &C) -> f64 {
    let s = admittance_sum(c, 0);
    (0..N / 2)
        .map(|w| {
            let y = 1.0 / c.leakage(w);
            c.resistance(w) * (y - y * y / s)
        })
        .sum()
}
