//! A force or acceleration that is affine in the body's accelerations `qdd`: the way the
//! constraint forces of stuck blocks depend on the body they stand on.

use std::ops::{Add, Mul, Sub};

use nalgebra::Vector4;

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Affine {
    /// The part independent of `qdd`.
    pub c: f64,
    /// The coefficients of `(xdd, ydd, alphadd, phidd)`.
    pub q: [f64; 4],
}

impl Affine {
    pub const ZERO: Affine = Affine { c: 0.0, q: [0.0; 4] };

    pub fn constant(c: f64) -> Self {
        Affine { c, q: [0.0; 4] }
    }

    /// The value of `q·qdd` for one sieve point's Jacobian row: no constant part.
    pub fn along(q: [f64; 4]) -> Self {
        Affine { c: 0.0, q }
    }

    pub fn at(&self, qdd: &Vector4<f64>) -> f64 {
        self.c + self.q[0] * qdd[0] + self.q[1] * qdd[1] + self.q[2] * qdd[2] + self.q[3] * qdd[3]
    }
}

impl Add for Affine {
    type Output = Affine;
    fn add(self, o: Affine) -> Affine {
        let mut q = self.q;
        for (a, b) in q.iter_mut().zip(o.q) {
            *a += b;
        }
        Affine { c: self.c + o.c, q }
    }
}

impl Sub for Affine {
    type Output = Affine;
    fn sub(self, o: Affine) -> Affine {
        self + o * -1.0
    }
}

impl Add<f64> for Affine {
    type Output = Affine;
    fn add(self, c: f64) -> Affine {
        Affine { c: self.c + c, q: self.q }
    }
}

impl Mul<f64> for Affine {
    type Output = Affine;
    fn mul(self, s: f64) -> Affine {
        Affine { c: self.c * s, q: self.q.map(|v| v * s) }
    }
}
