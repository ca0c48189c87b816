//! Steady amplitude without feed: the hybrid model driven by the Kloss motor against the
//! forced response of the linearised machine and against the paper's amplitudes.

use drives::Kloss;
use nalgebra::{Complex, Matrix3, Vector3};
use screen_model::{ropes, Model, Params, Settings};
use screen_studies::paper;
use screen_studies::scenarios::steady;

/// `K = −∂Q/∂q` of the rope forces at the frame origin (the gravity of the body is uniform
/// and adds no stiffness).
fn rope_stiffness(model: &Model) -> Matrix3<f64> {
    let force = |q: Vector3<f64>| {
        let rk = ropes::kinematics(model, [q[0], q[1], q[2]], [0.0; 3]);
        let s = rk.f.map(|f| model.p.k * (model.s0 + f));
        Vector3::from(ropes::generalized_force(model, s, rk.delta))
    };
    let mut k = Matrix3::zeros();
    for c in 0..3 {
        let mut dq = Vector3::zeros();
        dq[c] = 1e-6;
        k.set_column(c, &(-(force(dq) - force(-dq)) / 2e-6));
    }
    k
}

/// Amplitudes of `x`, `y` of the linear machine under the rotating unbalance at speed `omega`:
/// force `m_n·e·omega²·(−cos, sin, −H_o·cos)(omega·t)` (eq. 2a–2c at constant speed).
fn linear_response(p: &Params, omega: f64) -> (f64, f64) {
    let model = Model::new(*p).unwrap();
    let a = screen_model::body::mass_matrix(&model, (0.0, 1.0));
    let mass = a.fixed_view::<3, 3>(0, 0).into_owned();
    let f = p.m_n * p.e * omega * omega;
    // Complex amplitudes of the forcing: cos ↦ 1, sin ↦ −i.
    let force = Vector3::new(Complex::new(-f, 0.0), Complex::new(0.0, -f), Complex::new(-p.h_o * f, 0.0));
    let dynamic = (rope_stiffness(&model) - mass * (omega * omega)).map(|v| Complex::new(v, 0.0));
    let x = dynamic.lu().solve(&force).unwrap();
    (x[0].norm(), x[1].norm())
}

/// A_x, A_y within 3 % of the linear forced response at the measured speed and of the paper
/// (its cases without feed, `data/paper.csv`).
#[test]
fn amplitudes_match_the_linear_response_and_the_paper() {
    let kloss = Kloss::default();
    let drive = |omega: f64| kloss.moment(omega);
    let without_feed: Vec<paper::Case> = paper::cases().into_iter().filter(|c| c.feed == 0.001).collect();
    assert_eq!(without_feed.len(), 2, "both machines without feed");
    for case in without_feed {
        let p = case.params();
        let s = steady(p, Settings::default(), &drive, 12.0).unwrap();
        let (lin_x, lin_y) = linear_response(&p, s.omega);
        let rel = |a: f64, b: f64| (a - b).abs() / b;
        println!(
            "m_n {}: A_x {:.6} lin {:.6} paper {}; A_y {:.6} lin {:.6} paper {}",
            p.m_n, s.a_x, lin_x, case.a_x, s.a_y, lin_y, case.a_y
        );
        assert!(rel(s.a_x, lin_x) < 0.03, "m_n {}: A_x {} vs linear {}", p.m_n, s.a_x, lin_x);
        assert!(rel(s.a_y, lin_y) < 0.03, "m_n {}: A_y {} vs linear {}", p.m_n, s.a_y, lin_y);
        assert!(rel(s.a_x, case.a_x) < 0.03, "m_n {}: A_x {} vs paper {}", p.m_n, s.a_x, case.a_x);
        assert!(rel(s.a_y, case.a_y) < 0.03, "m_n {}: A_y {} vs paper {}", p.m_n, s.a_y, case.a_y);
        // Far above resonance the amplitude tends to m_n·e/(m_o + m_n).
        let limit = p.m_n * p.e / (p.m_o + p.m_n);
        assert!(rel(lin_y, limit) < 0.1, "linear {lin_y} vs limit {limit}");
    }
}
