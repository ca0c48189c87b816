//! Runs the scenarios of docs/model.md natively, with the drive inside the integrator, and
//! prints what docs/model.md measures (`screen-run --help` lists the commands and options).

use std::process::ExitCode;
use std::time::Instant;

use clap::{Args, Parser, Subcommand, ValueEnum};
use drives::{InductionMotor, Kloss, Machine, Mains, Program};
use screen_model::{state, Method, Params, Settings, Simulator};
use screen_studies::coupled::CoupledRun;
use screen_studies::events::{event_gaps, GAP_BOUNDS};
use screen_studies::paper;
use screen_studies::scenarios::{increased_resistance, minimal_half_turn_moment, steady, transient, transient_of};

/// The scenarios of docs/model.md, run natively with the drive inside the integrator.
#[derive(Parser)]
#[command(name = "screen-run")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Steady operation: 12 s of Kloss start-up from rest, measured over the last 2 s.
    Steady {
        #[command(flatten)]
        machine: MachineArgs,
        #[command(flatten)]
        integrator: IntegratorArgs,
    },
    /// Where the events of steady operation fall: the time to the next event, the laws they switch.
    Events {
        #[command(flatten)]
        machine: MachineArgs,
        #[command(flatten)]
        integrator: IntegratorArgs,
    },
    /// The paper's ten steady cases (data/paper.csv) beside its numbers.
    Paper {
        #[command(flatten)]
        integrator: IntegratorArgs,
    },
    /// Start-up from rest, switch-off and coasting to the first reversal of the vibrator.
    Transient {
        #[command(flatten)]
        machine: MachineArgs,
        /// Switch-off time of the supply, s.
        #[arg(long, default_value_t = 15.0, value_name = "S")]
        t_off: f64,
        /// The drive: the Kloss characteristic, or the dq induction motor integrated with the screen.
        #[arg(long, value_enum, default_value_t = Drive::Kloss)]
        drive: Drive,
        #[command(flatten)]
        integrator: IntegratorArgs,
    },
    /// The minimal constant moment that lifts the hanging unbalance over the top from rest.
    HalfTurn {
        #[command(flatten)]
        machine: MachineArgs,
        /// With the paper's increased bearing resistance M_r (Table 3).
        #[arg(long)]
        resistance: bool,
        #[command(flatten)]
        integrator: IntegratorArgs,
    },
    /// The cost of this build's feed layout (SCREEN_LAYOUT): its sizes and the steady window's work
    /// per simulated second, as a row of docs/performance.md's table (scripts/scaling runs each layout).
    Scaling {
        #[command(flatten)]
        machine: MachineArgs,
        /// Print the table's header before the row.
        #[arg(long)]
        header: bool,
    },
    /// Error against a converged run and cost per integrator setting, light and heavy feed, as CSV.
    WorkPrecision {
        #[command(flatten)]
        unbalance: UnbalanceArg,
        /// The steady window over which the body's error is taken, s.
        #[arg(long, default_value_t = 0.2, value_name = "S")]
        window: f64,
    },
}

#[derive(Args)]
struct UnbalanceArg {
    /// The unbalanced mass m_n, kg: 11 (throw 3.2) or 20 (throw 5.4).
    #[arg(long, default_value_t = 11.0, value_name = "KG", value_parser = paper_unbalance)]
    unbalance: f64,
}

/// One of the paper's two machines: 11 or 20 kg.
fn paper_unbalance(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(m_n) if m_n == 11.0 || m_n == 20.0 => Ok(m_n),
        _ => Err(format!("the paper's machines have 11 or 20 kg, not {text}")),
    }
}

/// The machine: one of the paper's two, with its feed.
#[derive(Args)]
struct MachineArgs {
    #[command(flatten)]
    unbalance: UnbalanceArg,
    /// Feed mass as a fraction of m_o.
    #[arg(long, default_value_t = Params::default().feed_ratio, value_name = "F")]
    feed: f64,
}

impl MachineArgs {
    fn params(&self) -> Params {
        Params { feed_ratio: self.feed, ..paper::machine(self.unbalance.unbalance) }
    }
}

#[derive(Args)]
struct IntegratorArgs {
    /// The integrator: Dormand–Prince with located events, or fixed-step RK4.
    #[arg(long, value_enum, default_value_t = MethodArg::Events)]
    method: MethodArg,
    /// Local error tolerance of the event integrator.
    #[arg(long, default_value_t = Settings::default().tolerance, value_name = "T")]
    tolerance: f64,
    /// Largest step of the event integrator, s.
    #[arg(long, default_value_t = Settings::default().max_step, value_name = "S")]
    max_step: f64,
    /// Step of RK4, s.
    #[arg(long, default_value_t = Settings::default().rk4_step, value_name = "S")]
    step: f64,
}

impl IntegratorArgs {
    fn settings(&self) -> Settings {
        let method = match self.method {
            MethodArg::Events => Method::Events,
            MethodArg::Rk4 => Method::Rk4,
        };
        Settings {
            method,
            tolerance: self.tolerance,
            max_step: self.max_step,
            rk4_step: self.step,
            ..Settings::default()
        }
    }
}

#[derive(Clone, Copy, ValueEnum)]
enum MethodArg {
    Events,
    Rk4,
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
enum Drive {
    Kloss,
    Dq,
}

fn run(command: Command) -> Result<(), Box<dyn std::error::Error>> {
    let kloss = Kloss::default();
    let drive = |omega: f64| kloss.moment(omega);
    let clock = Instant::now();
    match command {
        Command::Steady { machine, integrator } => steady_run(machine.params(), integrator.settings(), &drive, clock)?,
        Command::Events { machine, integrator } => events_run(machine.params(), integrator.settings(), &drive)?,
        Command::Paper { integrator } => paper_run(integrator.settings(), &drive, clock)?,
        Command::Transient { machine, t_off, drive: which, integrator } => {
            transient_run(machine.params(), integrator.settings(), &drive, which, t_off, clock)?
        }
        Command::HalfTurn { machine, resistance, integrator } => {
            half_turn_run(machine.params(), resistance, integrator.settings(), clock)?
        }
        Command::Scaling { machine, header } => scaling(machine.params(), &drive, header)?,
        Command::WorkPrecision { unbalance, window } => {
            work_precision(paper::machine(unbalance.unbalance), &drive, window)?
        }
    }
    Ok(())
}

/// The steady amplitudes, speed, throw and transport of one machine, with the work per
/// simulated second.
fn steady_run(
    p: Params,
    settings: Settings,
    drive: &dyn Fn(f64) -> f64,
    clock: Instant,
) -> Result<(), Box<dyn std::error::Error>> {
    let s = steady(p, settings, drive, 12.0)?;
    println!("m_n = {} kg, feed = {}", p.m_n, p.feed_ratio);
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
    Ok(())
}

/// The events of the last seconds of a steady run: the gaps to the next, the laws that switch.
fn events_run(p: Params, settings: Settings, drive: &dyn Fn(f64) -> f64) -> Result<(), Box<dyn std::error::Error>> {
    let e = event_gaps(p, settings, drive, 12.0)?;
    println!("m_n = {} kg, feed = {}: {} events in the last {} s of 12", p.m_n, p.feed_ratio, e.events, e.window);
    let within: Vec<String> = GAP_BOUNDS.iter().zip(e.within).map(|(b, n)| format!("{b:.0e} s: {n}")).collect();
    println!("followed by the next within {}", within.join(", "));
    let by_law: Vec<String> = e.by_law.iter().map(|(law, n)| format!("{law} {n}")).collect();
    println!("switching modes of: {}", by_law.join(", "));
    println!("right-hand side the same after as before: {} events", e.continuous);
    Ok(())
}

/// The paper's steady cases as a table, model against paper.
fn paper_run(settings: Settings, drive: &dyn Fn(f64) -> f64, clock: Instant) -> Result<(), Box<dyn std::error::Error>> {
    println!(
        "| m_n | feed | A_x model | A_x paper | A_y model | A_y paper | omega | k_p | v model | v paper | rhs/s |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for case in paper::cases() {
        let s = steady(case.params(), settings, drive, 12.0)?;
        let paper_v = case.v.map_or("–".to_string(), |v| format!("{v:.3}"));
        println!(
            "| {} | {} | {:.5} | {} | {:.5} | {} | {:.2} | {:.2} | {:.3} | {paper_v} | {:.0} |",
            case.m_n, case.feed, s.a_x, case.a_x, s.a_y, case.a_y, s.omega, s.k_p, s.v_transport, s.rhs_per_second
        );
    }
    println!("wall {:.1} s", clock.elapsed().as_secs_f64());
    Ok(())
}

/// Start-up, switch-off at `t_off` and coasting with the Kloss law or the dq motor in the loop:
/// the maxima and the coasting time.
fn transient_run(
    p: Params,
    settings: Settings,
    drive: &dyn Fn(f64) -> f64,
    which: Drive,
    t_off: f64,
    clock: Instant,
) -> Result<(), Box<dyn std::error::Error>> {
    let t = if which == Drive::Dq {
        let program = Program::direct_on_line(0.0, t_off);
        let motor = InductionMotor::new(Machine::default(), Mains::default(), program)?;
        let mut run = CoupledRun::new(p, settings, motor)?;
        transient_of(&mut run, t_off, t_off + 120.0)?
    } else {
        transient(p, settings, drive, t_off, t_off + 120.0)?
    };
    println!("m_n = {} kg, feed = {}, supply off at {} s", p.m_n, p.feed_ratio, t_off);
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
    Ok(())
}

/// The minimal constant moment of the first half-turn, against the rigid-base tangency.
fn half_turn_run(
    mut p: Params,
    resistance: bool,
    settings: Settings,
    clock: Instant,
) -> Result<(), Box<dyn std::error::Error>> {
    if resistance {
        p.m_r = increased_resistance(&p);
    }
    let m = minimal_half_turn_moment(p, settings, -1.0, 0.01)?;
    let tangency = 0.7246 * p.m_n * p.g * p.e;
    println!("m_n = {} kg, feed = {}, M_r = {} N·m", p.m_n, p.feed_ratio, p.m_r);
    println!("minimal moment: {m:.2} N·m (rigid-base tangency 0.7246·m_n·g·e = {tangency:.2} N·m)");
    println!("wall {:.2} s", clock.elapsed().as_secs_f64());
    Ok(())
}

/// One layout's row: states, switching functions, and the steady window's events, right-hand
/// sides and wall time per simulated second (the best of three runs for the wall time).
fn scaling(p: Params, drive: &dyn Fn(f64) -> f64, header: bool) -> Result<(), Box<dyn std::error::Error>> {
    if header {
        println!("| layout | C·L | states | switching functions | events/s | right-hand sides/s | wall ms/s |");
        println!("|---|---|---|---|---|---|---|");
    }
    let runs = (0..3).map(|_| steady(p, Settings::default(), drive, 12.0)).collect::<Result<Vec<_>, _>>()?;
    let wall = runs.iter().map(|s| s.wall_per_second).fold(f64::INFINITY, f64::min);
    println!(
        "| {} | {} | {} | {} | {:.0} | {:.0} | {:.2} |",
        state::LAYOUT,
        state::CONTACTS,
        state::N,
        screen_model::modes::NG,
        runs[0].events_per_second,
        runs[0].rhs_per_second,
        1e3 * wall
    );
    Ok(())
}

/// A run of the work-precision study: the body's `(x, y)` at every communication point, the
/// wall time per simulated second (median of three) and the right-hand sides per simulated second.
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
    step: f64,
) -> Result<Run, Box<dyn std::error::Error>> {
    let mut walls = Vec::new();
    let mut out = Vec::new();
    let mut evals = 0;
    for _ in 0..3 {
        let mut sim = start.with_settings(settings)?;
        out.clear();
        let clock = Instant::now();
        for _ in 0..(window / step).round() as usize {
            sim.step_driven(step, |_, w| drive(w))?;
            out.push([sim.state()[state::X], sim.state()[state::Y]]);
        }
        walls.push(clock.elapsed().as_secs_f64() / window);
        evals = sim.stats().rhs_evals;
    }
    walls.sort_by(f64::total_cmp);
    Ok(Run { trajectory: out, wall: walls[1], rhs: evals as f64 / window })
}

/// Error against a converged reference and cost, per integrator setting, for a light and a
/// heavy feed: `window` s of steady operation after 8 s of start-up. The event integrator at 1-ms
/// and at 10-ms communication steps (a step ends an internal step, so the longer one lets the
/// integrator take its largest), RK4 at 1 ms.
fn work_precision(machine: Params, drive: &dyn Fn(f64) -> f64, window: f64) -> Result<(), Box<dyn std::error::Error>> {
    if !(window >= 0.01 && window.is_finite()) {
        return Err(format!("window {window} s: at least one 10-ms step").into());
    }
    let reference_settings = Settings { tolerance: 1e-10, max_step: 2e-4, ..Settings::default() };
    let events = |step: f64| {
        [1e-4, 1e-5, 1e-6, 1e-7, 1e-8]
            .map(|t| (format!("events tol {t:e}"), Settings { tolerance: t, ..Settings::default() }, step))
    };
    let rk4 = [2e-5, 1e-5, 4e-6, 2e-6, 1e-6].map(|h| (format!("rk4 h {h:e}"), Settings::rk4(h), 1e-3));
    println!("feed,method,setting,step_s,rhs_per_second,real_time_factor,max_body_error_m");
    for feed in [0.001, 0.4] {
        let p = Params { feed_ratio: feed, ..machine };
        let mut start = Simulator::new(p, Settings::default())?;
        start.step_driven(8.0, |_, w| drive(w))?;
        let reference = trajectory(&start, reference_settings, drive, window, 1e-3)?.trajectory;
        for (name, settings, step) in events(1e-3).into_iter().chain(events(1e-2)).chain(rk4.clone()) {
            let Run { trajectory: run, wall, rhs } = trajectory(&start, settings, drive, window, step)?;
            // The reference every millisecond, the run at its own communication points.
            let every = (step / 1e-3).round() as usize;
            let error = run
                .iter()
                .zip(reference.iter().skip(every - 1).step_by(every))
                .map(|(a, b)| (a[0] - b[0]).hypot(a[1] - b[1]))
                .fold(0.0, f64::max);
            let (method, setting) = name.split_once(' ').unwrap_or((&name, ""));
            println!("{feed},{method},{setting},{step},{rhs:.0},{:.1},{error:.3e}", 1.0 / wall);
        }
    }
    Ok(())
}

fn main() -> ExitCode {
    match run(Cli::parse().command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("screen-run: {e}");
            ExitCode::FAILURE
        }
    }
}
