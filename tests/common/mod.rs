//! The harness of the FMU behaviour tests: loads a packaged FMU (`target/fmu/<model>.fmu`, made
//! by `scripts/build-fmus`) with libloading, resolves its 34 FMI 2.0 Co-Simulation functions
//! with the C types of the standard's headers, and wraps an instance so that each test reads
//! as calls and statuses. Only `subjects` names the FMUs and the few variables of each that the
//! shared tests use.

#![allow(dead_code, unused_imports, non_snake_case)] // each test file uses a part of the harness

pub mod api;
pub mod instance;
pub mod logger;
pub mod subjects;

pub use api::*;
pub use instance::Instance;
pub use subjects::{for_each_fmu, Subject, SUBJECTS};

use fmi::fmi2::import::Fmi2Import;
use fmi::schema::fmi2::{Causality, ScalarVariableElement};
use fmi::traits::FmiImport;
use std::path::PathBuf;

/// A packaged FMU, unpacked, with its library loaded.
pub struct Fmu {
    pub import: Fmi2Import,
    pub api: Api,
    pub model_identifier: String,
    pub library_path: PathBuf,
    // Keeps the functions of `api` valid.
    _library: libloading::Library,
}

impl Fmu {
    /// Loads `target/fmu/<model>.fmu`; fails (never skips) when it has not been packaged.
    pub fn load(model: &str) -> Fmu {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu").join(format!("{model}.fmu"));
        assert!(path.exists(), "{} is missing: run scripts/build-fmus first", path.display());
        let import: Fmi2Import = fmi::import::from_path(&path).expect("the FMU unpacks");
        let model_identifier =
            import.model_description().co_simulation.as_ref().expect("a CS FMU").model_identifier.clone();
        let library_path = import.archive_path().join(import.shared_lib_path(&model_identifier).unwrap());
        // SAFETY: loading the FMU's library runs no initialisation code of ours beyond Rust's.
        let library = unsafe { libloading::Library::new(&library_path) }.expect("the library loads");
        let api = Api::resolve(&library);
        Fmu { import, api, model_identifier, library_path, _library: library }
    }

    pub fn guid(&self) -> String {
        self.import.model_description().guid.clone()
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.import
            .model_description()
            .model_variable_by_name(name)
            .unwrap_or_else(|_| panic!("no variable {name}"))
            .value_reference
    }

    /// The value references of the variables of one causality and type.
    pub fn vrs(&self, causality: Causality, real: bool) -> Vec<u32> {
        let md = self.import.model_description();
        md.get_model_variables()
            .filter(|v| v.causality == causality && matches!(v.elem, ScalarVariableElement::Real(_)) == real)
            .map(|v| v.value_reference)
            .collect()
    }

    pub fn outputs(&self) -> Vec<u32> {
        self.vrs(Causality::Output, true)
    }

    /// A new instance, asserted to exist.
    pub fn instantiate(&self, name: &str) -> Instance<'_> {
        Instance::new(self, name, &self.guid(), true).expect("instantiation succeeds")
    }

    /// A run of 1 s in steps of 1 ms with the subject's first moving input value held: all Real
    /// outputs after each step, the same on every platform (`tests/fmi_platforms.rs`).
    pub fn trajectory(&self, subject: &Subject) -> Vec<Vec<f64>> {
        let i = self.initialized("trajectory");
        assert_eq!(i.set_real(&[self.vr(subject.input)], &[subject.input_value(0)]), OK);
        i.run(0.0, 1e-3, 1000, &self.outputs())
    }

    /// A new instance initialized with the start values, in step-complete state.
    pub fn initialized(&self, name: &str) -> Instance<'_> {
        let i = self.instantiate(name);
        assert_eq!(i.setup_experiment(0.0, None), OK);
        assert_eq!(i.enter_initialization_mode(), OK);
        assert_eq!(i.exit_initialization_mode(), OK, "{:?}", i.messages());
        i
    }
}
