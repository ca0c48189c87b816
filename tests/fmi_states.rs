//! FMU states: get/set and serialize/deserialize continue bit-identically; bad handles and bad
//! bytes are rejected.

mod common;

use common::*;

const H: f64 = 1e-3;
const STEPS: usize = 100;

/// An initialized instance driven by a constant input, after `STEPS` steps.
fn driven<'a>(fmu: &'a Fmu, s: &Subject) -> Instance<'a> {
    let i = fmu.initialized("driven");
    assert_eq!(i.set_real(&[fmu.vr(s.input)], &[s.input_value(0)]), OK);
    i.run(0.0, H, STEPS, &[]);
    i
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter().map(|r| r.iter().map(|x| x.to_bits()).collect()).collect()
}

#[test]
fn get_and_set_continue_bit_identically() {
    for_each_fmu(|fmu, s| {
        let outputs = fmu.outputs();
        let i = driven(fmu, s);
        let (status, state) = i.get_state();
        assert_eq!(status, OK);
        let t0 = STEPS as f64 * H;
        let first = i.run(t0, H, STEPS, &outputs);
        assert_ne!(first[0], first[STEPS - 1], "the machine moves");
        assert_eq!(i.set_state(state), OK, "{:?}", i.errors());
        let mut time = 0.0;
        // SAFETY: an output argument.
        assert_eq!(unsafe { (fmu.api.fmi2GetRealStatus)(i.c, LAST_SUCCESSFUL_TIME, &mut time) }, OK);
        assert_eq!(time, t0, "the clock is part of the state");
        let again = i.run(t0, H, STEPS, &outputs);
        assert_eq!(bits(&first), bits(&again));

        // The serialized bytes carry everything: a fresh instance continues identically.
        let (status, bytes) = i.serialize(state);
        assert_eq!(status, OK);
        let other = fmu.instantiate("restored");
        let (status, copy) = other.deserialize(&bytes);
        assert_eq!(status, OK, "{:?}", other.errors());
        assert_eq!(other.set_state(copy), OK, "{:?}", other.errors());
        let restored = other.run(t0, H, STEPS, &outputs);
        assert_eq!(bits(&first), bits(&restored));
    });
}

#[test]
fn a_state_from_before_initialization_restores_that_phase() {
    for_each_fmu(|fmu, s| {
        let i = fmu.instantiate("early");
        assert_eq!(i.set_real(&[fmu.vr(s.fixed.0)], &[s.fixed.1]), OK);
        let (_, early) = i.get_state();
        assert_eq!(i.setup_experiment(0.0, None), OK);
        assert_eq!(i.enter_initialization_mode(), OK);
        assert_eq!(i.exit_initialization_mode(), OK);
        assert_eq!(i.set_state(early), OK);
        assert_eq!(i.do_step(0.0, H), ERROR, "back in the instantiated state");
        let i = fmu.instantiate("early again");
        assert_eq!(i.set_state(early), ERROR, "a state belongs to the instance that made it");
    });
}

/// FNV-1a 128, the checksum of the FMU state format, to forge well-formed but wrong bytes.
fn fnv1a_128(bytes: &[u8]) -> u128 {
    bytes.iter().fold(0x6c62272e07bb014262b821756295c58d, |h, &b| {
        (h ^ u128::from(b)).wrapping_mul(0x0000000001000000000000000000013b)
    })
}

fn resealed(mut bytes: Vec<u8>, change: impl FnOnce(&mut [u8])) -> Vec<u8> {
    bytes.truncate(bytes.len() - 16);
    change(&mut bytes);
    let checksum = fnv1a_128(&bytes);
    bytes.extend_from_slice(&checksum.to_le_bytes());
    bytes
}

#[test]
fn bad_bytes_and_bad_handles_are_rejected() {
    for_each_fmu(|fmu, s| {
        let i = driven(fmu, s);
        let (_, state) = i.get_state();
        let (_, bytes) = i.serialize(state);
        let mut flipped = bytes.clone();
        flipped[bytes.len() / 2] ^= 0x10;
        let cases = [
            (bytes[..bytes.len() - 1].to_vec(), "checksum"),
            (bytes[..10].to_vec(), "truncated"),
            (Vec::new(), "truncated"),
            (flipped, "checksum"),
            // A state of 0.3.x (format version 2, the parameters written twice).
            (
                resealed(bytes.clone(), |b| b[8..12].copy_from_slice(&2u32.to_le_bytes())),
                "format version 2; this build reads format version 5",
            ),
            (resealed(bytes.clone(), |b| b[17] ^= 1), "belongs to another version of"),
        ];
        for (bad, expected) in cases {
            let other = fmu.instantiate("bad bytes");
            let (status, _) = other.deserialize(&bad);
            assert_eq!(status, ERROR, "{expected}");
            assert!(other.errors().iter().any(|e| e.contains(expected)), "{expected:?} in {:?}", other.errors());
        }
        let (_, mut a) = i.get_state();
        let (_, b) = i.get_state();
        assert_eq!(i.free_state(&mut a), OK);
        assert!(a.is_null(), "a freed handle is cleared");
        assert_eq!(i.free_state(&mut a), OK, "freeing NULL is ignored");
        let mut stale = b;
        assert_eq!(i.free_state(&mut stale), OK);
        assert_eq!(i.set_state(b), ERROR, "a freed state is rejected, not followed");
        assert!(i.errors().iter().any(|e| e.contains("was not created by this instance or was freed")));
    });
}
