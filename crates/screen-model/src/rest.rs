//! The rest state of the loaded machine (docs/model.md, "Rest state"): rates zero, the
//! unbalance hanging, the feed columns statically compressed and held by static friction,
//! the body where ropes, feed and gravity balance.

use nalgebra::{Matrix3, Vector3};

use crate::model::Model;
use crate::modes::{each_law, EachLaw, Member, Modes, NG};
use crate::rhs::{evaluate, Form};
use crate::state::*;

/// Newton iterations allowed for the body's balance.
const MAX_ITERATIONS: usize = 50;

/// Computes the rest state: the body's balance by Newton's method on the accelerations that
/// the right-hand side gives, with the feed stuck and sticking.
pub fn rest_state(model: &Model) -> (State, Modes) {
    let modes = modes_while(model, true);
    let mut q = Vector3::zeros();
    let accelerations = |q: &Vector3<f64>| {
        let y = place(model, q);
        let (mut dy, mut g) = ([0.0; N], [0.0; NG]);
        evaluate(model, &y, Form::Modal(&modes), &Load::default(), &mut dy, &mut g);
        Vector3::new(dy[X + RATE], dy[Y + RATE], dy[ALPHA + RATE])
    };
    for _ in 0..MAX_ITERATIONS {
        let r = accelerations(&q);
        if r.amax() < 1e-14 {
            break;
        }
        let mut jac = Matrix3::zeros();
        for k in 0..3 {
            let mut dq = q;
            let step = 1e-7;
            dq[k] += step;
            jac.set_column(k, &((accelerations(&dq) - r) / step));
        }
        match jac.lu().solve(&r) {
            Some(delta) => q -= delta,
            None => break,
        }
    }
    (place(model, &q), modes_while(model, false))
}

/// Each element's mode while the balance is sought ([`crate::laws::Law::BALANCE`]) or, once it
/// is found, at rest ([`crate::laws::Law::at_rest`]).
fn modes_while(model: &Model, seeking: bool) -> Modes {
    struct Rest<'a>(&'a Model, bool, Modes);
    impl EachLaw for Rest<'_> {
        fn law<L: Member>(&mut self) {
            for (k, mode) in L::of_mut(&mut self.2).iter_mut().enumerate() {
                *mode = if self.1 { L::BALANCE } else { L::at_rest(&L::coefficients(self.0, k)) };
            }
        }
    }
    let mut rest = Rest(model, seeking, Modes::REST);
    each_law(&mut rest);
    rest.2
}

/// The machine at rest with the body at `q = (x, y, alpha)`: the unbalance hanging at
/// `phi + beta = −pi/2`, each law's elements where it places them ([`crate::laws::Law::settle`]).
fn place(model: &Model, q: &Vector3<f64>) -> State {
    struct Settle<'a>(&'a Model, &'a mut Coordinates);
    impl EachLaw for Settle<'_> {
        fn law<L: Member>(&mut self) {
            L::settle(self.0, self.1);
        }
    }
    let mut y = [0.0; N];
    y[X] = q[0];
    y[Y] = q[1];
    y[ALPHA] = q[2];
    y[PHI] = -std::f64::consts::FRAC_PI_2 - model.p.beta;
    each_law(&mut Settle(model, coordinates_mut(&mut y)));
    y
}
