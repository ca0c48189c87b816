//! Physics of the dq model: its steady states against the equivalent circuit, the data sheet,
//! the drive sense, switch-off, DC braking and the run-up with the rotor's inertia; for the
//! single and the double cage.

use drives::double_cage::{PSI_R2_ALPHA, PSI_R2_BETA};
use drives::dq::{Dq, PSI_R_ALPHA, PSI_R_BETA};
use drives::{
    steady, BrakeCurve, Catalogue, Circuit, DcBraking, DoubleCage, DoubleCageMotor, InductionMotor, Kloss, Machine,
    Mains, Program, RunUp, Sense, Start,
};

const H: f64 = 1e-3;

fn motor(mains: Mains, program: Program) -> InductionMotor {
    InductionMotor::new(Machine::default(), mains, program).unwrap()
}

/// Runs the motor at the held speed `omega` for `t_end` and returns the mean moment over the
/// last 0.1 s and its largest deviation from that mean.
fn settle<C: Circuit<N>, const N: usize>(motor: &mut Dq<C, N>, omega: f64, t_end: f64) -> (f64, f64) {
    let n = (t_end / H).round() as usize;
    let tail = (0.1 / H) as usize;
    let mut moments = Vec::with_capacity(tail);
    for k in 0..n {
        let t = k as f64 * H;
        motor.advance(t, H, omega, omega);
        if k >= n - tail {
            moments.push(motor.outputs(t + H).m);
        }
    }
    let mean = moments.iter().sum::<f64>() / tail as f64;
    let ripple = moments.iter().map(|m| (m - mean).abs()).fold(0.0, f64::max);
    (mean, ripple)
}

/// The dq model at held speeds settles on the static moment and current of its own circuit.
fn settles_on_the_static_curve<C: Circuit<N>, const N: usize>(machine: C) {
    let mains = Mains::default();
    let (s_k, _) = steady::breakdown(&machine, &mains);
    let omega_s = steady::omega_s(&machine, &mains);
    for s in [0.02, 0.047, 0.1, s_k, 0.5, 1.0] {
        let mut m = Dq::new(machine, mains, Program::default()).unwrap();
        let (mean, ripple) = settle(&mut m, omega_s * (1.0 - s), 2.0);
        let expected = steady::moment(&machine, &mains, s);
        assert!((mean / expected - 1.0).abs() < 0.02, "s = {s}: dq {mean}, circuit {expected}");
        assert!(ripple < 0.01 * expected.abs(), "s = {s}: not settled, ripple {ripple}");
        // The current settles on the circuit's too.
        let i = m.outputs(2.0).i_s;
        let i_expected = steady::current(&machine, &mains, s);
        assert!((i / i_expected - 1.0).abs() < 0.02, "s = {s}: I {i}, circuit {i_expected}");
    }
}

#[test]
fn steady_moment_at_a_held_speed_lies_on_the_static_curve() {
    settles_on_the_static_curve(Machine::default());
}

#[test]
fn double_cage_at_a_held_speed_lies_on_its_static_curve() {
    settles_on_the_static_curve(DoubleCage::default());
}

/// At synchronous speed only the magnetising power flows: no moment, `P_el = 3·I²·R_s`.
fn no_moment_at_synchronous_speed_for<C: Circuit<N>, const N: usize>(machine: C) {
    let mains = Mains::default();
    let mut m = Dq::new(machine, mains, Program::default()).unwrap();
    let (mean, _) = settle(&mut m, steady::omega_s(&machine, &mains), 2.0);
    let (_, m_k) = steady::breakdown(&machine, &mains);
    assert!(mean.abs() < 1e-3 * m_k.abs(), "M(omega_s) = {mean}");
    let out = m.outputs(2.0);
    assert!((out.p_el / (3.0 * out.i_s * out.i_s * machine.resistance(0)) - 1.0).abs() < 0.01);
}

#[test]
fn no_moment_at_synchronous_speed() {
    no_moment_at_synchronous_speed_for(Machine::default());
    no_moment_at_synchronous_speed_for(DoubleCage::default());
}

#[test]
fn breakdown_moment_matches_the_data_sheet() {
    let (machine, mains, cat) = (Machine::default(), Mains::default(), Catalogue::four_a_112ma6());
    let (s_k, m_k) = steady::breakdown(&machine, &mains);
    let sheet = cat.breakdown_ratio * cat.m_n();
    assert!((m_k.abs() / sheet - 1.0).abs() < 0.10, "M_k = {m_k}, data sheet {sheet}");
    // Close to the Kloss defaults of docs/model.md.
    let kloss = Kloss::default();
    assert!((m_k.abs() / kloss.m_k - 1.0).abs() < 0.12 && (s_k / kloss.s_k - 1.0).abs() < 0.2);
}

/// The double cage fitted to the data sheet (README, "Double cage"): rated moment, current and
/// power factor, starting and breakdown moment within 10 %. Its starting current stays below the
/// data sheet's by about 30 % (the stator constants kept from the single cage limit it); the
/// test pins that it lies between the single cage's and the data sheet's.
#[test]
fn double_cage_meets_the_data_sheet() {
    let (dc, mains, cat) = (DoubleCage::default(), Mains::default(), Catalogue::four_a_112ma6());
    let s_n = cat.s_n(dc.p);
    let within = |name: &str, model: f64, sheet: f64, tol: f64| {
        assert!((model / sheet - 1.0).abs() <= tol, "{name}: model {model}, data sheet {sheet}");
    };
    within("M(s_n)", steady::moment(&dc, &mains, s_n).abs(), cat.m_n(), 0.10);
    within("I(s_n)", steady::current(&dc, &mains, s_n), cat.i_n(), 0.10);
    within("cos phi(s_n)", steady::power_factor(&dc, &mains, s_n), cat.cos_phi_n, 0.10);
    within("M_start", steady::moment(&dc, &mains, 1.0).abs(), cat.start_ratio * cat.m_n(), 0.10);
    within("M_k", steady::breakdown(&dc, &mains).1.abs(), cat.breakdown_ratio * cat.m_n(), 0.10);
    let i_start = steady::current(&dc, &mains, 1.0);
    let single = steady::current(&Machine::default(), &mains, 1.0);
    assert!(single < i_start && i_start < cat.start_current_ratio * cat.i_n(), "I_start {i_start}");
}

/// A single cage with constant constants has no current displacement in the rotor bars, so its
/// starting moment and current are those of the running rotor's resistance: about half the
/// data sheet's. The constants favour the running region and the breakdown point (README); this
/// test pins the known shortfall, and that the starting moment is the Kloss default's.
#[test]
fn starting_moment_is_the_single_cage_value_not_the_data_sheet_value() {
    let (machine, mains, cat) = (Machine::default(), Mains::default(), Catalogue::four_a_112ma6());
    let m_start = steady::moment(&machine, &mains, 1.0).abs();
    let ratio = m_start / (cat.start_ratio * cat.m_n());
    assert!((0.45..0.6).contains(&ratio), "M_start = {m_start} ({ratio} of the data sheet)");
    let kloss_start = Kloss::default().moment(0.0).abs();
    assert!((m_start / kloss_start - 1.0).abs() < 0.10, "Kloss {kloss_start}");
}

#[test]
fn the_sense_mirrors_states_and_outputs() {
    let program = Program::direct_on_line(0.0, 0.2);
    let neg = Mains { sense: Sense::Negative, ..Mains::default() };
    let pos = Mains { sense: Sense::Positive, ..Mains::default() };
    let (mut a, mut b) = (motor(neg, program), motor(pos, program));
    for k in 0..300 {
        let t = k as f64 * H;
        let omega = -40.0 - 100.0 * t;
        a.advance(t, H, omega, omega - 0.1);
        b.advance(t, H, -omega, -omega + 0.1);
        let (x, y) = (a.state(), b.state());
        for i in 0..4 {
            let mirrored = if i % 2 == 0 { y[i] } else { -y[i] };
            assert!((x[i] - mirrored).abs() < 1e-9 * (1.0 + x[i].abs()), "t = {t}, state {i}");
        }
        let (oa, ob) = (a.outputs(t + H), b.outputs(t + H));
        assert!((oa.m + ob.m).abs() < 1e-9 * (1.0 + oa.m.abs()));
        assert!((oa.i_s - ob.i_s).abs() < 1e-9 * (1.0 + oa.i_s) && (oa.p_el - ob.p_el).abs() < 1e-6);
    }
}

#[test]
fn after_switch_off_no_current_and_the_rotor_flux_decays_with_t_r() {
    let machine = Machine::default();
    let mut m = motor(Mains::default(), Program::direct_on_line(0.0, 1.0));
    let omega = -100.0;
    for k in 0..1000 {
        m.advance(k as f64 * H, H, omega, omega);
    }
    let flux = |m: &InductionMotor| m.state()[PSI_R_ALPHA].hypot(m.state()[PSI_R_BETA]);
    let before = flux(&m);
    for k in 1000..1100 {
        m.advance(k as f64 * H, H, omega, omega);
        assert_eq!(m.outputs((k + 1) as f64 * H), Default::default());
    }
    let t_r = machine.l_r() / machine.r_r;
    let decay = flux(&m) / before;
    assert!((decay / (-0.1 / t_r).exp() - 1.0).abs() < 1e-3, "decay {decay}, T_r = {t_r}");
}

/// The open-stator rotor in its own frame: `dψ_r/dt = −R·L_rr⁻¹·ψ_r` per axis, `L_rr` the two
/// cages' inductance matrix. Its left eigenvectors `w` give combinations `w·ψ_r` that decay each
/// with its own time constant `1/λ`, and the rotation at `p·omega` leaves their length alone.
#[test]
fn after_switch_off_no_current_and_the_two_cages_decay_with_their_own_time_constants() {
    let dc = DoubleCage::default();
    let mut m = DoubleCageMotor::new(dc, Mains::default(), Program::direct_on_line(0.0, 1.0)).unwrap();
    let omega = -100.0;
    for k in 0..1000 {
        m.advance(k as f64 * H, H, omega, omega);
    }
    // A = R·L_rr⁻¹, its eigenvalues and left eigenvectors, built here from the constants.
    let (l11, l22, l12) = (dc.l_m + dc.l_lr1, dc.l_m + dc.l_lr2, dc.l_m);
    let det = l11 * l22 - l12 * l12;
    let a = [[dc.r_r1 * l22 / det, -dc.r_r1 * l12 / det], [-dc.r_r2 * l12 / det, dc.r_r2 * l11 / det]];
    let (tr, dt) = (a[0][0] + a[1][1], a[0][0] * a[1][1] - a[0][1] * a[1][0]);
    let root = (tr * tr / 4.0 - dt).sqrt();
    let modes = [tr / 2.0 - root, tr / 2.0 + root].map(|lambda| (lambda, [a[1][0], lambda - a[0][0]]));
    let lengths = |m: &DoubleCageMotor| {
        let x = m.state();
        modes.map(|(_, w)| {
            (w[0] * x[PSI_R_ALPHA] + w[1] * x[PSI_R2_ALPHA]).hypot(w[0] * x[PSI_R_BETA] + w[1] * x[PSI_R2_BETA])
        })
    };
    let before = lengths(&m);
    for k in 1000..1100 {
        m.advance(k as f64 * H, H, omega, omega);
        assert_eq!(m.outputs((k + 1) as f64 * H), Default::default());
    }
    let after = lengths(&m);
    for (i, (lambda, _)) in modes.iter().enumerate() {
        let decay = after[i] / before[i];
        assert!((decay / (-0.1 * lambda).exp() - 1.0).abs() < 1e-3, "mode {i}: {decay}, T = {}", 1.0 / lambda);
    }
    assert!(modes[1].0 > 5.0 * modes[0].0, "two distinct time constants: {modes:?}");
}

#[test]
fn dc_braking_moment_lies_on_the_braking_curve() {
    let u_dc = 40.0;
    let program = Program {
        t_on: 0.0,
        t_off: 0.0,
        start: Start::DirectOnLine,
        braking: Some(DcBraking { u_dc, duration: 10.0 }),
    };
    let curve = BrakeCurve::dc_injection(&Machine::default(), u_dc);
    for omega in [-60.0, -curve.omega_b, -1.0, 2.0 * curve.omega_b] {
        let mut m = motor(Mains::default(), program);
        let (mean, _) = settle(&mut m, omega, 2.0);
        let expected = curve.moment(omega);
        assert!((mean / expected - 1.0).abs() < 0.02, "omega {omega}: dq {mean}, curve {expected}");
    }
}

#[test]
fn results_do_not_depend_on_the_communication_step() {
    let run = |h: f64| {
        let mut m = motor(Mains::default(), Program::direct_on_line(0.01, 0.15));
        let n = (0.2 / h).round() as usize;
        for k in 0..n {
            let t = k as f64 * h;
            m.advance(t, h, -300.0 * t, -300.0 * (t + h));
        }
        m.state()
    };
    let (coarse, fine) = (run(2e-3), run(2e-4));
    for i in 0..4 {
        assert!((coarse[i] - fine[i]).abs() < 1e-5, "state {i}: {} vs {}", coarse[i], fine[i]);
    }
}

/// The operating point of a fan-like load `M_n·(omega/omega_s)²` on the static curve.
fn static_operating_slip(machine: &Machine, mains: &Mains, m_n: f64) -> f64 {
    let excess = |s: f64| steady::moment(machine, mains, s).abs() - m_n * (1.0 - s).powi(2);
    let (mut lo, mut hi) = (1e-6, 0.2);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if excess(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

/// A fan-like load `M_L·(omega/omega_s)²` against the motion, N·m.
fn fan(load_moment: f64) -> impl Fn(f64) -> f64 {
    let omega_s = steady::omega_s(&Machine::default(), &Mains::default());
    move |omega: f64| -load_moment * omega * omega.abs() / (omega_s * omega_s)
}

/// Advances `r` from `from` to `to` in steps `H` under the load; the peak current on the way.
fn advance(r: &mut RunUp, from: f64, to: f64, load: &impl Fn(f64) -> f64) -> f64 {
    let mut peak_current: f64 = 0.0;
    let first = (from / H).round() as usize;
    for k in first..(to / H).round() as usize {
        let t = k as f64 * H;
        r.advance(t, H, load);
        peak_current = peak_current.max(r.outputs(t + H).i_s);
    }
    peak_current
}

fn run_up(program: Program, t_end: f64, load_moment: f64) -> (RunUp, f64) {
    let mut r = RunUp::new(motor(Mains::default(), program), Machine::default().j_r);
    let peak_current = advance(&mut r, 0.0, t_end, &fan(load_moment));
    (r, peak_current)
}

#[test]
fn direct_on_line_run_up_settles_on_the_static_operating_point() {
    let (machine, mains, cat) = (Machine::default(), Mains::default(), Catalogue::four_a_112ma6());
    let omega_s = steady::omega_s(&machine, &mains);
    let (r, _) = run_up(Program::default(), 1.5, cat.m_n());
    let slip = (omega_s - r.omega()) / omega_s;
    let expected = static_operating_slip(&machine, &mains, cat.m_n());
    assert!(r.omega() < 0.0, "runs in the negative sense");
    assert!((slip / expected - 1.0).abs() < 0.02, "slip {slip}, static {expected}");
}

#[test]
fn a_frequency_ramp_limits_the_current_and_reaches_the_same_speed() {
    let cat = Catalogue::four_a_112ma6();
    let ramp = Program { start: Start::Ramp { t_ramp: 1.0, boost: 0.03 }, ..Program::default() };
    let (dol, dol_peak) = run_up(Program::default(), 2.0, cat.m_n());
    let (soft, soft_peak) = run_up(ramp, 2.0, cat.m_n());
    assert!(soft_peak < 0.5 * dol_peak, "peak current: ramp {soft_peak}, direct {dol_peak}");
    assert!((soft.omega() / dol.omega() - 1.0).abs() < 1e-3);
}

/// Switched off at 0.3 s, the open stator carries no current and the rotor coasts under the
/// fan load alone: `J·omegȧ = −M_L·omega·|omega|/omega_s²`, so `1/omega` falls linearly,
/// `1/omega(t) = 1/omega(t_1) − M_L/(J·omega_s²)·(t − t_1)` (the speed is negative). From 0.5 s
/// to 1.3 s the rotor must follow it to rounding: RK4's error on this equation, whose rate
/// `M_L·|omega|/(J·omega_s²)` ≤ 0.3 1/s times the sub-step is below 1e-3, is of order
/// (1e-3)⁵ per sub-step, and what remains is 4 units in the last place per sub-step
/// (measured: 6e-15). One second of DC injection instead holds the rotor at standstill.
#[test]
fn a_switched_off_rotor_coasts_on_the_fan_law_and_dc_braking_stops_it() {
    let light = 0.5; // N·m of fan load: the rotor alone coasts for a long time.
    let (mut coasting, _) = run_up(Program::direct_on_line(0.0, 0.3), 0.5, light);
    let omega_1 = coasting.omega();
    advance(&mut coasting, 0.5, 1.3, &fan(light));
    let omega_s = steady::omega_s(&Machine::default(), &Mains::default());
    let rate = light / (Machine::default().j_r * omega_s * omega_s);
    let expected = 1.0 / (1.0 / omega_1 - rate * 0.8);
    println!("coasting from {omega_1} rad/s: {} rad/s at 1.3 s, fan law {expected} rad/s", coasting.omega());
    assert!(omega_1 < -90.0, "run up before the switch-off: {omega_1} rad/s");
    let sub_steps = 800.0 * (H / coasting.motor().max_sub_step(omega_s)).ceil();
    let rounding = 4.0 * f64::EPSILON * sub_steps;
    let error = (coasting.omega() / expected - 1.0).abs();
    assert!(
        error <= rounding,
        "{} rad/s vs {expected} rad/s: {error:e} of it ({rounding:e} allowed)",
        coasting.omega()
    );
    let braked = Program { braking: Some(DcBraking::default()), ..Program::direct_on_line(0.0, 0.3) };
    let (stopped, _) = run_up(braked, 1.3, light);
    assert!(stopped.omega().abs() < 1e-3, "braked: {} rad/s", stopped.omega());
}
