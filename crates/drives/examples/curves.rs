//! Prints the static torque–speed curves of the two drive models as CSV: the Kloss
//! characteristic of MODEL.md and the dq motor's equivalent circuit.

use drives::{steady, Kloss, Machine, Mains};

fn main() {
    let (kloss, machine, mains) = (Kloss::default(), Machine::default(), Mains::default());
    let omega_s = kloss.synchronous_speed();
    println!("omega,slip,M_kloss,M_dq");
    for k in 0..=200 {
        let slip = 1.0 - k as f64 / 200.0;
        let omega = omega_s * (1.0 - slip);
        println!("{omega},{slip},{},{}", kloss.moment(omega), steady::moment(&machine, &mains, slip));
    }
}
