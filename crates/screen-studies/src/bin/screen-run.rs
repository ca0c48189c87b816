//! Runs the scenarios of docs/model.md natively, with the Kloss drive inside the integrator, and
//! prints what docs/model.md measures.
//!
//! ```text
//! screen-run steady    [--unbalance 11|20] [--feed F] [method]
//! screen-run paper     [method]           the ten steady cases beside the paper's numbers
//! screen-run transient [--unbalance 11|20] [--feed F] [--t-off S] [--drive dq] [method]
//! screen-run half-turn [--unbalance 11|20] [--feed F] [--resistance]
//! screen-run work-precision [--unbalance 11|20]   error against a converged run, and cost
//! method: [--method events|rk4] [--tolerance T] [--max-step S] [--step S]
//! ```

use std::process::ExitCode;
use std::time::Instant;

use drives::{InductionMotor, Kloss, Machine, Mains, Program};
use screen_model::{state, Method, Params, Settings, Simulator};
use screen_studies::coupled::CoupledRun;
use screen_studies::scenarios::{minimal_half_turn_moment, steady, transient, transient_of};

/// The paper's steady results: unbalance, feed ratio, A_x, A_y, transport velocity.
const PAPER: [(f64, f64, f64, f64, Option<f64>); 10] = [
    (11.0, 0.001, 0.0027, 0.0028, None),
    (11.0, 0.1, 0.0027, 0.0027, Some(0.025)),
    (11.0, 0.2, 0.0026, 0.0026, Some(0.28)),
    (11.0, 0.3, 0.0025, 0.0027, Some(0.30)),
    (11.0, 0.4, 0.0025, 0.0025, Some(0.31)),
    (20.0, 0.001, 0.0048, 0.0049, None),
    (20.0, 0.1, 0.0048, 0.0049, Some(0.42)),
    (20.0, 0.2, 0.0047, 0.0047, Some(0.45)),
    (20.0, 0.3, 0.0046, 0.0047, Some(0.31)),
    (20.0, 0.4, 0.0046, 0.0045, Some(0.22)),
];

struct Options {
    params: Params,
    settings: Settings,
    t_off: f64,
    resistance: bool,
}

fn value(args: &[String], name: &str) -> Result<Option<f64>, String> {
    match args.iter().position(|a| a == name) {
        None => Ok(None),
        Some(i) => {
            let v = args.get(i + 1).ok_or(format!("{name} needs a value"))?;
            v.parse().map(Some).map_err(|_| format!("{name}: not a number: {v}"))
        }
    }
}

fn options(args: &[String]) -> Result<Options, String> {
    let mut params = match value(args, "--unbalance")? {
        Some(m) if m > 15.0 => Params::throw_5_4(),
        _ => Params::throw_3_2(),
    };
    if let Some(f) = value(args, "--feed")? {
        params.feed_ratio = f;
    }
    let mut settings = Settings::default();
    if let Some(i) = args.iter().position(|a| a == "--method") {
        settings.method = match args.get(i + 1).map(String::as_str) {
            Some("rk4") => Method::Rk4,
            Some("events") => Method::Events,
            other => return Err(format!("--method: events or rk4, not {other:?}")),
        };
    }
    if let Some(t) = value(args, "--tolerance")? {
        settings.tolerance = t;
    }
    if let Some(h) = value(args, "--max-step")? {
        settings.max_step = h;
    }
    if let Some(h) = value(args, "--step")? {
        settings.rk4_step = h;
    }
    let t_off = value(args, "--t-off")?.unwrap_or(15.0);
    Ok(Options { params, settings, t_off, resistance: args.iter().any(|a| a == "--resistance") })
}

fn run(args: &[String]) -> Result<(), Box<dyn std::error::Error>> {
    let command = args.first().map(String::as_str).unwrap_or("");
    let o = options(args)?;
    let kloss = Kloss::default();
    let drive = |omega: f64| kloss.moment(omega);
    let clock = Instant::now();
    match command {
        "steady" => {
            let s = steady(o.params, o.settings, &drive, 12.0)?;
            println!("m_n = {} kg, feed = {}", o.params.m_n, o.params.feed_ratio);
            println!(
                "A_x = {:.6} m  A_y = {:.6} m  omega = {:.3} rad/s  k_p = {:.3}  v_transport = {:.4} m/s",
                s.a_x, s.a_y, s.omega, s.k_p, s.v_transport
            );
            println!(
                "per simulated second: {:.0} right-hand sides ({:.0} locating events), {:.0} probes, {:.0} events, \
                 {:.0} steps, {:.0} rejected",
                s.rhs_per_second,
                s.locating_per_second,
                s.probes_per_second,
                s.events_per_second,
                s.steps_per_second,
                s.rejected_per_second
            );
            println!("wall {:.2} s for 12 s simulated", clock.elapsed().as_secs_f64());
        }
        "paper" => {
            println!("| m_n | feed | A_x model | A_x paper | A_y model | A_y paper | omega | k_p | v model | v paper | rhs/s |");
            println!("|---|---|---|---|---|---|---|---|---|---|---|");
            for (m_n, feed, ax, ay, v) in PAPER {
                let mut p = if m_n > 15.0 { Params::throw_5_4() } else { Params::throw_3_2() };
                p.feed_ratio = feed;
                let s = steady(p, o.settings, &drive, 12.0)?;
                let paper_v = v.map_or("–".to_string(), |v| format!("{v:.3}"));
                println!(
                    "| {m_n} | {feed} | {:.5} | {ax} | {:.5} | {ay} | {:.2} | {:.2} | {:.3} | {paper_v} | {:.0} |",
                    s.a_x, s.a_y, s.omega, s.k_p, s.v_transport, s.rhs_per_second
                );
            }
            println!("wall {:.1} s", clock.elapsed().as_secs_f64());
        }
        "transient" => {
            let t = if args.iter().any(|a| a == "dq") {
                let program = Program::direct_on_line(0.0, o.t_off);
                let motor = InductionMotor::new(Machine::default(), Mains::default(), program)?;
                let mut run = CoupledRun::new(o.params, o.settings, motor)?;
                transient_of(&mut run, o.t_off, o.t_off + 120.0)?
            } else {
                transient(o.params, o.settings, &drive, o.t_off, o.t_off + 120.0)?
            };
            println!("m_n = {} kg, feed = {}, supply off at {} s", o.params.m_n, o.params.feed_ratio, o.t_off);
            println!(
                "start-up maxima: x = {:.5} m  y = {:.5} m  alpha = {:.5} rad",
                t.start_up[0], t.start_up[1], t.start_up[2]
            );
            println!(
                "coasting maxima: x = {:.5} m  y = {:.5} m  alpha = {:.5} rad",
                t.coasting[0], t.coasting[1], t.coasting[2]
            );
            println!("coasting time: {:.2} s", t.coasting_time);
            println!("wall {:.2} s", clock.elapsed().as_secs_f64());
        }
        "half-turn" => {
            let mut p = o.params;
            if o.resistance {
                p.m_r = p.increased_resistance();
            }
            let m = minimal_half_turn_moment(p, o.settings, -1.0, 0.01)?;
            let tangency = 0.7246 * p.m_n * p.g * p.e;
            println!("m_n = {} kg, feed = {}, M_r = {} N·m", p.m_n, p.feed_ratio, p.m_r);
            println!("minimal moment: {m:.2} N·m (rigid-base tangency 0.7246·m_n·g·e = {tangency:.2} N·m)");
            println!("wall {:.2} s", clock.elapsed().as_secs_f64());
        }
        "work-precision" => work_precision(&o, &drive)?,
        _ => return Err("usage: screen-run steady|paper|transient|half-turn [options] (see the crate docs)".into()),
    }
    Ok(())
}

/// A run of the work-precision study: the body's `(x, y)` every millisecond, the wall time per
/// simulated second (median of three) and the right-hand sides per simulated second.
struct Run {
    trajectory: Vec<[f64; 2]>,
    wall: f64,
    rhs: f64,
}

fn trajectory(
    start: &Simulator,
    settings: Settings,
    drive: &dyn Fn(f64) -> f64,
    window: f64,
) -> Result<Run, Box<dyn std::error::Error>> {
    let mut walls = Vec::new();
    let mut out = Vec::new();
    let mut evals = 0;
    for _ in 0..3 {
        let mut sim = start.with_settings(settings)?;
        out.clear();
        let clock = Instant::now();
        for _ in 0..(window / 1e-3).round() as usize {
            sim.step_driven(1e-3, |_, w| drive(w))?;
            out.push([sim.state()[state::X], sim.state()[state::Y]]);
        }
        walls.push(clock.elapsed().as_secs_f64() / window);
        evals = sim.stats().rhs_evals;
    }
    walls.sort_by(f64::total_cmp);
    Ok(Run { trajectory: out, wall: walls[1], rhs: evals as f64 / window })
}

/// Error against a converged reference and cost, per integrator setting, for a light and a
/// heavy feed: 0.2 s of steady operation after 8 s of start-up, 1-ms communication steps.
fn work_precision(o: &Options, drive: &dyn Fn(f64) -> f64) -> Result<(), Box<dyn std::error::Error>> {
    let reference_settings = Settings { tolerance: 1e-10, max_step: 2e-4, ..Settings::default() };
    let configs: Vec<(String, Settings)> = [1e-4, 1e-5, 1e-6, 1e-7, 1e-8]
        .iter()
        .map(|&t| (format!("events tol {t:e}"), Settings { tolerance: t, ..Settings::default() }))
        .chain([2e-5, 1e-5, 4e-6, 2e-6, 1e-6].iter().map(|&h| (format!("rk4 h {h:e}"), Settings::rk4(h))))
        .collect();
    println!("feed,method,setting,rhs_per_second,real_time_factor,max_body_error_m");
    for feed in [0.001, 0.4] {
        let p = Params { feed_ratio: feed, ..o.params };
        let mut start = Simulator::new(p, Settings::default())?;
        start.step_driven(8.0, |_, w| drive(w))?;
        let reference = trajectory(&start, reference_settings, drive, 0.2)?.trajectory;
        for (name, settings) in &configs {
            let Run { trajectory: run, wall, rhs } = trajectory(&start, *settings, drive, 0.2)?;
            let error = run.iter().zip(&reference).map(|(a, b)| (a[0] - b[0]).hypot(a[1] - b[1])).fold(0.0, f64::max);
            let (method, setting) = name.split_once(' ').unwrap_or((name, ""));
            println!("{feed},{method},{setting},{rhs:.0},{:.1},{error:.3e}", 1.0 / wall);
        }
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("screen-run: {e}");
            ExitCode::FAILURE
        }
    }
}
