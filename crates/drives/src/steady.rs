//! Steady states of the equivalent circuit (any number of rotor circuits in parallel behind
//! the main field): the static moment–slip curve, the stator current and power factor, the
//! breakdown point, and the DC-braking characteristic of the single cage.

use crate::kloss::{kloss_moment, kloss_slope};
use crate::{Circuit, Machine, Mains};

/// A complex number: only the few operations the circuit needs.
#[derive(Clone, Copy, Debug)]
struct C(f64, f64);

impl C {
    fn add(self, o: C) -> C {
        C(self.0 + o.0, self.1 + o.1)
    }
    fn div(self, o: C) -> C {
        let d = o.0 * o.0 + o.1 * o.1;
        C((self.0 * o.0 + self.1 * o.1) / d, (self.1 * o.0 - self.0 * o.1) / d)
    }
    fn abs2(self) -> f64 {
        self.0 * self.0 + self.1 * self.1
    }
    fn inv(self) -> C {
        C(1.0, 0.0).div(self)
    }
}

/// The circuit at slip `s`: the rotor admittance `Y_r = Σ_k s/(R_rk + j·s·X_lrk)` (so `s = 0`
/// is an open rotor), the impedance `Z_p` of the main field in parallel with it, and the input
/// impedance `Z = R_s + j·X_ls + Z_p`, all per phase.
struct AtSlip {
    y_r: C,
    z_p: C,
    z: C,
}

fn at_slip<M: Circuit<N>, const N: usize>(m: &M, mains: &Mains, s: f64) -> AtSlip {
    let w = mains.omega_e();
    let y_r = (1..N / 2).fold(C(0.0, 0.0), |y, k| y.add(C(s, 0.0).div(C(m.resistance(k), s * w * m.leakage(k)))));
    let z_p = C(0.0, -1.0 / (w * m.l_m())).add(y_r).inv();
    AtSlip { y_r, z_p, z: C(m.resistance(0), w * m.leakage(0)).add(z_p) }
}

/// `omega_s = ±2·pi·f/p`: synchronous shaft speed, signed by the drive sense, rad/s.
pub fn omega_s<M: Circuit<N>, const N: usize>(m: &M, mains: &Mains) -> f64 {
    mains.sense.sign() * mains.omega_e() / m.pole_pairs()
}

/// `M(s) = 3·p·|E|²·Re(Y_r)/omega_e`, `E = V·Z_p/Z` the air-gap voltage: the static moment at
/// slip `s = (omega_s − omega)/omega_s` (the air-gap power over the synchronous speed), signed by
/// the drive sense, N·m. `s = 0` gives 0.
pub fn moment<M: Circuit<N>, const N: usize>(m: &M, mains: &Mains, s: f64) -> f64 {
    let c = at_slip(m, mains, s);
    let e2 = phase_voltage(mains).powi(2) * c.z_p.abs2() / c.z.abs2();
    mains.sense.sign() * 3.0 * m.pole_pairs() * e2 * c.y_r.0 / mains.omega_e()
}

/// `I_s(s) = V/|Z|`: the stator current at slip `s`, A rms.
pub fn current<M: Circuit<N>, const N: usize>(m: &M, mains: &Mains, s: f64) -> f64 {
    phase_voltage(mains) / at_slip(m, mains, s).z.abs2().sqrt()
}

/// `cos phi(s) = Re(Z)/|Z|`: the power factor at slip `s`, 1.
pub fn power_factor<M: Circuit<N>, const N: usize>(m: &M, mains: &Mains, s: f64) -> f64 {
    let z = at_slip(m, mains, s).z;
    z.0 / z.abs2().sqrt()
}

fn phase_voltage(mains: &Mains) -> f64 {
    mains.u_line / 3f64.sqrt()
}

/// The breakdown point `(s_k, M_k)`: the largest motoring moment for `0 < s ≤ 1` (signed by the
/// sense), 1 and N·m. A scan on a logarithmic grid finds the peak (a double cage may have two),
/// golden sections refine it to 1e-9 in `s`.
pub fn breakdown<M: Circuit<N>, const N: usize>(m: &M, mains: &Mains) -> (f64, f64) {
    let size = |s: f64| moment(m, mains, s).abs();
    let grid = |k: i32| 10f64.powf(-3.0 * (1.0 - f64::from(k) / 300.0));
    let best = (0..=300).max_by(|&a, &b| size(grid(a)).total_cmp(&size(grid(b)))).unwrap_or(300);
    let (mut lo, mut hi) = (grid((best - 1).max(0)), grid((best + 1).min(300)));
    let golden = 0.5 * (5f64.sqrt() - 1.0);
    while hi - lo > 1e-9 {
        let (a, b) = (hi - golden * (hi - lo), lo + golden * (hi - lo));
        if size(a) > size(b) {
            hi = b;
        } else {
            lo = a;
        }
    }
    let s_k = 0.5 * (lo + hi);
    (s_k, moment(m, mains, s_k))
}

/// The braking characteristic `M = −2·M_b·x/(1 + x²)`, `x = omega/omega_b`: a Kloss curve about
/// zero speed. It is the exact steady state of DC injection (below), and the braking law the
/// Kloss drive uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BrakeCurve {
    /// `M_b`: largest braking moment (magnitude), N·m.
    pub m_b: f64,
    /// `omega_b`: shaft speed (magnitude) at which the braking moment is largest, rad/s.
    pub omega_b: f64,
}

impl BrakeCurve {
    /// DC voltage `u_dc` (V) between one terminal and the other two: the stator current vector
    /// settles at `I = (2/3)·u_dc/R_s`, the rotor sees a field turning at `−p·omega`, and
    /// `M_b = (3/4)·p·L_m²·I²/L_r` at `omega_b = R_r/(p·L_r)`.
    pub fn dc_injection(m: &Machine, u_dc: f64) -> Self {
        let i = 2.0 / 3.0 * u_dc / m.r_s;
        BrakeCurve {
            m_b: 0.75 * m.pole_pairs() * m.l_m * m.l_m * i * i / m.l_r(),
            omega_b: m.r_r / (m.pole_pairs() * m.l_r()),
        }
    }

    /// The braking moment at shaft speed `omega`, opposing it in either sense, N·m.
    pub fn moment(&self, omega: f64) -> f64 {
        kloss_moment(-omega / self.omega_b, self.m_b, 1.0)
    }

    /// `dM/domega` of the braking moment, N·m·s.
    pub fn slope(&self, omega: f64) -> f64 {
        -kloss_slope(-omega / self.omega_b, self.m_b, 1.0) / self.omega_b
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Catalogue;

    #[test]
    fn breakdown_is_the_maximum_of_the_curve() {
        let (m, mains) = (Machine::default(), Mains::default());
        let (s_k, m_k) = breakdown(&m, &mains);
        for s in [0.5 * s_k, 0.9 * s_k, 1.1 * s_k, 2.0 * s_k] {
            assert!(moment(&m, &mains, s).abs() < m_k.abs(), "s = {s}");
        }
    }

    #[test]
    fn rated_point_matches_the_catalogue() {
        // The constants were fitted to the rated moment at rated slip and to cos phi_n.
        let (m, mains, cat) = (Machine::default(), Mains::default(), Catalogue::four_a_112ma6());
        let s_n = cat.s_n(m.p);
        let m_rated = moment(&m, &mains, s_n).abs();
        assert!((m_rated / cat.m_n() - 1.0).abs() < 0.01, "M(s_n) = {m_rated}");
        let i = current(&m, &mains, s_n);
        // Iron and mechanical losses are outside the model, so the current is a little lower.
        assert!(i < cat.i_n() && i > 0.85 * cat.i_n(), "I(s_n) = {i}");
    }

    #[test]
    fn dc_braking_peaks_at_omega_b() {
        let b = BrakeCurve::dc_injection(&Machine::default(), 40.0);
        assert!((b.moment(b.omega_b) + b.m_b).abs() < 1e-9 * b.m_b);
        assert!((b.moment(-b.omega_b) - b.m_b).abs() < 1e-9 * b.m_b);
        assert!(b.moment(0.5 * b.omega_b).abs() < b.m_b && b.moment(2.0 * b.omega_b).abs() < b.m_b);
    }
}
