//! Optional actuator realism: first-order motor lag and a wheel acceleration
//! limit.

use crate::error::{Error, tri};
use crate::float::Float;
use crate::kinematics::WheelSpeeds;

/// The speed response of both wheel motors (configuration).
///
/// Each wheel follows its command as a first-order lag with time constant τ,
/// then its change per step is limited to ±`max_accel_radps2`·dt.
/// τ = 0 means no lag; `max_accel_radps2` = +∞ means no acceleration limit.
///
/// ```
/// use diffdrive::{MotorModel, Motors, WheelSpeeds};
/// const MOTOR: MotorModel<f32> = MotorModel::<f32>::new(0.1, f32::INFINITY);
/// let mut motors = Motors::new(MOTOR);
/// let actual = motors.step(WheelSpeeds::new(10.0, 10.0), 0.1);
/// // One time constant: 1 − e⁻¹ of the way.
/// assert!((actual.right_radps - 6.321_206).abs() < 1e-5);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct MotorModel<T> {
    time_constant_s: T,
    max_accel_radps2: T,
}

macro_rules! motor_ctors {
    ($t:ty, $c:ident, $zero:expr, $inf:expr) => {
        impl MotorModel<$t> {
            /// A motor that follows its command at once.
            pub const IDEAL: Self = Self {
                time_constant_s: $zero,
                max_accel_radps2: $inf,
            };

            /// Validates the model: `time_constant_s` finite and ≥ 0,
            /// `max_accel_radps2` > 0 (+∞ allowed).
            ///
            /// # Errors
            /// [`Error::NonFinite`], [`Error::Negative`] or [`Error::NonPositive`]
            /// naming `"time_constant_s"` or `"max_accel_radps2"`.
            pub const fn try_new(time_constant_s: $t, max_accel_radps2: $t) -> Result<Self, Error> {
                let time_constant_s = tri!(crate::error::$c::non_negative(
                    time_constant_s,
                    "time_constant_s"
                ));
                let max_accel_radps2 = tri!(crate::error::$c::positive_or_inf(
                    max_accel_radps2,
                    "max_accel_radps2"
                ));
                Ok(Self {
                    time_constant_s,
                    max_accel_radps2,
                })
            }
        }
        crate::error::checked_new!(MotorModel<$t> as "MotorModel" { time_constant_s, max_accel_radps2 });
    };
}
motor_ctors!(f32, f32, 0.0, f32::INFINITY);
motor_ctors!(f64, f64, 0.0, f64::INFINITY);
#[cfg(feature = "fixed")]
motor_ctors!(
    fuzzy_core::Q16,
    q16,
    fuzzy_core::Q16::ZERO,
    fuzzy_core::Q16::MAX
);

impl<T: Copy> MotorModel<T> {
    /// Time constant τ of the lag, s (0: none).
    pub const fn time_constant_s(&self) -> T {
        self.time_constant_s
    }
    /// Largest |dω/dt| of each wheel, rad/s² (+∞: none).
    pub const fn max_accel_radps2(&self) -> T {
        self.max_accel_radps2
    }
}

/// The state of both wheel motors: their actual speeds. (Equal when model and speeds are: the
/// kept lag weight is not compared.)
#[derive(Clone, Copy, Debug)]
pub struct Motors<T> {
    model: MotorModel<T>,
    speeds: WheelSpeeds<T>,
    /// The last step's length and its lag weight 1 − e^(−dt/τ): steps of one length (a
    /// control period) need the exponential once (dearer than the rest of a step in `Q16` on a
    /// core without an FPU).
    lag: (T, T),
}

impl<T: PartialEq> PartialEq for Motors<T> {
    fn eq(&self, other: &Self) -> bool {
        self.model == other.model && self.speeds == other.speeds
    }
}

impl<T: Float> Motors<T> {
    /// Motors at rest.
    pub fn new(model: MotorModel<T>) -> Self {
        Self {
            model,
            speeds: WheelSpeeds::ZERO,
            lag: (T::ZERO, T::ZERO),
        }
    }

    /// The model.
    pub fn model(&self) -> &MotorModel<T> {
        &self.model
    }

    /// The actual wheel speeds now.
    pub fn speeds(&self) -> WheelSpeeds<T> {
        self.speeds
    }

    /// Sets the actual speeds (e.g. a start already moving). Non-finite values
    /// are refused and leave the state unchanged.
    pub fn set_speeds(&mut self, speeds: WheelSpeeds<T>) {
        if speeds.is_finite() {
            self.speeds = speeds;
        }
    }

    /// Advances both motors by `dt_s` towards `command` and returns the actual
    /// speeds at the end of the step.
    ///
    /// The lag is discretised exactly for a command held over the step
    /// (ω += (u − ω)(1 − e^(−dt/τ))), so it is stable for any dt; the
    /// acceleration limit is applied after it.
    ///
    /// Never panics, never returns NaN: if `dt_s` is NaN, infinite, zero or
    /// negative the state is unchanged; a NaN or infinite command on either
    /// wheel is a fault and commands zero on both (the motors slow down at their
    /// own rate).
    pub fn step(&mut self, command: WheelSpeeds<T>, dt_s: T) -> WheelSpeeds<T> {
        if !(dt_s > T::ZERO && dt_s.is_finite()) {
            return self.speeds;
        }
        let command = if command.is_finite() {
            command
        } else {
            WheelSpeeds::ZERO
        };
        let tau = self.model.time_constant_s;
        // Weight of the command and of the old speed; they add up to 1.
        let (a, b) = if tau > T::ZERO {
            // The same bits as computing it afresh (dt_s > 0, so never the initial 0).
            let a = if self.lag.0 == dt_s {
                self.lag.1
            } else {
                let a = -(-(dt_s / tau)).exp_m1();
                self.lag = (dt_s, a);
                a
            };
            (a, T::ONE - a)
        } else {
            (T::ONE, T::ZERO)
        };
        let max_step = self.model.max_accel_radps2 * dt_s;
        let wheel = |now: T, u: T| {
            let target = now * b + u * a;
            let next = now + (target - now).clamp_abs(max_step);
            if next.is_finite() { next } else { target }
        };
        self.speeds = WheelSpeeds::new(
            wheel(self.speeds.right_radps, command.right_radps),
            wheel(self.speeds.left_radps, command.left_radps),
        );
        self.speeds
    }
}

#[cfg(all(test, feature = "libm"))]
#[expect(clippy::float_cmp, reason = "these tests check exact results")]
mod tests {
    use super::*;

    #[test]
    fn ideal_follows_at_once() {
        let mut m = Motors::new(MotorModel::<f64>::IDEAL);
        let c = WheelSpeeds::new(3.0, -4.0);
        assert_eq!(m.step(c, 0.01), c);
    }

    #[test]
    fn lag_is_exact_and_independent_of_the_step_split() {
        let model = MotorModel::<f64>::new(0.2, f64::INFINITY);
        let c = WheelSpeeds::new(1.0, -2.0);
        let mut one = Motors::new(model);
        let a = one.step(c, 0.4);
        let mut many = Motors::new(model);
        let mut b = WheelSpeeds::ZERO;
        for _ in 0..400 {
            b = many.step(c, 0.001);
        }
        let expect = 1.0 - libm::exp(-2.0);
        assert!((a.right_radps - expect).abs() < 1e-15);
        assert!((b.right_radps - expect).abs() < 1e-12);
        assert!((b.left_radps + 2.0 * expect).abs() < 1e-12);
    }

    #[test]
    fn acceleration_is_limited() {
        let mut m = Motors::new(MotorModel::<f32>::new(0.0, 5.0));
        let v = m.step(WheelSpeeds::new(10.0, -10.0), 0.1);
        assert_eq!(v, WheelSpeeds::new(0.5, -0.5));
        for _ in 0..30 {
            m.step(WheelSpeeds::new(10.0, -10.0), 0.1);
        }
        assert_eq!(m.speeds(), WheelSpeeds::new(10.0, -10.0));
    }

    #[test]
    fn bad_inputs() {
        assert_eq!(
            MotorModel::<f64>::try_new(-1.0, 1.0),
            Err(Error::Negative("time_constant_s"))
        );
        assert_eq!(
            MotorModel::<f64>::try_new(0.1, 0.0),
            Err(Error::NonPositive("max_accel_radps2"))
        );
        assert_eq!(
            MotorModel::<f64>::try_new(0.1, f64::NAN),
            Err(Error::NonFinite("max_accel_radps2"))
        );
        let mut m = Motors::new(MotorModel::<f64>::new(0.1, 100.0));
        m.set_speeds(WheelSpeeds::new(5.0, 5.0));
        for dt in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(
                m.step(WheelSpeeds::new(1.0, 1.0), dt),
                WheelSpeeds::new(5.0, 5.0)
            );
        }
        let v = m.step(WheelSpeeds::new(f64::NAN, 1.0), 0.1);
        assert!(v.right_radps < 5.0 && v.left_radps < 5.0 && v.is_finite());
        m.set_speeds(WheelSpeeds::new(f64::NAN, 0.0));
        assert!(m.speeds().is_finite());
        let mut m = Motors::new(MotorModel::<f64>::new(1e-300, f64::INFINITY));
        assert_eq!(
            m.step(WheelSpeeds::new(f64::MAX, -f64::MAX), 1.0)
                .right_radps,
            f64::MAX
        );
    }
}
