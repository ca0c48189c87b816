//! The non-smooth laws against their equations in docs/model.md, at values worked out by hand
//! (the arithmetic beside each): the impact law (eq. 12–16), Coulomb friction (eq. 17), the
//! rope hysteresis (eq. 6) with the elongation's second-order term (eq. 7–11) and its force
//! components (eq. 9), the bearing's resistance (eq. 2g); then each mode's switching
//! functions and transitions, row by row of the table in "Switching functions".
//!
//! Every expected value is a few operations on decimal inputs, so the code must give it to
//! rounding: [`ULPS`] units in the last place of the value (each operation and each decimal
//! input rounds by half a unit; the hand values below lose at most a factor 10 to
//! cancellation).

use screen_model::laws::contact::Gap;
use screen_model::laws::{bearing_moment, friction_force, impact_branch, impact_force, rope_tension};
use screen_model::laws::{rope, sgn, Bearing};
use screen_model::laws::{Contact, Friction, Rope};
use screen_model::modes::contact;
use screen_model::rhs::Motion;
use screen_model::ropes;
use screen_model::state::*;
use screen_model::{Model, Params};

const ULPS: f64 = 64.0;

fn assert_close(what: &str, got: f64, want: f64) {
    let allowed = ULPS * f64::EPSILON * want.abs();
    assert!((got - want).abs() <= allowed, "{what}: {got:e}, by hand {want:e}");
}

/// A machine with round numbers: `sin beta = 0.6`, `cos beta = 0.8` (`mu` = 0.8 so the feed
/// can rest), ropes attached at `h` = 0.1 m, `a` = 0.5 m, of lengths 1 m and 0.5 m; contact
/// stiffnesses 1e7 and 2e7 N/m, `R` = 0.5; bearing `c` = 2.3e-4 N·m·s², `M_r` = 0.2 N·m.
fn machine() -> Model {
    let p = Params {
        beta: 0.75f64.atan(),
        mu: 0.8,
        h: 0.1,
        a: 0.5,
        l1: 1.0,
        l2: 0.5,
        k0: 1e7,
        k1: 2e7,
        r: 0.5,
        c: 2.3e-4,
        m_r: 0.2,
        w: 0.15,
        d1: 0.3,
        d2: 0.9,
        ..Params::throw_3_2()
    };
    Model::new(p).unwrap()
}

/// A state with round numbers: body at `(x, y, alpha)` = (0.01, −0.02, 0.002) moving at
/// (0.1, 0.2, −0.05), vibrator at −100 rad/s; column 1 (lever −0.9 m) with its contacts
/// closed and restoring, compressing, open and restoring; the layers slipping forwards,
/// backwards, not at all and backwards.
fn state() -> State {
    let mut y = [0.0; N];
    y[..4].copy_from_slice(&[0.01, -0.02, 0.002, 1.0]);
    y[RATE..RATE + 4].copy_from_slice(&[0.1, 0.2, -0.05, -100.0]);
    for (c, (pos, rate)) in [(-0.0219, 0.3), (-0.0220, 0.1), (-0.0218, 0.1), (-0.0221, 0.4)].into_iter().enumerate() {
        y[y_elem(c, 0)] = pos;
        y[yd_elem(c, 0)] = rate;
    }
    for (i, rate) in [0.3, 0.25, 0.25, -0.1].into_iter().enumerate() {
        y[xd_layer(i)] = rate;
    }
    y
}

/// Eq. 12–16: the sieve under column 1 is at `y + p_1·alpha` = −0.02 − 0.9·0.002 = −0.0218 m
/// moving at `ẏ + p_1·alphȧ` = 0.2 + 0.9·0.05 = 0.245 m/s; each penetration is the lower
/// body's position less the upper's. The force `kc·d·(1 − (1 − R²)/2·(1 − sgn ḋ))`: `kc·d`
/// compressing, `R²·kc·d` = `kc·d/4` restoring, `(1 + R²)/2·kc·d` at `ḋ = 0`, none open.
#[test]
fn contact_force_is_the_impact_law_of_eq_12_to_16() {
    let m = machine();
    let motion = Motion::of(&m, coordinates(&state()));
    // d = −0.0218 + 0.0219, −0.0219 + 0.0220, −0.0220 + 0.0218, −0.0218 + 0.0221;
    // ḋ = 0.245 − 0.3, 0.3 − 0.1, 0.1 − 0.1, 0.1 − 0.4.
    let by_hand = [(1e-4, -0.055, 250.0), (1e-4, 0.2, 2000.0), (-2e-4, 0.0, 0.0), (3e-4, -0.3, 1500.0)];
    for (c, (d, dd, force)) in by_hand.into_iter().enumerate() {
        let Gap { d: pen, dd: rate } = motion.contact[contact(0, c)];
        // The positions are decimal inputs of magnitude 0.02: their rounding is that of 0.02.
        assert!((pen - d).abs() <= ULPS * f64::EPSILON * 0.02, "level {c}: d = {pen}, by hand {d}");
        assert!((rate - dd).abs() <= ULPS * f64::EPSILON * 0.4, "level {c}: ḋ = {rate}, by hand {dd}");
        // 1e7·1e-4/4 = 250; 2e7·1e-4 = 2000; open: 0; 2e7·3e-4/4 = 1500 N.
        assert_close(&format!("level {c}: F"), impact_force(pen, m.kc[c], m.p.r, sgn(rate)), force);
    }
    // sgn ḋ = 0 with the contact closed: (1 + 0.25)/2·1e7·1e-4 = 625 N.
    assert_close("F at a rate of zero", impact_force(1e-4, 1e7, 0.5, 0.0), 625.0);
    // Each mode's force: free none, compressing 1e7·2e-5 = 200 N, restoring 50 N, stuck the
    // constraint's; a held branch extends below d = 0 (1e7·(−2e-5) = −200 N).
    let modes = [(Contact::Free, Some(0.0)), (Contact::Compressing, Some(200.0)), (Contact::Restoring, Some(50.0))];
    for (mode, force) in modes {
        assert_close(&format!("{mode:?}"), mode.force(2e-5, 1e7, 0.5).unwrap(), force.unwrap());
    }
    assert_eq!(Contact::Stuck.force(2e-5, 1e7, 0.5), None);
    assert_close("compressing branch at d < 0", impact_branch(-2e-5, 1e7, 0.5, 1.0), -200.0);
    assert_eq!(impact_force(-2e-5, 1e7, 0.5, 1.0), 0.0, "an open gap carries nothing");
}

/// Eq. 17: layer 1 slips against the sieve point, which moves along at `ẋ − w·alphȧ` =
/// 0.1 + 0.15·0.05 = 0.1075 m/s; layer i+1 against layer i. `T = −mu·N·sgn v`: with
/// `mu` = 0.4 and `N` = 250 N, ∓100 N against the slip, none without slip.
#[test]
fn friction_is_coulombs_law_of_eq_17() {
    let m = machine();
    let motion = Motion::of(&m, coordinates(&state()));
    // v = 0.3 − 0.1075, 0.25 − 0.3, 0.25 − 0.25, −0.1 − 0.25.
    let by_hand = [(0.1925, -100.0), (-0.05, 100.0), (0.0, 0.0), (-0.35, 100.0)];
    for (i, (v, force)) in by_hand.into_iter().enumerate() {
        let slip = motion.friction[i];
        assert!((slip - v).abs() <= ULPS * f64::EPSILON * 0.3, "interface {i}: v = {slip}, by hand {v}");
        assert_eq!(friction_force(0.4, 250.0, sgn(slip)), force, "interface {i}");
    }
    // Each slipping mode holds its branch; a sticking interface's traction is the constraint's.
    assert_eq!(Friction::SlipPositive.branch().map(|b| friction_force(0.4, 250.0, b)), Some(-100.0));
    assert_eq!(Friction::SlipNegative.branch().map(|b| friction_force(0.4, 250.0, b)), Some(100.0));
    assert_eq!(Friction::Stick.branch(), None);
}

/// Eq. 7–11 with the second-order term, for the state above (`sin beta` = 0.6, `cos beta`
/// = 0.8): rope 1 at `u = x + alpha·h` = 0.0102, `v_1 = y + alpha·a` = −0.019; rope 2 at
/// `v_2 = y − alpha·a` = −0.021; rates `u̇` = 0.095, `v̇_1` = 0.175, `v̇_2` = 0.225.
#[test]
fn rope_elongation_carries_its_second_order_term() {
    let m = machine();
    let r = Motion::of(&m, coordinates(&state())).rope;
    // δ_1 = (0.0102·0.8 − 0.019·0.6)/1 = −0.00324; δ_2 = (0.00816 − 0.0126)/0.5 = −0.00888.
    assert_close("delta_1", r.delta[0], -0.00324);
    assert_close("delta_2", r.delta[1], -0.00888);
    // f_1 = 0.019·0.8 + 0.0102·0.6 + 1·0.00324²/2 = 0.02132 + 5.2488e-6;
    // f_2 = 0.021·0.8 + 0.00612 + 0.5·0.00888²/2 = 0.02292 + 1.97136e-5.
    assert_close("f_1", r.f[0], 0.0213252488);
    assert_close("f_2", r.f[1], 0.0229397136);
    // δ̇_1 = (0.095·0.8 + 0.175·0.6)/1 = 0.181, δ̇_2 = (0.076 + 0.135)/0.5 = 0.422;
    // ḟ_1 = −0.175·0.8 + 0.095·0.6 + 1·(−0.00324)·0.181 = −0.083 − 5.8644e-4;
    // ḟ_2 = −0.18 + 0.057 + 0.5·(−0.00888)·0.422 = −0.123 − 1.87368e-3.
    assert_close("fd_1", r.fd[0], -0.08358644);
    assert_close("fd_2", r.fd[1], -0.12487368);
    // The elongation's acceleration beyond −n·q̈: l·δ̇² = 0.032761 and 0.5·0.178084.
    assert_close("curvature_1", r.curvature[0], 0.032761);
    assert_close("curvature_2", r.curvature[1], 0.089042);
}

/// Eq. 9: `S_ix = −S_i·(sin beta + δ_i·cos beta)`, `S_iy = S_i·(cos beta − δ_i·sin beta)`, on
/// `alpha` with the levers `h` and `±a`; per unit tension at δ_1 = −0.00324: (−0.597408,
/// 0.801944, 0.1·(−0.597408) + 0.5·0.801944); at δ_2 = −0.00888: (−0.592896, 0.805328,
/// −0.0592896 − 0.5·0.805328). With the second-order term these are exactly `−∂f_i/∂q`
/// (docs/model.md, "The second-order elongation term"): `f` is quadratic in `q`, so central
/// differences give its gradient to rounding, `2ε·|f|/step` ≈ 1e-13 for `|f|` < 0.03 m and a
/// step of 1e-4, checked within 1e-12. Without the term the gradient would be off by `δ_i`,
/// 3e-3 here.
#[test]
fn rope_forces_are_the_gradient_of_the_elongation() {
    let m = machine();
    let y = state();
    let delta = Motion::of(&m, coordinates(&y)).rope.delta;
    let by_hand = [[-0.597408, 0.801944, 0.3412312], [-0.592896, 0.805328, -0.4619536]];
    let q = [y[X], y[Y], y[ALPHA]];
    let step = 1e-4;
    for (i, n_hand) in by_hand.iter().enumerate() {
        let n = ropes::direction(&m, i, delta[i]);
        for k in 0..3 {
            assert_close(&format!("n_{} component {k}", i + 1), n[k], n_hand[k]);
            let shifted = |s: f64| {
                let mut p = q;
                p[k] += s;
                ropes::kinematics(&m, p, [0.0; 3]).f[i]
            };
            let gradient = (shifted(step) - shifted(-step)) / (2.0 * step);
            assert!((n[k] + gradient).abs() < 1e-12, "rope {}: n_{k} = {}, −∂f/∂q = {}", i + 1, n[k], -gradient);
        }
        assert_eq!(n[3], 0.0, "the ropes do not act on the vibrator");
    }
    // Two tensions give the sum of their components: 1000·n_1 + 2000·n_2.
    let force = ropes::generalized_force(&m, [1000.0, 2000.0], delta);
    for k in 0..3 {
        assert_close(&format!("Q_{k}"), force[k], 1000.0 * by_hand[0][k] + 2000.0 * by_hand[1][k]);
    }
}

/// Eq. 6: `S = max(k·(1 − psi/4·(1 − sgn ḟ))·(s0 + f), 0)`; with `k` = 1e5 N/m, `s0` = 0.02 m,
/// `psi` = 0.1 and `f` = 0.0213252488 m: 1e5·0.0413252488 = 4132.52488 N loading, 0.95 of it
/// unloading, 0.975 of it at `ḟ = 0`; a slack rope carries nothing.
#[test]
fn rope_tension_is_the_hysteresis_of_eq_6() {
    let (k, s0, psi, f) = (1e5, 0.02, 0.1, 0.0213252488);
    assert_close("loading", rope_tension(f, s0, k, psi, 1.0), 4132.52488);
    assert_close("unloading", rope_tension(f, s0, k, psi, -1.0), 3925.898636);
    assert_close("at a rate of zero", rope_tension(f, s0, k, psi, 0.0), 4029.211758);
    assert_eq!(rope_tension(-0.03, s0, k, psi, 1.0), 0.0, "slack: 1e5·(0.02 − 0.03) < 0");
    assert_close("loading mode", Rope::Loading.tension(f, s0, k, psi).unwrap(), 4132.52488);
    assert_close("unloading mode", Rope::Unloading.tension(f, s0, k, psi).unwrap(), 3925.898636);
    assert_eq!(Rope::Held.tension(f, s0, k, psi), None, "a held rope's tension is the constraint's");
}

/// Eq. 2g: `M_o = (c·phi̇² + M_r)·sgn(phi̇ − alphȧ)`; at phi̇ = −100 rad/s and alphȧ =
/// −0.05 rad/s the relative speed is −99.95 rad/s and `M_o` = −(2.3e-4·1e4 + 0.2) = −2.5 N·m.
#[test]
fn bearing_moment_is_eq_2g() {
    let m = machine();
    let rel = Motion::of(&m, coordinates(&state())).bearing.rel;
    assert_close("phid − alphad", rel, -99.95);
    assert_close("M_o", bearing_moment(m.p.c, m.p.m_r, -100.0, sgn(rel)), -2.5);
    assert_close("M_o turning forwards", bearing_moment(m.p.c, m.p.m_r, 50.0, 1.0), 2.3e-4 * 2500.0 + 0.2);
    assert_eq!(bearing_moment(m.p.c, m.p.m_r, 50.0, 0.0), 0.0, "at rest, sgn(0) = 0");
}

/// The table of docs/model.md, "Switching functions": each mode's functions (positive while it
/// holds) at hand values, and the mode that follows when one reaches zero. Hystereses as
/// given: `eps_v` = 1e-3, `eps_F` = 0.5 N, `eps_S` = 2 N, `eps_gap` = 1e-13 m.
#[test]
fn switching_functions_and_transitions_follow_the_table() {
    let (ev, ef, es, gap) = (1e-3, 0.5, 2.0, screen_model::laws::contact::EPS_GAP);
    assert_eq!(gap, 1e-13);
    let never = f64::MAX;
    // Contacts, at d = 2e-5 m.
    let d = 2e-5;
    assert_eq!(Contact::Free.switching_by_motion(d, 0.1, false, ev), Some((gap - d, never)));
    assert_eq!(Contact::Free.next(true, false), Contact::Compressing);
    assert_eq!(Contact::Compressing.switching_by_motion(d, -0.1, false, ev), Some((-0.1 + ev, never)));
    assert_eq!(Contact::Compressing.next(true, false), Contact::Stuck);
    assert_eq!(Contact::Compressing.switching_by_motion(-d, -0.1, true, ev), Some((-d + gap, never)));
    assert_eq!(Contact::Compressing.next(true, true), Contact::Free);
    assert_eq!(Contact::Restoring.switching_by_motion(-d, 0.1, false, ev), Some((ev - 0.1, -d + gap)));
    assert_eq!(Contact::Restoring.next(true, false), Contact::Stuck);
    assert_eq!(Contact::Restoring.next(true, true), Contact::Compressing);
    assert_eq!(Contact::Restoring.next(false, false), Contact::Free);
    assert_eq!(Contact::Stuck.switching_by_motion(d, 0.0, false, ev), None);
    // Stuck between R²·kc·d = 50 N and kc·d = 200 N (R = 0.5): at 120 N, 120 − 50 + 0.5 and
    // 200 − 120 + 0.5; past the upper bound it compresses, below the lower it restores.
    assert_eq!(Contact::switching_by_force(120.0, 200.0, 0.5, ef), (70.5, 80.5));
    assert_eq!(Contact::switching_by_force(201.0, 200.0, 0.5, ef).1, -0.5);
    assert_eq!(Contact::Stuck.next(false, false), Contact::Compressing);
    assert_eq!(Contact::switching_by_force(49.0, 200.0, 0.5, ef).0, -0.5);
    assert_eq!(Contact::Stuck.next(true, false), Contact::Restoring);

    // Friction: stick within mu·N = 0.4·250 = 100 N; at T = 30 N, 100 − 30 + 0.5 and
    // 100 + 30 + 0.5. Pulled forwards past the cone the upper body slips backwards.
    assert_eq!(Friction::switching_by_force(30.0, 250.0, 0.4, ef), (70.5, 130.5));
    assert_eq!(Friction::switching_by_force(101.0, 250.0, 0.4, ef).0, -0.5);
    assert_eq!(Friction::Stick.next(true), Friction::SlipNegative);
    assert_eq!(Friction::switching_by_force(-101.0, 250.0, 0.4, ef).1, -0.5);
    assert_eq!(Friction::Stick.next(false), Friction::SlipPositive);
    assert_eq!(Friction::SlipPositive.switching_by_motion(-0.01, ev), Some((-0.01 + ev, never)));
    assert_eq!(Friction::SlipNegative.switching_by_motion(0.01, ev), Some((ev - 0.01, never)));
    assert_eq!(Friction::SlipPositive.next(true), Friction::Stick);
    assert_eq!(Friction::SlipNegative.next(true), Friction::Stick);

    // Ropes: the branches end where the elongation rate turns.
    assert_eq!(Rope::Loading.switching_by_motion(-0.01, ev), Some((-0.01 + ev, never)));
    assert_eq!(Rope::Unloading.switching_by_motion(0.01, ev), Some((ev - 0.01, never)));
    for branch in [Rope::Loading, Rope::Unloading] {
        assert_eq!(branch.next(true, true), Rope::Held, "{branch:?} with hysteresis holds");
    }
    assert_eq!(Rope::Loading.next(true, false), Rope::Unloading, "psi = 0 or slack");
    assert_eq!(Rope::Unloading.next(true, false), Rope::Loading, "psi = 0 or slack");
    // Held between 0.95·4000 = 3800 N and 4000 N (psi = 0.1): at 3900 N, 3900 − 3800 + 2 and
    // 4000 − 3900 + 2; below it unloads, above it loads.
    assert_eq!(Rope::switching_by_force(3900.0, 4000.0, 0.1, es), (102.0, 102.0));
    assert_eq!(Rope::switching_by_force(3797.0, 4000.0, 0.1, es).0, -1.0);
    assert_eq!(Rope::Held.next(true, true), Rope::Unloading);
    assert_eq!(Rope::switching_by_force(4003.0, 4000.0, 0.1, es).1, -1.0);
    assert_eq!(Rope::Held.next(false, true), Rope::Loading);
    // Taut while s0 + f + eps_gap > 0, slack while eps_gap − (s0 + f) > 0.
    assert_eq!(rope::switching_taut(true, -0.001, gap), -0.001 + gap);
    assert_eq!(rope::switching_taut(false, 0.001, gap), gap - 0.001);

    // Bearing: ±1 while ±(phi̇ − alphȧ) + eps_v > 0, then held (M_r > 0) or at rest (M_r = 0);
    // at rest while eps_v ∓ (phi̇ − alphȧ) > 0, then the sign of the relative speed; held while
    // its moment stays within ±(c·phid² + M_r) + eps_M, then it turns the way the moment pushes.
    assert_eq!(Bearing::Positive.switching_by_motion(-0.01, ev), Some((-0.01 + ev, f64::MAX)));
    assert_eq!(Bearing::Negative.switching_by_motion(0.01, ev), Some((-0.01 + ev, f64::MAX)));
    assert_eq!(Bearing::Positive.next(true, true), Bearing::Held);
    assert_eq!(Bearing::Negative.next(true, false), Bearing::Rest);
    assert_eq!(Bearing::Rest.switching_by_motion(-0.01, ev), Some((ev + 0.01, ev - 0.01)));
    assert_eq!(Bearing::Rest.next(false, true), Bearing::Negative);
    assert_eq!(Bearing::Rest.next(true, true), Bearing::Positive);
    assert_eq!(Bearing::Held.switching_by_motion(0.0, ev), None);
    // Held with a resistance of 0.2 N·m: at 0.15 N·m, 0.2 − 0.15 + 1e-3 and 0.2 + 0.15 + 1e-3.
    let (up, down) = Bearing::switching_by_force(0.15, 0.2, 1e-3);
    assert_close("held, forwards", up, 0.051);
    assert_close("held, backwards", down, 0.351);
    assert!(Bearing::switching_by_force(0.202, 0.2, 1e-3).0 < 0.0);
    assert_eq!(Bearing::Held.next(true, true), Bearing::Positive);
    assert!(Bearing::switching_by_force(-0.202, 0.2, 1e-3).1 < 0.0);
    assert_eq!(Bearing::Held.next(false, true), Bearing::Negative);
}

/// The modes a state's rates imply (docs/model.md, "Consistency rounds": a state set from
/// outside): a rate beyond `eps_v` sets the branch, a rate within it keeps the mode; an open
/// contact is free, and a free contact that closes while not separating compresses.
#[test]
fn modes_from_rates_follow_the_rates() {
    let ev = 1e-3;
    assert_eq!(Contact::Stuck.from_rates(-1e-6, 0.5, ev), Contact::Free);
    assert_eq!(Contact::Stuck.from_rates(1e-6, 0.5, ev), Contact::Compressing);
    assert_eq!(Contact::Stuck.from_rates(1e-6, -0.5, ev), Contact::Restoring);
    assert_eq!(Contact::Stuck.from_rates(1e-6, 1e-4, ev), Contact::Stuck);
    assert_eq!(Contact::Free.from_rates(1e-6, 0.0, ev), Contact::Compressing);
    assert_eq!(Friction::Stick.from_rates(0.5, ev), Friction::SlipPositive);
    assert_eq!(Friction::Stick.from_rates(-0.5, ev), Friction::SlipNegative);
    assert_eq!(Friction::Stick.from_rates(1e-4, ev), Friction::Stick);
    assert_eq!(Rope::Held.from_rates(0.5, ev), Rope::Loading);
    assert_eq!(Rope::Held.from_rates(-0.5, ev), Rope::Unloading);
    assert_eq!(Rope::Held.from_rates(-1e-4, ev), Rope::Held);
    assert_eq!(Bearing::Rest.from_rates(-0.5, ev), Bearing::Negative);
    assert_eq!(Bearing::Positive.from_rates(1e-4, ev), Bearing::Positive);
    assert_eq!(Bearing::Held.from_rates(1e-4, ev), Bearing::Held);
}
