//! The classical fourth-order Runge–Kutta step on a fixed-size state: no allocation.

/// Advances `x` from `t` by `h` with `dx/dt = f(t, x)`, written by `f` into its third argument.
pub fn rk4_step<const N: usize>(f: impl Fn(f64, &[f64; N], &mut [f64; N]), t: f64, h: f64, x: &mut [f64; N]) {
    let mut k1 = [0.0; N];
    let mut k2 = [0.0; N];
    let mut k3 = [0.0; N];
    let mut k4 = [0.0; N];
    let shifted = |k: &[f64; N], c: f64| -> [f64; N] { std::array::from_fn(|i| x[i] + c * k[i]) };
    f(t, x, &mut k1);
    f(t + 0.5 * h, &shifted(&k1, 0.5 * h), &mut k2);
    f(t + 0.5 * h, &shifted(&k2, 0.5 * h), &mut k3);
    f(t + h, &shifted(&k3, h), &mut k4);
    for i in 0..N {
        x[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fourth_order_on_a_rotation() {
        // x' = J·x turns the unit vector; the error after one turn shrinks 16-fold per halving.
        let error = |n: usize| {
            let h = std::f64::consts::TAU / n as f64;
            let mut x = [1.0, 0.0];
            for k in 0..n {
                rk4_step(|_, x, dx| *dx = [-x[1], x[0]], k as f64 * h, h, &mut x);
            }
            ((x[0] - 1.0).powi(2) + x[1].powi(2)).sqrt()
        };
        let ratio = error(40) / error(80);
        assert!((ratio - 16.0).abs() < 1.0, "ratio {ratio}");
    }
}
