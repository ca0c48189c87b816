//! The event log of `screen-run events` looks at the integration without changing it: the
//! steady run with its log takes the events of the steady run without one, and each of them
//! switches some law.

use drives::Kloss;
use screen_model::{Params, Settings};
use screen_studies::events::{event_gaps, GAP_BOUNDS};
use screen_studies::scenarios::steady;

#[test]
fn the_log_counts_the_runs_own_events() {
    let kloss = Kloss::default();
    let drive = |omega: f64| kloss.moment(omega);
    let (p, s) = (Params { feed_ratio: 0.4, ..Params::throw_3_2() }, Settings::default());
    // 1 s of start-up, then the 2-s window: the feed is flying by then.
    let gaps = event_gaps(p, s, &drive, 3.0).unwrap();
    let run = steady(p, s, &drive, 3.0).unwrap();
    assert!(gaps.events > 100, "{} events", gaps.events);
    assert_eq!(gaps.events as f64, run.events_per_second * gaps.window);
    assert!(gaps.within.windows(2).all(|w| w[0] <= w[1]), "{:?} within {GAP_BOUNDS:?}", gaps.within);
    assert!(gaps.within[GAP_BOUNDS.len() - 1] < gaps.events);
    let switched: usize = gaps.by_law.iter().map(|(_, n)| n).sum();
    assert!(switched >= gaps.events, "every event switches a law: {:?}", gaps.by_law);
    assert!(gaps.continuous <= gaps.events);
}
