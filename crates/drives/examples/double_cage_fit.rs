//! The rule behind `DoubleCage::four_a_112ma6`: the stator constants of the single-cage fit
//! (`R_s`, `L_ls`, `L_m`) kept, the two cages' `R_r1`, `L_lr1`, `R_r2`, `L_lr2` fitted by
//! least squares to the data-sheet points of the 4A112MA6 (README, "Double cage"). Each point's
//! relative error is weighted by its tolerance (10 %, the starting current 15 %);
//! Levenberg–Marquardt in the logarithms of the four constants from a grid of starts. Prints
//! the fitted constants and the data-sheet table of the three drive models.
//!
//! ```text
//! cargo run --release -p drives --example double_cage_fit
//! ```

use drives::{steady, Catalogue, DoubleCage, Kloss, Machine, Mains};

/// Data-sheet point, its tolerance, and how a circuit gives it.
struct Point {
    name: &'static str,
    tolerance: f64,
    sheet: f64,
}

fn points(cat: &Catalogue) -> [Point; 6] {
    let (m_n, i_n) = (cat.m_n(), cat.i_n());
    [
        Point { name: "rated moment at s_n, N·m", tolerance: 0.10, sheet: m_n },
        Point { name: "rated current, A", tolerance: 0.10, sheet: i_n },
        Point { name: "rated power factor", tolerance: 0.10, sheet: cat.cos_phi_n },
        Point { name: "starting moment, N·m", tolerance: 0.10, sheet: cat.start_ratio * m_n },
        Point { name: "starting current, A", tolerance: 0.15, sheet: cat.start_current_ratio * i_n },
        Point { name: "breakdown moment, N·m", tolerance: 0.10, sheet: cat.breakdown_ratio * m_n },
    ]
}

/// The six data-sheet quantities of a circuit, in the order of [`points`].
fn values<M: drives::Circuit<N>, const N: usize>(m: &M, mains: &Mains, s_n: f64) -> [f64; 6] {
    [
        steady::moment(m, mains, s_n).abs(),
        steady::current(m, mains, s_n),
        steady::power_factor(m, mains, s_n),
        steady::moment(m, mains, 1.0).abs(),
        steady::current(m, mains, 1.0),
        steady::breakdown(m, mains).1.abs(),
    ]
}

/// The unknowns: the two cages' resistances and leakages.
const K: usize = 4;

fn cage(single: &Machine, x: &[f64; K]) -> DoubleCage {
    let [r_r1, l_lr1, r_r2, l_lr2] = x.map(f64::exp);
    DoubleCage { r_s: single.r_s, l_ls: single.l_ls, l_m: single.l_m, r_r1, l_lr1, r_r2, l_lr2, p: single.p }
}

/// Weighted relative errors of the circuit with log-constants `x`.
fn residuals(single: &Machine, mains: &Mains, cat: &Catalogue, x: &[f64; K]) -> [f64; 6] {
    let v = values(&cage(single, x), mains, cat.s_n(single.p));
    let p = points(cat);
    std::array::from_fn(|i| (v[i] / p[i].sheet - 1.0) / p[i].tolerance)
}

fn sum_sq(r: &[f64; 6]) -> f64 {
    r.iter().map(|x| x * x).sum()
}

/// Solves `a·x = b` (K×K) by Gaussian elimination with partial pivoting.
fn solve(mut a: [[f64; K]; K], mut b: [f64; K]) -> [f64; K] {
    for c in 0..K {
        let pivot = (c..K).max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs())).unwrap_or(c);
        a.swap(c, pivot);
        b.swap(c, pivot);
        for r in c + 1..K {
            let f = a[r][c] / a[c][c];
            let pivot_row = a[c];
            a[r].iter_mut().zip(pivot_row).skip(c).for_each(|(x, p)| *x -= f * p);
            b[r] -= f * b[c];
        }
    }
    let mut x = [0.0; K];
    for r in (0..K).rev() {
        x[r] = (b[r] - (r + 1..K).map(|k| a[r][k] * x[k]).sum::<f64>()) / a[r][r];
    }
    x
}

/// Levenberg–Marquardt from `x`, numeric Jacobian.
fn fit(f: impl Fn(&[f64; K]) -> [f64; 6], mut x: [f64; K]) -> ([f64; K], f64) {
    let (mut r, mut lambda) = (f(&x), 1e-2);
    for _ in 0..200 {
        let jac: [[f64; K]; 6] = {
            let cols: [[f64; 6]; K] = std::array::from_fn(|k| {
                let mut y = x;
                y[k] += 1e-7;
                let ry = f(&y);
                std::array::from_fn(|i| (ry[i] - r[i]) / 1e-7)
            });
            std::array::from_fn(|i| std::array::from_fn(|k| cols[k][i]))
        };
        let jtj: [[f64; K]; K] =
            std::array::from_fn(|a| std::array::from_fn(|b| (0..6).map(|i| jac[i][a] * jac[i][b]).sum()));
        let jtr: [f64; K] = std::array::from_fn(|a| -(0..6).map(|i| jac[i][a] * r[i]).sum::<f64>());
        loop {
            let mut damped = jtj;
            (0..K).for_each(|k| damped[k][k] *= 1.0 + lambda);
            let step = solve(damped, jtr);
            let trial: [f64; K] = std::array::from_fn(|k| x[k] + step[k]);
            let rt = f(&trial);
            if sum_sq(&rt) < sum_sq(&r) {
                (x, r, lambda) = (trial, rt, lambda / 3.0);
                break;
            }
            lambda *= 4.0;
            if lambda > 1e10 {
                return (x, sum_sq(&r));
            }
        }
    }
    (x, sum_sq(&r))
}

fn main() {
    let (single, mains, cat) = (Machine::default(), Mains::default(), Catalogue::four_a_112ma6());
    let f = |x: &[f64; K]| residuals(&single, &mains, &cat, x);
    let starts = [1.0, 3.0, 9.0].iter().flat_map(|&r1| {
        [0.002, 0.008].iter().flat_map(move |&l1| {
            [0.5, 1.5].iter().flat_map(move |&r2| [0.01, 0.04].iter().map(move |&l2| [r1, l1, r2, l2].map(f64::ln)))
        })
    });
    let best = starts.map(|x0| fit(f, x0)).min_by(|a, b| a.1.total_cmp(&b.1)).map(|(x, _)| x).unwrap_or_default();
    let fitted = cage(&single, &best);
    println!(
        "fitted: R_r1 = {:.4} Ohm, L_lr1 = {:.5} H, R_r2 = {:.4} Ohm, L_lr2 = {:.5} H",
        fitted.r_r1, fitted.l_lr1, fitted.r_r2, fitted.l_lr2
    );
    let used = DoubleCage::four_a_112ma6();
    let s_n = cat.s_n(single.p);
    let (double, single_v) = (values(&used, &mains, s_n), values(&single, &mains, s_n));
    let kloss = Kloss::default();
    let kloss_rated = kloss.moment(kloss.synchronous_speed() * (1.0 - s_n)).abs();
    let kloss_v = [Some(kloss_rated), None, None, Some(kloss.moment(0.0).abs()), None, Some(kloss.m_k)];
    println!("\n| quantity | data sheet | tolerance | double cage | single cage | Kloss |\n|---|---|---|---|---|---|");
    for (i, p) in points(&cat).iter().enumerate() {
        let rel = |v: f64| format!("{v:.3} ({:+.1} %)", 100.0 * (v / p.sheet - 1.0));
        let k = kloss_v[i].map_or("—".to_string(), rel);
        let tol = 100.0 * p.tolerance;
        println!("| {} | {:.3} | {tol:.0} % | {} | {} | {k} |", p.name, p.sheet, rel(double[i]), rel(single_v[i]));
    }
    let (s_k2, _) = steady::breakdown(&used, &mains);
    let (s_k1, _) = steady::breakdown(&single, &mains);
    println!("| breakdown slip | — | — | {s_k2:.3} | {s_k1:.3} | {:.3} |", kloss.s_k);
}
