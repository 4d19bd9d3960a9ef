//! The facade's configuration error: which parameter, and what it must satisfy.

use core::fmt;

use diffdrive::Float;

/// A rejected configuration value: of a [`Robot`](crate::scenario::Robot), a
/// [`Scenario`](crate::scenario::Scenario), a
/// [`NavigatorConfig`](crate::navigator::NavigatorConfig), a [baseline](crate::baselines)
/// controller's gains or a [`Drive`](crate::motor_driver::Drive).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum ConfigError {
    /// `parameter` does not satisfy `requirement`.
    Invalid {
        /// The field or gain, as spelled in the code.
        parameter: &'static str,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// The disturbance configuration was rejected.
    Disturbance(diffdrive::Error),
}

impl ConfigError {
    pub(crate) const fn invalid(parameter: &'static str, requirement: &'static str) -> Self {
        Self::Invalid {
            parameter,
            requirement,
        }
    }

    /// The name of the rejected parameter, as spelled in the code.
    #[must_use]
    pub const fn parameter(&self) -> &'static str {
        match self {
            Self::Invalid { parameter, .. } => parameter,
            Self::Disturbance(e) => e.parameter(),
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ConfigError::Invalid {
                parameter,
                requirement,
            } => {
                write!(f, "`{parameter}` must satisfy: {requirement}")
            }
            ConfigError::Disturbance(e) => write!(f, "disturbance: {e}"),
        }
    }
}

impl core::error::Error for ConfigError {
    fn source(&self) -> Option<&(dyn core::error::Error + 'static)> {
        match self {
            Self::Invalid { .. } => None,
            Self::Disturbance(e) => Some(e),
        }
    }
}

/// `Ok(())` if `ok`, else [`ConfigError::Invalid`].
pub(crate) fn check(
    ok: bool,
    parameter: &'static str,
    requirement: &'static str,
) -> Result<(), ConfigError> {
    if ok {
        Ok(())
    } else {
        Err(ConfigError::invalid(parameter, requirement))
    }
}

/// Finite and > 0.
pub(crate) fn positive<T: Float>(x: T) -> bool {
    x.is_finite() && x > T::ZERO
}

/// Finite and ≥ 0.
pub(crate) fn non_negative<T: Float>(x: T) -> bool {
    x.is_finite() && x >= T::ZERO
}

/// Whether a run's clock, counted as the loops count it (`k` control periods of `period_s`:
/// `T::from_i32(k) · period_s`), reaches `end_s`: at most 2³¹ − 1 periods, and within the
/// number type's range (`Q16` saturates at 32,768: 327 s at 10 ms).
pub(crate) fn clock_reaches<T: Float>(end_s: T, period_s: T) -> bool {
    let periods = end_s / period_s;
    let n = periods.to_i32().saturating_add(2);
    periods <= T::from_i32(i32::MAX) && T::from_i32(n) * period_s >= end_s
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use std::string::ToString;

    #[test]
    fn names_the_parameter() {
        let e = ConfigError::invalid("gain", "in (0, 1]");
        assert_eq!(e.parameter(), "gain");
        assert_eq!(e.to_string(), "`gain` must satisfy: in (0, 1]");
        let e = ConfigError::Disturbance(diffdrive::Error::Negative("wheel_noise"));
        assert_eq!(e.parameter(), "wheel_noise");
        assert!(core::error::Error::source(&e).is_some());
    }
}
