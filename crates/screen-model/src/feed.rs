//! The feed's constraint forces (eq. 18–19): `L` elements stacked in each column normal to
//! the riddle, `L` layers stacked along it.
//!
//! Bodies joined by held joints (stuck contacts, sticking interfaces) move as one block. Every
//! block but the lowest is free: its joint to what is below is not held, so its forces are
//! known numbers. Only a block held to the sieve moves with the body, and its forces depend on
//! the sieve's acceleration there: a column's on one number (`ydd + p_j·alphadd`), the layers'
//! on the sieve's acceleration along the riddle and, through the friction's normal loads, on
//! `ydd` and `alphadd`.

use std::ops::{Add, Mul, Sub};

use crate::layout::LAYERS;

/// Masses of the blocks a stack can form: `mass[n − 1]` of n equal bodies, and its inverse.
#[derive(Clone, Copy, Debug)]
pub struct Stack {
    pub mass: [f64; LAYERS],
    pub inv_mass: [f64; LAYERS],
}

impl Stack {
    pub fn of(body: f64) -> Stack {
        let mass: [f64; LAYERS] = std::array::from_fn(|n| (n + 1) as f64 * body);
        Stack { mass, inv_mass: mass.map(|m| 1.0 / m) }
    }
}

/// The lowest body of the block whose top body is `hi − 1`: the bodies below it joined by held
/// joints, down to a joint that is not held (or to body 0). The stacks are solved block by block
/// from the top, each block's bodies `lo..hi`.
#[inline(always)]
fn block_bottom(held: &[bool; LAYERS], hi: usize) -> usize {
    let mut lo = hi - 1;
    while lo > 0 && held[lo] {
        lo -= 1;
    }
    lo
}

/// A column normal to the riddle, solved: the force `F_c` of each contact on the element above
/// it, `slope[c]·a + offset[c]`, with `a` the sieve's normal acceleration under the column;
/// the elements below `on_sieve` move with the sieve, the others at `free_acc`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Column {
    pub slope: [f64; LAYERS],
    pub offset: [f64; LAYERS],
    pub on_sieve: usize,
    pub free_acc: [f64; LAYERS],
}

impl Column {
    /// Solves the column from the top: `held[c]` says contact c is stuck, `free[c]` is the force
    /// of a contact that is not; `g_normal` is gravity's normal component. A block from `lo`
    /// to `hi` carries on top the force of the contact under the block above, `free[hi]`.
    #[inline]
    pub fn solve(&mut self, held: &[bool; LAYERS], free: &[f64; LAYERS], stack: &Stack, g_normal: f64) {
        let mut hi = LAYERS;
        let mut above = 0.0;
        while hi > 0 {
            let lo = block_bottom(held, hi);
            if lo == 0 && held[0] {
                // F_c = (hi − c)·m·(a + g_n) + F_above: what the bodies above c need.
                for c in 0..hi {
                    let carried = stack.mass[hi - 1 - c];
                    self.slope[c] = carried;
                    self.offset[c] = carried * g_normal + above;
                }
                self.on_sieve = hi;
                return;
            }
            let acc = (free[lo] - above) * stack.inv_mass[hi - 1 - lo] - g_normal;
            self.slope[lo] = 0.0;
            self.offset[lo] = free[lo];
            self.free_acc[lo] = acc;
            for c in lo + 1..hi {
                self.slope[c] = 0.0;
                self.offset[c] = (acc + g_normal) * stack.mass[hi - 1 - c] + above;
                self.free_acc[c] = acc;
            }
            above = free[lo];
            hi = lo;
        }
        self.on_sieve = 0;
    }

    /// The acceleration of element c and the force under it, for the sieve's acceleration `a`.
    pub fn at(&self, c: usize, a: f64) -> (f64, f64) {
        let acc = if c < self.on_sieve { a } else { self.free_acc[c] };
        (acc, self.slope[c] * a + self.offset[c])
    }
}

/// A quantity affine in the body's accelerations along and normal to the riddle and in its
/// rotation: `c + x·xdd + y·ydd + alpha·alphadd` (the feed never depends on `phidd`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Lin {
    pub c: f64,
    pub x: f64,
    pub y: f64,
    pub alpha: f64,
}

impl Lin {
    pub const ZERO: Lin = Lin { c: 0.0, x: 0.0, y: 0.0, alpha: 0.0 };

    pub fn at(&self, xdd: f64, ydd: f64, alphadd: f64) -> f64 {
        self.c + self.x * xdd + self.y * ydd + self.alpha * alphadd
    }
}

impl Add for Lin {
    type Output = Lin;
    fn add(self, o: Lin) -> Lin {
        Lin { c: self.c + o.c, x: self.x + o.x, y: self.y + o.y, alpha: self.alpha + o.alpha }
    }
}

impl Sub for Lin {
    type Output = Lin;
    fn sub(self, o: Lin) -> Lin {
        Lin { c: self.c - o.c, x: self.x - o.x, y: self.y - o.y, alpha: self.alpha - o.alpha }
    }
}

impl Mul<f64> for Lin {
    type Output = Lin;
    fn mul(self, s: f64) -> Lin {
        Lin { c: self.c * s, x: self.x * s, y: self.y * s, alpha: self.alpha * s }
    }
}

/// The layers along the riddle, solved: the traction `T_c` on each layer from below and each
/// layer's acceleration, affine in the body's accelerations.
#[derive(Clone, Copy, Debug)]
pub struct Layers {
    pub traction: [Lin; LAYERS],
    pub acc: [Lin; LAYERS],
}

impl Layers {
    /// Solves the layers from the top: `held[c]` says interface c sticks, `free[c]` is the
    /// traction of one that slips; `sieve` is the sieve's acceleration along the riddle,
    /// `g_along` gravity's component along the riddle.
    #[inline]
    pub fn solve(held: &[bool; LAYERS], free: &[Lin; LAYERS], sieve: Lin, stack: &Stack, g_along: f64) -> Layers {
        let mut out = Layers { traction: [Lin::ZERO; LAYERS], acc: [Lin::ZERO; LAYERS] };
        let gravity = Lin { c: g_along, ..Lin::ZERO };
        let mut above = Lin::ZERO;
        let mut hi = LAYERS;
        while hi > 0 {
            let lo = block_bottom(held, hi);
            let on_sieve = lo == 0 && held[0];
            let acc = if on_sieve {
                sieve
            } else {
                out.traction[lo] = free[lo];
                (free[lo] - above) * stack.inv_mass[hi - 1 - lo] + gravity
            };
            // A held interface carries what the layers above it need.
            for c in (if on_sieve { lo } else { lo + 1 })..hi {
                out.traction[c] = (acc - gravity) * stack.mass[hi - 1 - c] + above;
            }
            out.acc[lo..hi].fill(acc);
            above = out.traction[lo];
            hi = lo;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const M: f64 = 0.3;
    const G: f64 = 9.81;

    #[test]
    fn a_column_resting_on_the_sieve_carries_its_weight_and_its_inertia() {
        let mut col = Column::default();
        col.solve(&[true; 4], &[0.0; 4], &Stack::of(M), G);
        assert_eq!(col.on_sieve, 4);
        for (c, n) in [(0, 4.0), (1, 3.0), (2, 2.0), (3, 1.0)] {
            // At rest each contact carries the elements above it; accelerating the sieve by a
            // adds n·m·a.
            let (_, rest) = col.at(c, 0.0);
            let (acc, pushed) = col.at(c, 2.0);
            assert!((rest - n * M * G).abs() < 1e-12);
            assert!((pushed - rest - n * M * 2.0).abs() < 1e-12);
            assert_eq!(acc, 2.0);
        }
    }

    #[test]
    fn a_free_block_obeys_newton_with_the_forces_at_its_ends() {
        // Elements 2 and 3 stuck together in flight on a spring force 5 N under them; 0 and 1
        // on the sieve, the contact under 2 open beyond its free force.
        let held = [true, true, false, true];
        let free = [0.0, 0.0, 5.0, 0.0];
        let mut col = Column::default();
        col.solve(&held, &free, &Stack::of(M), G);
        assert_eq!(col.on_sieve, 2);
        let expected = 5.0 / (2.0 * M) - G;
        assert!((col.at(2, 0.0).0 - expected).abs() < 1e-12 && (col.at(3, 0.0).0 - expected).abs() < 1e-12);
        // The stuck contact inside the block carries what the top element needs.
        assert!((col.at(3, 0.0).1 - M * (expected + G)).abs() < 1e-12);
        // The block on the sieve carries the free block's force on top of its own weight.
        assert!((col.at(1, 0.0).1 - (M * G + 5.0)).abs() < 1e-12);
    }

    #[test]
    fn sticking_layers_follow_the_sieve_and_slipping_ones_feel_their_friction() {
        let sieve = Lin { x: 1.0, alpha: -0.1, ..Lin::ZERO };
        let friction = Lin { c: -2.0, y: 0.5, ..Lin::ZERO };
        let held = [true, true, false, false];
        let free = [Lin::ZERO, Lin::ZERO, friction, friction];
        let layers = Layers::solve(&held, &free, sieve, &Stack::of(M), G);
        assert_eq!(layers.acc[0], sieve);
        assert_eq!(layers.acc[1], sieve);
        // The top layer alone: M·xdd = T_3 + M·g_a.
        let top = layers.acc[3].at(0.0, 1.0, 0.0);
        assert!((top - ((-2.0 + 0.5) / M + G)).abs() < 1e-12);
        // Interface 1 (held) carries layer 2's inertia less gravity, plus the slipping traction.
        let (xdd, ydd, add) = (0.3, 1.0, 0.2);
        let t1 = layers.traction[1].at(xdd, ydd, add);
        let expected = M * (sieve.at(xdd, ydd, add) - G) + friction.at(xdd, ydd, add);
        assert!((t1 - expected).abs() < 1e-12);
    }
}
