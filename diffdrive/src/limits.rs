//! Wheel-speed limits with an explicit saturation policy.

use crate::error::{Error, tri};
use crate::float::Float;
use crate::kinematics::WheelSpeeds;

/// How [`WheelLimits::saturate`] brings a command that is too fast within the
/// limit. Commands within the limit pass unchanged whatever the policy.
///
/// Write s = (ωr + ωl)/2 for the common (forward) part and δ = (ωr − ωl)/2 for
/// the differential (turning) part, so ω = 2rδ/d and v = rs.
///
/// **Beware [`ClipEach`](Saturation::ClipEach) with a proportional go-to-goal
/// controller** (ωr,l = k_D·D ± k_θ·α): far from the goal both commands exceed
/// the limit, both wheels clip to the same maximum, δ becomes 0 and the robot
/// stops turning. It drives straight on in whatever direction it faces; if that
/// is away from the goal, D grows and the controller never recovers.
/// [`ScaleBoth`](Saturation::ScaleBoth) and
/// [`TurnPriority`](Saturation::TurnPriority) keep it turning.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Saturation {
    /// Clip each wheel to ±max on its own. Simple, what a motor driver does;
    /// changes the curvature and can remove the turn entirely (see above).
    ClipEach,
    /// Scale both wheels by the same factor so the faster one is at ±max.
    /// Keeps the ratio ωr/ωl, hence the curvature ω/v: the robot follows the
    /// same path, only slower.
    #[default]
    ScaleBoth,
    /// Keep the turn: clip δ to ±max, then reduce s as far as needed so both
    /// wheels fit. Turning is served first, forward speed gets what is left.
    TurnPriority,
}

/// Symmetric wheel-speed limit: |ω| ≤ `max_radps` on each wheel.
///
/// ```
/// use diffdrive::{Saturation, WheelLimits, WheelSpeeds};
/// const LIMITS: WheelLimits<f64> = WheelLimits::<f64>::new(10.0);
/// let cmd = WheelSpeeds::new(20.0, 10.0);
/// assert_eq!(LIMITS.saturate(cmd, Saturation::ClipEach), WheelSpeeds::new(10.0, 10.0));
/// assert_eq!(LIMITS.saturate(cmd, Saturation::ScaleBoth), WheelSpeeds::new(10.0, 5.0));
/// assert_eq!(LIMITS.saturate(cmd, Saturation::TurnPriority), WheelSpeeds::new(10.0, 0.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct WheelLimits<T> {
    max_radps: T,
}

macro_rules! limits_ctors {
    ($t:ty, $c:ident) => {
        impl WheelLimits<$t> {
            /// Validates the limit: finite and greater than zero.
            ///
            /// # Errors
            /// [`Error::NonFinite`] or [`Error::NonPositive`] naming `"max_radps"`.
            pub const fn try_new(max_radps: $t) -> Result<Self, Error> {
                let max_radps = tri!(crate::error::$c::positive(max_radps, "max_radps"));
                Ok(Self { max_radps })
            }
        }
        crate::error::checked_new!(WheelLimits<$t> as "WheelLimits" { max_radps });
    };
}
limits_ctors!(f32, f32);
limits_ctors!(f64, f64);
#[cfg(feature = "fixed")]
limits_ctors!(fuzzy_core::Q16, q16);

impl<T: Copy> WheelLimits<T> {
    /// The limit on |ω| of each wheel, rad/s.
    pub const fn max_radps(&self) -> T {
        self.max_radps
    }
}

impl<T: Float> WheelLimits<T> {
    /// Brings `command` within ±max on both wheels using `policy`.
    ///
    /// Never panics, never returns NaN: a NaN or infinite command on either
    /// wheel is a fault and gives zero on both (stop).
    #[must_use]
    pub fn saturate(&self, command: WheelSpeeds<T>, policy: Saturation) -> WheelSpeeds<T> {
        let m = self.max_radps;
        if !command.is_finite() {
            return WheelSpeeds::ZERO;
        }
        let (r, l) = (command.right_radps, command.left_radps);
        if r.abs() <= m && l.abs() <= m {
            return command;
        }
        let (r, l) = match policy {
            Saturation::ClipEach => (r, l),
            Saturation::ScaleBoth => {
                let k = m / r.abs().max_of(l.abs());
                (r * k, l * k)
            }
            Saturation::TurnPriority => {
                // Halve before adding: no overflow for any finite input.
                let s = r.half() + l.half();
                let delta = (r.half() - l.half()).clamp_abs(m);
                let s = s.clamp_abs(m - delta.abs());
                (s + delta, s - delta)
            }
        };
        // The final clip only removes rounding for the scaling policies.
        WheelSpeeds::new(r.clamp_abs(m), l.clamp_abs(m))
    }
}

#[cfg(all(test, feature = "libm"))]
#[expect(clippy::float_cmp, reason = "these tests check exact results")]
mod tests {
    use super::*;

    const L: WheelLimits<f64> = WheelLimits::<f64>::new(10.0);
    const ALL: [Saturation; 3] = [
        Saturation::ClipEach,
        Saturation::ScaleBoth,
        Saturation::TurnPriority,
    ];

    #[test]
    fn within_limits_passes_unchanged() {
        let c = WheelSpeeds::new(9.99, -10.0);
        for p in ALL {
            assert_eq!(L.saturate(c, p), c);
        }
    }

    #[test]
    fn rejects_bad_limits() {
        assert_eq!(
            WheelLimits::<f32>::try_new(0.0),
            Err(Error::NonPositive("max_radps"))
        );
        assert_eq!(
            WheelLimits::<f64>::try_new(f64::NAN),
            Err(Error::NonFinite("max_radps"))
        );
    }

    #[test]
    fn non_finite_commands_stop() {
        for p in ALL {
            for c in [
                WheelSpeeds::new(f64::NAN, 1.0),
                WheelSpeeds::new(1.0, f64::INFINITY),
                WheelSpeeds::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
            ] {
                assert_eq!(L.saturate(c, p), WheelSpeeds::ZERO);
            }
        }
    }

    #[test]
    fn clip_each_removes_the_turn_the_others_keep_it() {
        // A proportional controller far from the goal: both wheels way over.
        let c = WheelSpeeds::new(60.0, 40.0);
        let clip = L.saturate(c, Saturation::ClipEach);
        assert_eq!(clip.right_radps, clip.left_radps, "no turn left");
        let scale = L.saturate(c, Saturation::ScaleBoth);
        assert!(
            (scale.right_radps / scale.left_radps - 1.5).abs() < 1e-12,
            "curvature kept"
        );
        let turn = L.saturate(c, Saturation::TurnPriority);
        assert!(
            (turn.right_radps - turn.left_radps - 20.0).abs() < 1e-12,
            "full turn kept"
        );
        assert_eq!(turn, WheelSpeeds::new(10.0, -10.0));
    }

    #[test]
    fn turn_priority_clips_a_too_large_turn_to_a_spin() {
        let c = WheelSpeeds::new(25.0, -35.0);
        assert_eq!(
            L.saturate(c, Saturation::TurnPriority),
            WheelSpeeds::new(10.0, -10.0)
        );
        let c = WheelSpeeds::new(14.0, 2.0); // s = 8, δ = 6 → s limited to 4
        assert_eq!(
            L.saturate(c, Saturation::TurnPriority),
            WheelSpeeds::new(10.0, -2.0)
        );
    }

    /// The sum's sign decides which way the mean speed gives (its size is clipped away), so
    /// these are cases where a wrong sum would change the sign.
    #[test]
    fn turn_priority_keeps_the_sign_of_the_mean_speed() {
        for (r, l, expected) in [
            (-7.0, 11.0, (-8.0, 10.0)),
            (-4.0, 13.0, (-7.0, 10.0)),
            (12.0, -4.0, (10.0, -6.0)),
            (11.0, -7.0, (10.0, -8.0)),
            (13.0, -4.0, (10.0, -7.0)),
        ] {
            let s = L.saturate(WheelSpeeds::new(r, l), Saturation::TurnPriority);
            assert_eq!((s.right_radps, s.left_radps), expected, "({r}, {l})");
        }
    }

    #[test]
    fn huge_finite_commands_do_not_overflow() {
        let c = WheelSpeeds::new(f64::MAX, f64::MAX);
        for p in ALL {
            let s = L.saturate(c, p);
            assert!(s.is_finite() && s.right_radps.abs() <= 10.0 && s.left_radps.abs() <= 10.0);
        }
    }
}
