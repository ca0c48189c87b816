//! The skeleton of an FMU's adapter over a home table, written once: [`Fmu`] is a [`Slave`] for
//! every [`Adapter`]. The variables live in the table's values; what runs (a simulator, a drive)
//! is built from them when initialization ends, or earlier when a computed value is read, and
//! dropped when a parameter changes. The skeleton holds both, routes every get and set through
//! the table, tells the adapter what a set made stale, and reads and writes the FMU state as the
//! values followed by the adapter's own part; an adapter writes only what is its own: how it
//! builds its run, computes its outputs, steps, and saves its run.

use crate::bytes::{ReadError, Reader, Writer};
use crate::clock::NotAhead;
use crate::homes::{Changed, Got, HomeError, Table};
use crate::slave::{Slave, Unsupported};
use crate::variables::Description;
use std::fmt;

/// A step, or a tunable parameter moved, before initialization built what runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("the model was not initialized")]
pub struct NotInitialized;

/// Why the skeleton, or a model through it, refused a request: the same reasons in every FMU.
/// A model's error takes it as one variant (`#[error(transparent)] Adapter(#[from] ...)`) and
/// [`adapter_error_from!`](crate::adapter_error_from) routes each reason's `From` through it.
#[derive(Debug, thiserror::Error)]
pub enum AdapterError<V> {
    #[error("the model's part of the FMU state is invalid: {0}")]
    FmuState(#[from] ReadError),
    #[error(transparent)]
    Unsupported(#[from] Unsupported),
    /// A request the home table refuses (a wrong type, a code, a forged input).
    #[error(transparent)]
    Home(#[from] HomeError<V>),
    /// A step before initialization built what runs.
    #[error(transparent)]
    NotInitialized(#[from] NotInitialized),
    /// A tunable time moved to where the run has been already.
    #[error(transparent)]
    NotAhead(#[from] NotAhead),
}

/// `From` each reason of [`AdapterError`] for a model's error type `$error` over its variable
/// enum `$var`, through `From<AdapterError<$var>>`, so that `?` takes each reason directly.
#[macro_export]
macro_rules! adapter_error_from {
    ($error:ty, $var:ty) => {
        $crate::adapter_error_from!(@each $error, $var: $crate::ReadError, $crate::Unsupported,
            $crate::HomeError<$var>, $crate::NotInitialized, $crate::NotAhead);
    };
    (@each $error:ty, $var:ty: $($reason:ty),*) => {$(
        impl From<$reason> for $error {
            fn from(e: $reason) -> Self {
                <$error>::from($crate::AdapterError::<$var>::from(e))
            }
        }
    )*};
}

/// What a table's computed variable reads: an output of the run at the current time, or a
/// record the model keeps beside the run (running measures, peaks).
pub enum Source<O, R> {
    Output(fn(&O) -> f64),
    Record(fn(&R) -> f64),
}

impl<O, R> Clone for Source<O, R> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<O, R> Copy for Source<O, R> {}

/// The variable enum of an adapter's table.
pub type VarOf<A> = <<A as Adapter>::Values as Table>::Var;
/// What an adapter's table names as computed.
pub type ComputedOf<A> = <<A as Adapter>::Values as Table>::Computed;

/// An FMU's instance: the table's values, the run built from them, and the adapter's own state.
pub struct Fmu<A: Adapter> {
    pub values: A::Values,
    /// `None` until built, and again after a parameter changes.
    pub run: Option<A::Run>,
    /// What the adapter keeps beside the run (caches, the time, records).
    pub own: A,
}

/// What an FMU's adapter writes over its home table: `Fmu<Self>` is then a [`Slave`].
pub trait Adapter: Default + Sized {
    /// The stored values with their home table.
    type Values: Table;
    /// What runs, built from the values.
    type Run;
    /// The adapter's part of an FMU state as read, before it is restored.
    type Saved<'a>;
    type Error: fmt::Display + From<AdapterError<VarOf<Self>>> + From<Unsupported>;

    /// The run the values describe.
    fn build(values: &Self::Values) -> Result<Self::Run, Self::Error>;
    /// A set changed a parameter (after which the skeleton drops the run) or an input.
    fn stale(fmu: &mut Fmu<Self>, changed: Changed);
    /// A value the table names as computed, from the run at the current time.
    fn compute(fmu: &mut Fmu<Self>, computed: ComputedOf<Self>) -> Result<f64, Self::Error>;

    /// What setting an Integer does beyond storing it (before the run is dropped).
    fn integer_set(_fmu: &mut Fmu<Self>, _var: VarOf<Self>, _value: i32) -> Result<(), Self::Error> {
        Ok(())
    }
    /// A tunable parameter moved in the running model (see [`Slave::tune_real`]).
    fn tune(_fmu: &mut Fmu<Self>, _var: VarOf<Self>, _value: f64) -> Result<(), Self::Error> {
        Err(Unsupported("tunable parameters").into())
    }
    /// See [`Slave::get_real_output_derivative`].
    fn output_derivative(_fmu: &mut Fmu<Self>, _var: VarOf<Self>, _order: i32) -> Result<f64, Self::Error> {
        Err(Unsupported("output derivatives").into())
    }
    /// See [`Slave::take_event`].
    fn event(_fmu: &mut Fmu<Self>) -> Option<String> {
        None
    }
    /// Leaves initialization mode: the run built.
    fn initialize(fmu: &mut Fmu<Self>) -> Result<(), Self::Error> {
        fmu.built().map(|_| ())
    }
    /// Advances the run from `t` by `h` (see [`Slave::do_step`]).
    fn step(fmu: &mut Fmu<Self>, t: f64, h: f64) -> Result<(), Self::Error>;
    /// The adapter's part of the FMU state, after the values.
    fn write_run(fmu: &Fmu<Self>, out: &mut Vec<u8>);
    /// Reads what `write_run` wrote (the values read before it).
    fn read_run<'a>(values: &Self::Values, r: &mut Reader<'a>) -> Result<Self::Saved<'a>, Self::Error>;
    /// Takes the values and the adapter's part read from a whole, valid state; on error the
    /// instance must be unchanged.
    fn restore(fmu: &mut Fmu<Self>, values: Self::Values, saved: Self::Saved<'_>) -> Result<(), Self::Error>;
}

impl<A: Adapter> Fmu<A> {
    /// The run, built from the values if it is not.
    pub fn built(&mut self) -> Result<&mut A::Run, A::Error> {
        if self.run.is_none() {
            self.run = Some(A::build(&self.values)?);
        }
        Ok(self.run.as_mut().expect("built above"))
    }

    /// The run, which initialization built.
    pub fn running(&mut self) -> Result<&mut A::Run, A::Error> {
        self.run.as_mut().ok_or_else(|| refused::<A, _>(NotInitialized))
    }

    /// A set changed something: what depends on it is dropped.
    fn changed(&mut self, changed: Changed) {
        A::stale(self, changed);
        if changed == Changed::Parameter {
            self.run = None;
        }
    }
}

/// A reason of the skeleton's as the adapter's error.
fn refused<A: Adapter, E: Into<AdapterError<VarOf<A>>>>(e: E) -> A::Error {
    A::Error::from(e.into())
}

impl<A: Adapter> Slave for Fmu<A> {
    type Var = VarOf<A>;
    type Error = A::Error;
    const DESCRIPTION: &'static Description<Self::Var> = <A::Values as Table>::DESCRIPTION;

    fn new() -> Self {
        Fmu { values: A::Values::default(), run: None, own: A::default() }
    }

    fn get_real(&mut self, var: Self::Var) -> Result<f64, A::Error> {
        match self.values.get_real(var).map_err(refused::<A, _>)? {
            Got::Stored(x) => Ok(x),
            Got::Computed(computed) => A::compute(self, computed),
        }
    }

    fn set_real(&mut self, var: Self::Var, x: f64) -> Result<(), A::Error> {
        let changed = self.values.set_real(var, x).map_err(refused::<A, _>)?;
        self.changed(changed);
        Ok(())
    }

    fn get_integer(&mut self, var: Self::Var) -> Result<i32, A::Error> {
        self.values.get_integer(var).map_err(refused::<A, _>)
    }

    fn set_integer(&mut self, var: Self::Var, value: i32) -> Result<(), A::Error> {
        self.values.set_integer(var, value).map_err(refused::<A, _>)?;
        A::integer_set(self, var, value)?;
        self.changed(Changed::Parameter);
        Ok(())
    }

    fn get_boolean(&mut self, var: Self::Var) -> Result<bool, A::Error> {
        self.values.get_boolean(var).map_err(refused::<A, _>)
    }

    fn set_boolean(&mut self, var: Self::Var, b: bool) -> Result<(), A::Error> {
        self.values.set_boolean(var, b).map_err(refused::<A, _>)?;
        self.changed(Changed::Parameter);
        Ok(())
    }

    fn tune_real(&mut self, var: Self::Var, x: f64) -> Result<(), A::Error> {
        A::tune(self, var, x)
    }

    fn set_real_input_derivative(&mut self, var: Self::Var, order: i32, x: f64) -> Result<(), A::Error> {
        self.values.set_rate(var, order, x).map_err(refused::<A, _>)
    }

    fn get_real_output_derivative(&mut self, var: Self::Var, order: i32) -> Result<f64, A::Error> {
        A::output_derivative(self, var, order)
    }

    fn take_event(&mut self) -> Option<String> {
        A::event(self)
    }

    fn exit_initialization_mode(&mut self) -> Result<(), A::Error> {
        A::initialize(self)
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), A::Error> {
        A::step(self, t, h)
    }

    /// The values (every non-output variable in value-reference order, the inputs with their
    /// rates), then the adapter's part.
    fn write_state(&self, out: &mut Vec<u8>) {
        self.values.write(&mut Writer(out));
        A::write_run(self, out);
    }

    /// Everything is read and checked before the instance is replaced: a failure changes nothing.
    fn read_state(&mut self, bytes: &[u8]) -> Result<(), A::Error> {
        let mut r = Reader::new(bytes);
        let values = A::Values::read(&mut r).map_err(refused::<A, _>)?;
        let saved = A::read_run(&values, &mut r)?;
        r.finish().map_err(refused::<A, _>)?;
        A::restore(self, values, saved)
    }
}
