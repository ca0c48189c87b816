//! Instances share nothing: interleaved or in parallel threads, each gives the results it gives
//! alone.

mod common;

use common::*;

const H: f64 = 1e-3;
const STEPS: usize = 150;

fn alone(fmu: &Fmu, s: &Subject, input: f64) -> Vec<Vec<u64>> {
    let i = fmu.initialized("alone");
    assert_eq!(i.set_real(&[fmu.vr(s.input)], &[input]), OK);
    bits(&i.run(0.0, H, STEPS, &fmu.outputs()))
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter().map(|r| r.iter().map(|x| x.to_bits()).collect()).collect()
}

#[test]
fn interleaved_instances_match_one_alone() {
    for_each_fmu(|fmu, s| {
        let outputs = fmu.outputs();
        let reference = alone(fmu, s, s.input_value(0));
        let (a, b) = (fmu.initialized("a"), fmu.initialized("b"));
        assert_eq!(a.set_real(&[fmu.vr(s.input)], &[s.input_value(0)]), OK);
        assert_eq!(b.set_real(&[fmu.vr(s.input)], &[s.input_value(3)]), OK);
        let mut rows = Vec::new();
        for n in 0..STEPS {
            let t = n as f64 * H;
            assert_eq!(b.do_step(t, H), OK);
            assert_eq!(a.do_step(t, H), OK);
            rows.push(a.reals(&outputs));
            b.reals(&outputs);
        }
        assert_eq!(bits(&rows), reference);
    });
}

#[test]
fn eight_threads_match_eight_sequential_runs() {
    for_each_fmu(|fmu, s| {
        let inputs: Vec<f64> = (0..8).map(|k| s.input_value(k)).collect();
        let sequential: Vec<_> = inputs.iter().map(|&u| alone(fmu, s, u)).collect();
        let parallel: Vec<_> = std::thread::scope(|scope| {
            let handles: Vec<_> = inputs.iter().map(|&u| scope.spawn(move || alone(fmu, s, u))).collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        assert_eq!(parallel, sequential);
        assert_ne!(sequential[0], sequential[1], "different inputs, different motions");
    });
}
