//! The FMUs under test and the few variables of each that the shared behaviour tests use, so that
//! every test of the FMI behaviour runs for every FMU from one body.

use super::Fmu;

/// What the behaviour tests need to know of one FMU.
pub struct Subject {
    /// The modelIdentifier: `target/fmu/<model>.fmu`.
    pub model: &'static str,
    /// A Real input with a declared range, and values of it that move the model: `base + k·stride`.
    pub input: &'static str,
    pub input_base: f64,
    pub input_stride: f64,
    /// A Real output.
    pub output: &'static str,
    /// A fixed Real parameter and another valid value of it.
    pub fixed: (&'static str, f64),
    /// An Integer or Enumeration parameter and its declared range as the FMU's message writes it.
    pub enumeration: (&'static str, &'static str),
    /// Parameters that pass the declared range but describe no model: name, value, the name
    /// the message gives. The first declares `min = 0`: below it, a value is refused when set.
    pub invalid: &'static [(&'static str, f64, &'static str)],
    /// Start values that select each model the FMU holds (a dependency under one of them is a
    /// dependency of the FMU); the tests take each under each of `programs`
    /// ([`Subject::selections`]).
    pub models: &'static [Selection],
    /// Start values that select each program the FMU runs its models under (for the motor, the
    /// supply's), the first the default.
    pub programs: &'static [Selection],
}

/// Start values of parameters, in the order they are set.
pub type Selection = &'static [(&'static str, f64)];

impl Subject {
    /// The `k`-th input value that moves the model.
    pub fn input_value(&self, k: usize) -> f64 {
        self.input_base + self.input_stride * k as f64
    }

    /// Every model under every program: the model's start values, then the program's.
    pub fn selections(&self) -> Vec<Vec<(&'static str, f64)>> {
        let each = |model: Selection| self.programs.iter().map(move |program| [model, *program].concat());
        self.models.iter().copied().flat_map(each).collect()
    }
}

pub const SUBJECTS: [Subject; 2] = [
    Subject {
        model: "SuspendedScreen",
        input: "M",
        input_base: -20.0,
        input_stride: -5.0,
        output: "x",
        fixed: ("m_n", 20.0),
        enumeration: ("integrator", "[1, 2]"),
        invalid: &[
            // The declared ranges close the open bounds: 0 passes them, and is refused here.
            ("m_o", 0.0, "m_o"),
            ("feed_ratio", 0.0, "feed_ratio"),
            // tan(beta) > mu: the feed slides off the resting riddle.
            ("beta", 0.41, "beta"),
            // d2 must exceed d1 (0.3 m).
            ("d2", 0.2, "d2"),
            ("tolerance", 0.0, "tolerance"),
        ],
        models: &[&[], &[("integrator", 2.0)], &[("integrator", 2.0), ("literal_friction", 1.0)]],
        programs: &[&[]],
    },
    Subject {
        model: "InductionMotor",
        input: "omega",
        input_base: -20.0,
        input_stride: -10.0,
        output: "M",
        fixed: ("R_s", 2.0),
        enumeration: ("drive_model", "[1, 3]"),
        // The default drive is the double cage: its own constants are checked.
        invalid: &[
            ("double_R_s", 0.0, "R_s"),
            ("double_L_m", 0.0, "L_m"),
            ("double_R_r2", 0.0, "R_r2"),
            ("f", 0.0, "f"),
            ("U", 0.0, "U"),
            ("t_off", -1.0, "t_off"),
        ],
        // The Kloss law turning (at standstill its moment is the same for every omega_s, and
        // its braking moment is zero), the dq machine and the double cage; each at the start of
        // the supply direct on line, halfway up a V/f ramp, switched off and under DC braking
        // (the two machines start from zero flux, so their initial values depend on no known:
        // the motor's InitialUnknowns show under the Kloss law).
        models: &[&[("drive_model", 1.0), ("omega", -50.0)], &[("drive_model", 2.0)], &[("drive_model", 3.0)]],
        programs: &[&[], &[("t_on", -0.5), ("t_ramp", 1.0)], &[("t_off", 0.0)], &[("t_off", 0.0), ("t_dc", 1.0)]],
    },
];

/// Runs `test` for every FMU; a failure names the FMU (the panic message says which).
pub fn for_each_fmu(test: impl Fn(&Fmu, &Subject)) {
    for subject in &SUBJECTS {
        let fmu = Fmu::load(subject.model);
        let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| test(&fmu, subject)));
        if let Err(panic) = outcome {
            eprintln!("the test failed for {}", subject.model);
            std::panic::resume_unwind(panic);
        }
    }
}
