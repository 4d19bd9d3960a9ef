//! The configuration error and the `const` checks behind every constructor.

use core::fmt;

/// A configuration value was rejected; the payload names the parameter.
///
/// Returned by the `try_new` constructors (and, as a compile error, from the
/// `const fn new` ones when used in a `const`). The per-step methods never fail.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Error {
    /// The parameter is NaN or infinite.
    NonFinite(&'static str),
    /// The parameter is zero or negative but must be greater than zero.
    NonPositive(&'static str),
    /// The parameter is negative but must be zero or more.
    Negative(&'static str),
    /// The parameter is zero but must not be.
    Zero(&'static str),
    /// The parameter is beyond what the number type can represent well enough (for example
    /// more encoder ticks per radian than `Q16` holds).
    OutOfRange(&'static str),
}

impl Error {
    /// The name of the rejected parameter, as spelled in the constructor.
    #[must_use]
    pub const fn parameter(&self) -> &'static str {
        match *self {
            Error::NonFinite(p)
            | Error::NonPositive(p)
            | Error::Negative(p)
            | Error::Zero(p)
            | Error::OutOfRange(p) => p,
        }
    }

    /// Panics naming the parameter; usable in `const` context.
    #[track_caller]
    pub(crate) const fn panic(self) -> ! {
        // A const panic can print one `&str` only: the parameter's name.
        panic!("{}", self.parameter())
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite(p) => write!(f, "`{p}` must be finite (not NaN or infinite)"),
            Error::NonPositive(p) => write!(f, "`{p}` must be greater than zero"),
            Error::Negative(p) => write!(f, "`{p}` must not be negative"),
            Error::Zero(p) => write!(f, "`{p}` must not be zero"),
            Error::OutOfRange(p) => write!(f, "`{p}` is beyond what the number type represents"),
        }
    }
}

impl core::error::Error for Error {}

/// `match`-based `?` for `const fn` (the `?` operator is not const).
macro_rules! tri {
    ($e:expr) => {
        match $e {
            Ok(v) => v,
            Err(e) => return Err(e),
        }
    };
}
pub(crate) use tri;

/// For a type `$ty<$t>` whose `try_new(fields…)` validates its fields: `new`, the same for
/// `const` items, and with `serde` a `Deserialize` that reads the fields and passes them through
/// `try_new` (deserialising cannot bypass validation; unknown fields are an error).
macro_rules! checked_new {
    ($ty:ident<$t:ty> as $name:literal { $($field:ident),+ }) => {
        impl $ty<$t> {
            /// As [`try_new`](Self::try_new), for `const` items.
            ///
            /// # Panics
            /// If a value is invalid, naming the parameter; in a `const` this is a compile
            /// error.
            #[track_caller]
            pub const fn new($($field: $t),+) -> Self {
                match Self::try_new($($field),+) {
                    Ok(v) => v,
                    Err(e) => e.panic(),
                }
            }
        }
        #[cfg(feature = "serde")]
        impl<'de> serde::Deserialize<'de> for $ty<$t> {
            fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
                #[derive(serde::Deserialize)]
                #[serde(rename = $name, deny_unknown_fields)]
                struct Fields {
                    $($field: $t),+
                }
                let raw = <Fields as serde::Deserialize>::deserialize(deserializer)?;
                Self::try_new($(raw.$field),+).map_err(serde::de::Error::custom)
            }
        }
    };
}
pub(crate) use checked_new;

/// The same `const` checks for `f32` and `f64`.
macro_rules! checks {
    ($m:ident, $t:ty) => {
        pub(crate) mod $m {
            use super::Error;

            /// Finite.
            pub(crate) const fn finite(x: $t, name: &'static str) -> Result<$t, Error> {
                if x.is_finite() {
                    Ok(x)
                } else {
                    Err(Error::NonFinite(name))
                }
            }
            /// Finite and > 0.
            pub(crate) const fn positive(x: $t, name: &'static str) -> Result<$t, Error> {
                match finite(x, name) {
                    Ok(x) if x > 0.0 => Ok(x),
                    Ok(_) => Err(Error::NonPositive(name)),
                    Err(e) => Err(e),
                }
            }
            /// Finite and ≥ 0.
            pub(crate) const fn non_negative(x: $t, name: &'static str) -> Result<$t, Error> {
                match finite(x, name) {
                    Ok(x) if x >= 0.0 => Ok(x),
                    Ok(_) => Err(Error::Negative(name)),
                    Err(e) => Err(e),
                }
            }
            /// > 0, +∞ allowed (meaning "no limit").
            pub(crate) const fn positive_or_inf(x: $t, name: &'static str) -> Result<$t, Error> {
                if x == <$t>::INFINITY {
                    Ok(x)
                } else {
                    positive(x, name)
                }
            }
        }
    };
}
checks!(f32, f32);
checks!(f64, f64);

/// The same checks for `Q16` (`fuzzy_core::Q16`), which is always finite; `Q16::MAX` is its
/// "+∞" ([`Float::INFINITY`](crate::Float::INFINITY)).
#[cfg(feature = "fixed")]
pub(crate) mod q16 {
    use super::Error;
    use fuzzy_core::Q16;

    /// > 0.
    pub(crate) const fn positive(x: Q16, name: &'static str) -> Result<Q16, Error> {
        if x.to_bits() > 0 {
            Ok(x)
        } else {
            Err(Error::NonPositive(name))
        }
    }
    /// ≥ 0.
    pub(crate) const fn non_negative(x: Q16, name: &'static str) -> Result<Q16, Error> {
        if x.to_bits() >= 0 {
            Ok(x)
        } else {
            Err(Error::Negative(name))
        }
    }
    /// > 0 (`Q16::MAX` included: "no limit").
    pub(crate) const fn positive_or_inf(x: Q16, name: &'static str) -> Result<Q16, Error> {
        positive(x, name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_names_the_parameter() {
        extern crate std;
        use std::string::ToString;
        let e = Error::NonPositive("wheel_radius_m");
        assert_eq!(e.parameter(), "wheel_radius_m");
        assert!(e.to_string().contains("wheel_radius_m"));
        assert!(Error::NonFinite("dt_s").to_string().contains("finite"));
        assert!(Error::Negative("tau_s").to_string().contains("negative"));
    }

    #[test]
    fn checks_classify() {
        assert_eq!(f64::positive(1.0, "a"), Ok(1.0));
        assert_eq!(f64::positive(0.0, "a"), Err(Error::NonPositive("a")));
        assert_eq!(f64::positive(f64::NAN, "a"), Err(Error::NonFinite("a")));
        assert_eq!(f32::non_negative(-0.0, "b"), Ok(-0.0));
        assert_eq!(f32::non_negative(-1.0, "b"), Err(Error::Negative("b")));
        assert_eq!(f32::positive_or_inf(f32::INFINITY, "c"), Ok(f32::INFINITY));
        assert_eq!(
            f32::positive_or_inf(f32::NEG_INFINITY, "c"),
            Err(Error::NonFinite("c"))
        );
    }
}
