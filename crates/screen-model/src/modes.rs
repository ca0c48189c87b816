//! The machine's list of laws and their modes, held fixed within a step (docs/model.md, "Modes").
//!
//! Beside the branches of the literal `sgn` laws, a contact can be *stuck* (a plastic
//! contact at rest holds its penetration with a force between `R²·kc·d` and `kc·d`) and a
//! friction interface can *stick* (no slip while the force needed stays within `mu·ΣF`):
//! these are the sliding modes of the literal laws, made states of their own; so are a held
//! rope and a held bearing.
//!
//! The list in [`machine_laws!`] below is the one place that names the machine's laws: the
//! order of the switching functions, of the modes' bytes and of the energy accounts, their
//! offsets and counts, the motion the laws read ([`Motion`]), what they dissipate
//! ([`Losses`]) and every loop over all laws ([`each_law`]) follow from it.

pub use crate::laws::{Bearing, Contact, Friction, Law, Rope, RopeMode};
use crate::layout::{Coordinates, CONTACTS, LAYERS, PHYSICAL};
use crate::model::Model;

/// A law of the machine with its place: the offset of its switching functions, of its bytes,
/// its account, and its elements' modes in [`Modes`].
pub trait Member: Law {
    /// The law's field in [`Modes`], its name in messages and reports.
    const NAME: &'static str;
    /// Elements of the law in the machine.
    const ELEMENTS: usize;
    /// Index of the law's first switching function; element k's are the `FUNCTIONS` from
    /// `AT + k·FUNCTIONS`.
    const AT: usize;
    /// Offset of the law's bytes in [`Modes::to_bytes`]: one per element of a law with modes.
    const BYTE: usize;
    /// Index of the law's energy account in the state: what it has dissipated, J.
    const ACCOUNT: usize;
    fn of(modes: &Modes) -> &[Self];
    fn of_mut(modes: &mut Modes) -> &mut [Self];
    /// What the law reads of the motion.
    fn relation_of(motion: &Motion) -> &Self::Relation;
    /// What the law entered.
    fn entered_of(entered: &mut Entered) -> &mut Self::Entered;

    /// The switching functions of `element`.
    #[inline(always)]
    fn functions(element: usize) -> std::ops::Range<usize> {
        let at = Self::AT + element * Self::FUNCTIONS;
        at..at + Self::FUNCTIONS
    }
}

/// Something done for each law of the machine in turn, in the order of the list.
pub trait EachLaw {
    fn law<L: Member>(&mut self);
}

/// Sum of the first `n` of `sizes`.
const fn offset(sizes: &[usize], n: usize) -> usize {
    let mut sum = 0;
    let mut i = 0;
    while i < n {
        sum += sizes[i];
        i += 1;
    }
    sum
}

/// Declares [`Modes`], [`Motion`] and [`Losses`] with one field per law (`field: Law ×
/// elements`), places each law and writes the loops over them. An entry may carry a
/// `#[cfg(…)]`: the law is then of the machine only where it holds.
macro_rules! machine_laws {
    ($($(#[doc = $doc:literal])* $(#[cfg($on:meta)])? $field:ident: $law:ty = $count:expr;)*) => {
        machine_types! { $($(#[doc = $doc])* $(#[cfg($on)])? $field: $law = $count;)* }
        machine_places! { $($(#[doc = $doc])* $(#[cfg($on)])? $field: $law = $count;)* }
        machine_loops! { $($(#[doc = $doc])* $(#[cfg($on)])? $field: $law = $count;)* }
    };
}

/// The types with a field per law.
macro_rules! machine_types {
    ($($(#[doc = $doc:literal])* $(#[cfg($on:meta)])? $field:ident: $law:ty = $count:expr;)*) => {
        /// The modes of the whole machine, each law's elements in an array of its own.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub struct Modes {
            $($(#[doc = $doc])* $(#[cfg($on)])? pub $field: [$law; $count],)*
        }

        /// The key of the step memory: the modes of the laws that have modes, field by field.
        impl std::hash::Hash for Modes {
            fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
                $($(#[cfg($on)])? if <$law as Law>::FUNCTIONS > 0 {
                    self.$field.hash(state);
                })*
            }
        }

        /// What the laws read of the motion: each law's relation.
        #[derive(Clone, Copy, Debug)]
        pub struct Motion {
            $($(#[cfg($on)])? pub $field: <$law as Law>::Relation,)*
        }

        /// What each law entered at its stage, read back when it finishes.
        #[derive(Clone, Copy, Debug, Default)]
        pub struct Entered {
            $($(#[cfg($on)])? pub $field: <$law as Law>::Entered,)*
        }

        /// What each law has dissipated, J: its energy account.
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        pub struct Losses {
            $($(#[cfg($on)])? pub $field: f64,)*
        }

        /// The laws' places in the list.
        #[allow(non_camel_case_types)]
        enum Place { $($(#[cfg($on)])? $field,)* }
    };
}

/// Each law's place: its switching functions, bytes and account.
macro_rules! machine_places {
    ($($(#[doc = $doc:literal])* $(#[cfg($on:meta)])? $field:ident: $law:ty = $count:expr;)*) => {
        /// Number of laws: each has an energy account.
        pub const LAWS: usize = {
            let mut n = 0;
            $($(#[cfg($on)])? { n += 1; })*
            n
        };

        /// Each law's switching functions, and its bytes: one per element of a law with modes.
        const FUNCTIONS: [usize; LAWS] = {
            let mut f = [0; LAWS];
            $($(#[cfg($on)])? { f[Place::$field as usize] = <$law as Law>::FUNCTIONS * $count; })*
            f
        };
        const BYTES: [usize; LAWS] = {
            let mut b = [0; LAWS];
            $($(#[cfg($on)])? { b[Place::$field as usize] = if <$law as Law>::FUNCTIONS > 0 { $count } else { 0 }; })*
            b
        };

        $($(#[cfg($on)])? const _: () = assert!(<$law as Law>::FUNCTIONS <= crate::laws::MAX_FUNCTIONS);)*

        $($(#[cfg($on)])? impl Member for $law {
            const NAME: &'static str = stringify!($field);
            const ELEMENTS: usize = $count;
            const AT: usize = offset(&FUNCTIONS, Place::$field as usize);
            const BYTE: usize = offset(&BYTES, Place::$field as usize);
            const ACCOUNT: usize = PHYSICAL + 1 + Place::$field as usize;
            #[inline(always)]
            fn of(modes: &Modes) -> &[Self] {
                &modes.$field
            }
            #[inline(always)]
            fn of_mut(modes: &mut Modes) -> &mut [Self] {
                &mut modes.$field
            }
            #[inline(always)]
            fn relation_of(motion: &Motion) -> &Self::Relation {
                &motion.$field
            }
            #[inline(always)]
            fn entered_of(entered: &mut Entered) -> &mut Self::Entered {
                &mut entered.$field
            }
        })*

        /// Number of switching functions.
        pub const NG: usize = offset(&FUNCTIONS, LAWS);
    };
}

/// What goes through every law.
macro_rules! machine_loops {
    ($($(#[doc = $doc:literal])* $(#[cfg($on:meta)])? $field:ident: $law:ty = $count:expr;)*) => {
        impl Modes {
            /// Number of bytes of [`Modes::to_bytes`]: one per element of a law with modes.
            pub const BYTES: usize = offset(&BYTES, LAWS);

            /// Each element in the mode of the machine at rest ([`Law::REST`]).
            pub const REST: Modes = Modes { $($(#[cfg($on)])? $field: [<$law as Law>::REST; $count],)* };
        }

        impl Motion {
            /// What each law reads of the coordinates `y`.
            #[inline]
            pub fn of(model: &Model, y: &Coordinates) -> Motion {
                Motion { $($(#[cfg($on)])? $field: <$law as Law>::relation(model, y),)* }
            }
        }

        impl Losses {
            /// The accounts of the state `y`.
            pub fn of(y: &[f64]) -> Losses {
                Losses { $($(#[cfg($on)])? $field: y[<$law as Member>::ACCOUNT],)* }
            }

            /// Their sum, in the list's order.
            pub fn total(&self) -> f64 {
                let mut total = 0.0;
                $($(#[cfg($on)])? { total += self.$field; })*
                total
            }
        }

        /// Does `each` for every law of the machine, in the list's order.
        #[inline(always)]
        pub fn each_law(each: &mut impl EachLaw) {
            $($(#[cfg($on)])? each.law::<$law>();)*
        }

        /// Does `each` for every law of the machine from the last to the first: the order in
        /// which the body's loads are summed.
        #[inline(always)]
        pub fn each_law_from_last(each: &mut impl EachLaw) {
            reversed!(each [$(($($on)?) $law;)*] []);
        }
    };
}

/// `each.law::<L>()` for the laws of a list from the last to the first.
macro_rules! reversed {
    ($each:ident [] [$(($($on:meta)?) $law:ty;)*]) => { $($(#[cfg($on)])? $each.law::<$law>();)* };
    ($each:ident [($($on:meta)?) $first:ty; $($rest:tt)*] [$($done:tt)*]) => {
        reversed!($each [$($rest)*] [($($on)?) $first; $($done)*])
    };
}

machine_laws! {
    /// `contact[contact(j, c)]`: column j, level c (c = 0 is the sieve under layer 1).
    contact: Contact = CONTACTS;
    /// `friction[c]`: interface under layer c + 1.
    friction: Friction = LAYERS;
    rope: RopeMode = 2;
    bearing: Bearing = 1;
    #[cfg(feature = "damper")] damper: crate::laws::damper::Damper = 1;
}

pub use crate::laws::contact;

impl Modes {
    /// The modes of the machine at rest: contacts stuck, friction sticking, ropes held taut.
    pub fn rest() -> Self {
        Modes::REST
    }

    pub fn bearing(&self) -> Bearing {
        self.bearing[0]
    }

    /// Marks the switching functions of the modes that forces bound (stuck contacts, sticking
    /// interfaces, held ropes, a held bearing); the others depend on the motion alone.
    pub fn mark_bounded_by_force(&self, mask: &mut [bool; NG]) {
        struct Mark<'a>(&'a Modes, &'a mut [bool; NG]);
        impl EachLaw for Mark<'_> {
            fn law<L: Member>(&mut self) {
                for (k, mode) in L::of(self.0).iter().enumerate() {
                    mode.bounded_by_force(&mut self.1[L::functions(k)]);
                }
            }
        }
        each_law(&mut Mark(self, mask));
    }

    pub fn to_bytes(&self) -> [u8; Self::BYTES] {
        struct Write<'a>(&'a Modes, [u8; Modes::BYTES]);
        impl EachLaw for Write<'_> {
            fn law<L: Member>(&mut self) {
                if L::FUNCTIONS > 0 {
                    for (k, mode) in L::of(self.0).iter().enumerate() {
                        self.1[L::BYTE + k] = mode.code();
                    }
                }
            }
        }
        let mut write = Write(self, [0; Self::BYTES]);
        each_law(&mut write);
        write.1
    }

    /// The inverse of [`Modes::to_bytes`]; `None` for a byte that names no mode.
    pub fn from_bytes(b: &[u8; Self::BYTES]) -> Option<Self> {
        struct Read<'a>(&'a [u8; Modes::BYTES], Modes, bool);
        impl EachLaw for Read<'_> {
            fn law<L: Member>(&mut self) {
                if L::FUNCTIONS == 0 {
                    return;
                }
                for (k, mode) in L::of_mut(&mut self.1).iter_mut().enumerate() {
                    match L::from_code(self.0[L::BYTE + k]) {
                        Some(m) => *mode = m,
                        None => self.2 = false,
                    }
                }
            }
        }
        let mut read = Read(b, Modes::REST, true);
        each_law(&mut read);
        read.2.then_some(read.1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bytes_round_trip_and_reject_unknown_modes() {
        let mut m = Modes::rest();
        m.contact[contact(2, 1)] = Contact::Restoring;
        m.friction[3] = Friction::SlipNegative;
        m.rope[1] = RopeMode { branch: Rope::Unloading, taut: false };
        m.bearing[0] = Bearing::Held;
        let b = m.to_bytes();
        assert_eq!(Modes::from_bytes(&b), Some(m));
        for (k, bad) in [(0, 7), (CONTACTS, 3), (CONTACTS + LAYERS, 6), (Modes::BYTES - 1, 3)] {
            let mut wrong = b;
            wrong[k] = bad;
            assert_eq!(Modes::from_bytes(&wrong), None, "byte {k} = {bad}");
        }
    }

    #[test]
    fn the_laws_are_placed_one_after_another() {
        assert_eq!((Contact::AT, Friction::AT, RopeMode::AT, Bearing::AT, NG), (0, 32, 40, 46, 48));
        assert_eq!((Contact::BYTE, Friction::BYTE, RopeMode::BYTE, Bearing::BYTE), (0, 16, 20, 22));
        assert_eq!(Modes::BYTES, 23);
    }
}
