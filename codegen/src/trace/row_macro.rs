//! The grammar of a row of [`super::table`]: `functions!` turns the rows
//! into [`super::Function`] and the table of [`super::Spec`]s, and
//! `available!` gives a row that does not say its `available` the
//! fixed-base test ([`super::shapes::fixed_base`]).

/// A row's `available`, [`fixed_base`] when the row does not say.
macro_rules! available {
    () => {
        fixed_base
    };
    ($f:expr) => {
        $f
    };
}

macro_rules! functions {
    ($(
        $variant:ident {
            name: $name:literal,
            args: [$($arg:ident),+],
            shape: $shape:expr,
            default: $default:literal,
            $(inverts_mass_matrix: $inverts:literal,)?
            $(batch: $batch:literal,)?
            $(available: $available:expr,)?
            recursion: $recursion:expr,
            $(alternative: $alternative:expr,)?
            doc: $doc:literal $(,)?
        }
    )*) => {
        /// The functions kanegen generates, one per row of `trace::SPECS`.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Function {
            $(
                #[doc = concat!("`", $name, "(", stringify!($($arg),+), ")`: ", $doc)]
                #[doc = ""]
                #[doc = concat!("In the default set [`Function::ALL`]: `", stringify!($default), "`.")]
                $variant,
            )*
        }

        pub(super) const TABLE: [Spec; [$(stringify!($variant)),*].len()] = [$(
            Spec {
                function: Function::$variant,
                name: $name,
                args: &[$(stringify!($arg)),+],
                shape: $shape,
                doc: $doc,
                recursion: $recursion,
                alternatives: &[$($alternative)?],
                reference: $recursion,
                default: $default,
                inverts_mass_matrix: false $(|| $inverts)?,
                batch: false $(|| $batch)?,
                available: available!($($available)?),
            },
        )*];
    };
}
