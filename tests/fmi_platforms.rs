//! The win64 binaries beside linux64: the DLL of each FMU, run under Wine (the example
//! `fmu_trajectory`, cross-compiled by `scripts/wine-tests`), gives the outputs of the linux64
//! library within 1e-9 of each output's largest magnitude over the run (1 s). The platforms'
//! C libraries round sin, cos and pow differently in the last bit; the screen's feed impacts
//! amplify that tenfold every half second (1e-10 after 1 s, 3e-8 after 2 s), the run is short
//! enough to show the binaries compute the same.

mod common;

use common::for_each_fmu;
use std::path::PathBuf;
use std::process::Command;

const RELATIVE: f64 = 1e-9;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `Fmu::trajectory` of `model` through its DLL under Wine.
fn under_wine(model: &str) -> Vec<Vec<f64>> {
    let exe = root().join("target/x86_64-pc-windows-gnu/debug/examples/fmu_trajectory.exe");
    assert!(exe.exists(), "{} is missing: run scripts/wine-tests first", exe.display());
    let wine =
        ["wine64", "/usr/lib/wine/wine64"].into_iter().find(|w| Command::new(w).arg("--version").output().is_ok());
    let wine = wine.expect("Wine is not installed (scripts/setup --test)");
    let out = Command::new(wine)
        .arg(&exe)
        .arg(model)
        .env("WINEPREFIX", root().join("target/wine"))
        .env("WINEDEBUG", "-all")
        .output()
        .expect("Wine runs");
    assert!(out.status.success(), "{model} under Wine: {}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    text.lines().map(|l| l.split(' ').map(|x| x.parse().expect("a number")).collect()).collect()
}

#[test]
fn the_win64_binary_gives_the_results_of_linux64() {
    for_each_fmu(|fmu, subject| {
        let (linux, windows) = (fmu.trajectory(subject), under_wine(subject.model));
        assert_eq!(linux.len(), windows.len());
        let outputs = linux[0].len();
        let mut worst = 0.0f64;
        for j in 0..outputs {
            let scale = linux.iter().fold(0.0f64, |m, row| m.max(row[j].abs()));
            for (a, b) in linux.iter().zip(&windows) {
                assert_eq!(b.len(), outputs);
                let deviation = (a[j] - b[j]).abs() / scale.max(f64::MIN_POSITIVE);
                assert!(deviation <= RELATIVE, "output {j}: {} (linux64) against {} (win64)", a[j], b[j]);
                worst = worst.max(deviation);
            }
        }
        eprintln!("{}: largest deviation of win64 from linux64 {worst:.1e} of the output's range", subject.model);
    });
}
