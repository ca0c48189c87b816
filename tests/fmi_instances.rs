//! Instances share nothing: interleaved or in parallel threads, each gives the results it gives
//! alone.

mod common;

use common::*;

const H: f64 = 1e-3;
const STEPS: usize = 150;

fn alone(fmu: &Fmu, moment: f64) -> Vec<Vec<u64>> {
    let i = fmu.initialized("alone");
    assert_eq!(i.set_real(&[fmu.vr("M")], &[moment]), OK);
    bits(&i.run(0.0, H, STEPS, &fmu.outputs()))
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter().map(|r| r.iter().map(|x| x.to_bits()).collect()).collect()
}

#[test]
fn interleaved_instances_match_one_alone() {
    let fmu = Fmu::load("SuspendedScreen");
    let outputs = fmu.outputs();
    let reference = alone(&fmu, -20.0);
    let (a, b) = (fmu.initialized("a"), fmu.initialized("b"));
    assert_eq!(a.set_real(&[fmu.vr("M")], &[-20.0]), OK);
    assert_eq!(b.set_real(&[fmu.vr("M")], &[-35.0]), OK);
    let mut rows = Vec::new();
    for n in 0..STEPS {
        let t = n as f64 * H;
        assert_eq!(b.do_step(t, H), OK);
        assert_eq!(a.do_step(t, H), OK);
        rows.push(a.reals(&outputs));
        b.reals(&outputs);
    }
    assert_eq!(bits(&rows), reference);
}

#[test]
fn eight_threads_match_eight_sequential_runs() {
    let fmu = Fmu::load("SuspendedScreen");
    let moments: Vec<f64> = (0..8).map(|k| -10.0 - 5.0 * k as f64).collect();
    let sequential: Vec<_> = moments.iter().map(|&m| alone(&fmu, m)).collect();
    let fmu = &fmu;
    let parallel: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = moments.iter().map(|&m| s.spawn(move || alone(fmu, m))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(parallel, sequential);
    assert_ne!(sequential[0], sequential[1], "different moments, different motions");
}
