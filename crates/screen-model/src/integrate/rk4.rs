//! Fixed-step classical Runge–Kutta, the simple baseline. Modes are held within a step and
//! switched at its end when a switching function has crossed zero (no location), so it
//! converges to first order through the switches.

use super::{all_finite, first_hit, Failure, Hybrid, Stats};

#[derive(Clone, Debug)]
pub struct Rk4<const N: usize, const G: usize> {
    /// The step, s.
    pub step: f64,
    k: [[f64; N]; 4],
    stage: [f64; N],
    g: [f64; G],
    pub stats: Stats,
}

impl<const N: usize, const G: usize> Rk4<N, G> {
    pub fn new(step: f64) -> Self {
        Rk4 { step, k: [[0.0; N]; 4], stage: [0.0; N], g: [0.0; G], stats: Stats::default() }
    }

    /// Advances `(t, y)` to `t_end`; steps shorter than `step` end exactly there.
    pub fn advance<S: Hybrid<N, G>>(
        &mut self,
        sys: &S,
        t: &mut f64,
        y: &mut [f64; N],
        modes: &mut S::Modes,
        t_end: f64,
    ) -> Result<(), Failure> {
        self.stats.rhs_evals += sys.resolve(*t, y, modes, &mut self.k[0], &mut self.g, None)?;
        while *t < t_end {
            let mut h = self.step.min(t_end - *t);
            if t_end - (*t + h) <= 1e-9 * h {
                h = t_end - *t;
            }
            for s in 1..4 {
                let c = if s == 3 { 1.0 } else { 0.5 };
                for i in 0..N {
                    self.stage[i] = y[i] + c * h * self.k[s - 1][i];
                }
                sys.eval(*t + c * h, &self.stage, modes, &mut self.k[s], &mut self.g);
            }
            for i in 0..N {
                y[i] += h / 6.0 * (self.k[0][i] + 2.0 * (self.k[1][i] + self.k[2][i]) + self.k[3][i]);
            }
            *t = if h == t_end - *t { t_end } else { *t + h };
            sys.eval(*t, y, modes, &mut self.k[0], &mut self.g);
            self.stats.rhs_evals += 4;
            self.stats.steps += 1;
            if !all_finite(y) {
                return Err(Failure::NotFinite { t: *t });
            }
            if first_hit(&self.g) {
                self.stats.rhs_evals += sys.resolve(*t, y, modes, &mut self.k[0], &mut self.g, None)?;
                self.stats.events += 1;
            }
        }
        Ok(())
    }
}
