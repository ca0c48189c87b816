//! Steady states of the equivalent circuit: the static moment–slip curve (Thevenin form),
//! the stator current, the breakdown point and the DC-braking characteristic.

use crate::kloss::kloss_moment;
use crate::{Machine, Mains};

/// A complex number: only the few operations the circuit needs.
#[derive(Clone, Copy, Debug)]
struct C(f64, f64);

impl C {
    fn add(self, o: C) -> C {
        C(self.0 + o.0, self.1 + o.1)
    }
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn div(self, o: C) -> C {
        let d = o.0 * o.0 + o.1 * o.1;
        C((self.0 * o.0 + self.1 * o.1) / d, (self.1 * o.0 - self.0 * o.1) / d)
    }
    fn abs2(self) -> f64 {
        self.0 * self.0 + self.1 * self.1
    }
}

/// The Thevenin equivalent seen by the rotor branch: `(V_th, Z_th)`, phase rms volts and ohms.
fn thevenin(m: &Machine, mains: &Mains) -> (C, C) {
    let w = mains.omega_e();
    let v = C(mains.u_line / 3f64.sqrt(), 0.0);
    let z_m = C(0.0, w * m.l_m);
    let z_s = C(m.r_s, w * m.l_ls);
    let loop_z = z_s.add(z_m);
    (v.mul(z_m).div(loop_z), z_m.mul(z_s).div(loop_z))
}

/// `omega_s = ±2·pi·f/p`: synchronous shaft speed, signed by the drive sense, rad/s.
pub fn omega_s(m: &Machine, mains: &Mains) -> f64 {
    mains.sense.sign() * mains.omega_e() / m.pole_pairs()
}

/// `M(s) = 3·p·|V_th|²·R_r·s / (omega_e·|s·(Z_th + j·X_lr) + R_r|²)`: the static moment at slip
/// `s = (omega_s − omega)/omega_s`, signed by the drive sense, N·m. Written without `R_r/s`,
/// so `s = 0` gives 0.
pub fn moment(m: &Machine, mains: &Mains, s: f64) -> f64 {
    let (v_th, z_th) = thevenin(m, mains);
    let w = mains.omega_e();
    let rotor_loop = C(s * z_th.0 + m.r_r, s * (z_th.1 + w * m.l_lr));
    let magnitude = 3.0 * m.pole_pairs() * v_th.abs2() * m.r_r * s / (w * rotor_loop.abs2());
    mains.sense.sign() * magnitude
}

/// `I_s(s)`: the stator current at slip `s`, A rms.
pub fn current(m: &Machine, mains: &Mains, s: f64) -> f64 {
    let w = mains.omega_e();
    let z_m = C(0.0, w * m.l_m);
    // Rotor branch as an admittance, s/(R_r + j·s·X_lr), so that s = 0 is an open rotor.
    let y_r = C(s, 0.0).div(C(m.r_r, s * w * m.l_lr));
    let z_parallel = z_m.div(C(1.0, 0.0).add(z_m.mul(y_r)));
    let z = C(m.r_s, w * m.l_ls).add(z_parallel);
    mains.u_line / 3f64.sqrt() / z.abs2().sqrt()
}

/// The breakdown point `(s_k, M_k)`: `s_k = R_r/|Z_th + j·X_lr|` and the moment there
/// (signed by the sense), 1 and N·m.
pub fn breakdown(m: &Machine, mains: &Mains) -> (f64, f64) {
    let (_, z_th) = thevenin(m, mains);
    let s_k = m.r_r / z_th.add(C(0.0, mains.omega_e() * m.l_lr)).abs2().sqrt();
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
