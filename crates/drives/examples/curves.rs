//! Prints the static torque–speed curves of the three drive models as CSV: the Kloss
//! characteristic of docs/model.md and the equivalent circuits of the single and the double cage.

use drives::{steady, DoubleCage, Kloss, Machine, Mains};

fn main() {
    let (kloss, single, double, mains) =
        (Kloss::default(), Machine::default(), DoubleCage::default(), Mains::default());
    let omega_s = kloss.synchronous_speed();
    println!("omega,slip,M_kloss,M_single,M_double");
    for k in 0..=200 {
        let slip = 1.0 - k as f64 / 200.0;
        let omega = omega_s * (1.0 - slip);
        let (m1, m2) = (steady::moment(&single, &mains, slip), steady::moment(&double, &mains, slip));
        println!("{omega},{slip},{},{m1},{m2}", kloss.moment(omega));
    }
}
