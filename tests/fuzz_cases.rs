//! The fuzz harness of `fuzz/` on seeded pseudo-random inputs, without libFuzzer: arbitrary FMI
//! call sequences on one instance, and arbitrary bytes for fmi2DeSerializeFMUstate, each call
//! checked against the FMI 2.0 state machine (see `fuzz/harness`). `FUZZ_CASES` sets the number
//! of cases of each test (default 1000) and `FUZZ_SEED` the first seed; a failure prints the
//! case's bytes, which `cargo fuzz run <target> <file>` replays.

#[path = "../fuzz/harness/mod.rs"]
mod harness;

use harness::fmu::{variables, DISCARD, ERROR, OK};
use harness::input::SplitMix64;
use harness::oracle::{Function, State, Tally};

fn setting(name: &str, default: u64) -> u64 {
    std::env::var(name).ok().and_then(|v| v.parse().ok()).unwrap_or(default)
}

/// Runs `cases` byte strings from consecutive seeds through `run`; returns the calls made.
fn fuzz(run: impl Fn(&[u8]) -> Result<Tally, String>, length: usize) -> Tally {
    let (cases, first) = (setting("FUZZ_CASES", 1000), setting("FUZZ_SEED", 1));
    let mut tally = Tally::default();
    let mut failures = Vec::new();
    for seed in first..first + cases {
        let mut rng = SplitMix64(seed);
        let n = length / 2 + (rng.next() as usize) % length;
        let bytes = rng.bytes(n);
        match run(&bytes) {
            Ok(t) => tally.add(&t),
            Err(e) => {
                let hex: String = bytes.iter().map(|b| format!("{b:02x}")).collect();
                failures.push(format!("seed {seed}: {e}\n  bytes: {hex}"));
            }
        }
    }
    assert!(failures.is_empty(), "{} of {cases} cases failed:\n{}", failures.len(), failures.join("\n"));
    tally
}

#[test]
fn arbitrary_call_sequences_get_the_standards_statuses() {
    let vars = variables();
    let tally = fuzz(|b| harness::sequence::run(b, &vars), 240);
    println!("{} calls: {:?} by status (OK, Warning, Discard, Error, Fatal)", tally.total(), tally.statuses);
    println!("steps: {} ok, {} failed", tally.outcome("fmi2DoStep", OK), tally.outcome("fmi2DoStep", ERROR));
    // Every function of an instance but fmi2FreeInstance, in every state short of fatal.
    let functions = Function::ALL.into_iter().filter(|f| *f != Function::FreeInstance).map(Function::name);
    let states = State::ALL.into_iter().filter(|s| *s != State::Fatal);
    let missing: Vec<String> = functions
        .flat_map(|f| states.clone().map(move |s| (f, s)))
        .filter(|key| !tally.calls.contains_key(key))
        .map(|(f, s)| format!("{f} in {}", s.name()))
        .collect();
    assert!(missing.is_empty(), "the cases never called {missing:?}");
    for (function, status) in
        [("fmi2DoStep", OK), ("fmi2DoStep", ERROR), ("fmi2SetFMUstate", OK), ("fmi2GetStatus", DISCARD)]
    {
        assert!(tally.outcome(function, status) > 0, "no call of {function} returned {status}");
    }
}

#[test]
fn arbitrary_state_bytes_are_rejected_or_restore_cleanly() {
    let tally = fuzz(harness::state_bytes::run, 600);
    for (function, status) in [
        ("fmi2DeSerializeFMUstate", OK),
        ("fmi2DeSerializeFMUstate", ERROR),
        ("fmi2SetFMUstate", OK),
        ("fmi2SetFMUstate", ERROR),
        ("fmi2DoStep", OK),
    ] {
        assert!(tally.outcome(function, status) > 0, "no call of {function} returned {status}");
    }
    println!("{} calls: {:?} by status (OK, Warning, Discard, Error, Fatal)", tally.total(), tally.statuses);
    println!("{:?}", tally.outcomes);
}
