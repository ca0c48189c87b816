//! The first half-turn: the smallest constant moment that lifts the hanging unbalance over
//! the top from rest.

use screen_model::{Params, Settings};
use screen_studies::scenarios::minimal_half_turn_moment;

/// On a rigid base without resistance, the moment must exceed `0.7246·m_n·g·e` (the tangency
/// `theta·sin(theta) = 1 − cos(theta)`); the suspended body moves a little, so the minimum lies
/// within 1 % above it, and the feed on the sieve does not change it (within 0.5 %).
#[test]
fn minimal_moment_is_the_rigid_base_tangency_and_independent_of_the_feed() {
    for base in [Params::throw_3_2(), Params::throw_5_4()] {
        let tangency = 0.7246 * base.m_n * base.g * base.e;
        let minimum = |feed: f64| {
            let p = Params { feed_ratio: feed, ..base };
            minimal_half_turn_moment(p, Settings::default(), -1.0, 0.01).unwrap()
        };
        let (light, heavy) = (minimum(0.001), minimum(0.4));
        println!("m_n {}: {light} and {heavy} N·m, tangency {tangency}", base.m_n);
        for m in [light, heavy] {
            assert!(m >= tangency && m <= 1.01 * tangency, "m_n {}: {m} N·m vs tangency {tangency}", base.m_n);
        }
        assert!((light - heavy).abs() <= 0.005 * light, "m_n {}: {light} vs {heavy}", base.m_n);
    }
}
