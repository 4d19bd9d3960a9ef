//! Wheel encoders and encoder odometry: what firmware actually measures.
//!
//! [`Encoders`] is the sensor in a simulation: it turns the true wheel rotation
//! into quantised tick counts. [`Odometry`] is the firmware side: it reads only
//! tick counts and integrates the pose from them.

use crate::error::Error;
use crate::float::Float;
use crate::kinematics::{Geometry, Integrator, Pose, WheelSpeeds};

/// Tick counters of both wheels, as a firmware reads them from its timers.
///
/// 32-bit counters that wrap around; [`Odometry`] takes wrapping differences,
/// so it is right as long as fewer than 2³¹ ticks pass between two reads.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Ticks {
    /// Right wheel, ticks (forward counts up).
    pub right: i32,
    /// Left wheel, ticks (forward counts up).
    pub left: i32,
}

/// The encoders' scale for `ticks_per_rev` counts per turn, in the form the number type holds
/// precisely (`Sealed::tick_scale`: 2π/N in floating point, N/2π in `Q16`).
fn tick_scale<T: Float>(ticks_per_rev: u32) -> Result<T, Error> {
    if ticks_per_rev == 0 {
        return Err(Error::NonPositive("ticks_per_rev"));
    }
    T::tick_scale(ticks_per_rev).ok_or(Error::OutOfRange("ticks_per_rev"))
}

/// Most ticks one [`Encoders::turn`] call can add on a wheel (2³⁰).
const MAX_TICKS_PER_TURN: f32 = 1_073_741_824.0;

/// A pair of incremental wheel encoders (the sensor).
///
/// The count is ⌊φ / (2π/N)⌋ of the true wheel angle φ since start: the exact
/// integer count plus a fractional tick kept separately, so precision does not
/// decay as the angle grows.
///
/// ```
/// use diffdrive::{Encoders, WheelSpeeds};
/// let mut enc = Encoders::<f64>::try_new(1024).unwrap();
/// // Half a turn forward on the right, a quarter back on the left.
/// enc.turn(WheelSpeeds::new(core::f64::consts::PI, -core::f64::consts::FRAC_PI_2), 1.0);
/// assert_eq!((enc.ticks().right, enc.ticks().left), (512, -256));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Encoders<T> {
    /// [`tick_scale`].
    scale: T,
    ticks: Ticks,
    fraction: WheelSpeeds<T>,
}

impl<T: Float> Encoders<T> {
    /// Encoders with `ticks_per_rev` counts per wheel revolution (after any
    /// quadrature multiplication), counters at 0.
    ///
    /// # Errors
    /// [`Error::NonPositive`]`("ticks_per_rev")` for 0, [`Error::OutOfRange`] for more
    /// ticks per radian than the number type holds (`Q16`: N above 205,887).
    pub fn try_new(ticks_per_rev: u32) -> Result<Self, Error> {
        Ok(Self {
            scale: tick_scale(ticks_per_rev)?,
            ticks: Ticks::default(),
            fraction: WheelSpeeds::ZERO,
        })
    }

    /// Wheel angle per tick, 2π/N rad.
    pub fn rad_per_tick(&self) -> T {
        T::rad_per_tick(self.scale)
    }

    /// The counters now.
    pub fn ticks(&self) -> Ticks {
        self.ticks
    }

    /// The wheels turn at `wheels` for `dt_s`: the counters follow.
    ///
    /// Never panics: a NaN, infinite, zero or negative `dt_s`, or a non-finite
    /// wheel speed, leaves the counters unchanged. At most 2³⁰ ticks per wheel
    /// and call are counted.
    pub fn turn(&mut self, wheels: WheelSpeeds<T>, dt_s: T) {
        if !(dt_s > T::ZERO && dt_s.is_finite() && wheels.is_finite()) {
            return;
        }
        let limit = T::from_f32(MAX_TICKS_PER_TURN);
        let wheel = |count: &mut i32, fraction: &mut T, radps: T| {
            let total = *fraction + T::rad_to_ticks(radps * dt_s, self.scale).clamp_abs(limit);
            let whole = total.floor();
            *fraction = total - whole;
            *count = count.wrapping_add(whole.to_i32());
        };
        wheel(
            &mut self.ticks.right,
            &mut self.fraction.right_radps,
            wheels.right_radps,
        );
        wheel(
            &mut self.ticks.left,
            &mut self.fraction.left_radps,
            wheels.left_radps,
        );
    }
}

/// Encoder odometry (the firmware side): integrates the pose from tick counts
/// only, with the exact arc of each interval between two reads.
///
/// It cannot see slip (the pose-rate process noise) and quantises the wheel
/// angle to 2π/N, so it drifts from the true pose like real odometry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Odometry<T> {
    geometry: Geometry<T>,
    /// [`tick_scale`].
    scale: T,
    last: Ticks,
    pose: Pose<T>,
}

impl<T: Float> Odometry<T> {
    /// Odometry starting at `pose` with the counters reading `ticks`.
    ///
    /// # Errors
    /// As [`Encoders::try_new`].
    pub fn try_new(
        geometry: Geometry<T>,
        ticks_per_rev: u32,
        ticks: Ticks,
        pose: Pose<T>,
    ) -> Result<Self, Error> {
        Ok(Self {
            geometry,
            scale: tick_scale(ticks_per_rev)?,
            last: ticks,
            pose,
        })
    }

    /// The odometry pose.
    pub fn pose(&self) -> Pose<T> {
        self.pose
    }

    /// Reads the counters and returns the updated pose. Any read rate works; the
    /// arc between two reads is taken as one constant twist.
    pub fn update(&mut self, ticks: Ticks) -> Pose<T> {
        self.advance(ticks);
        self.pose
    }

    /// Reads the counters `elapsed_s` after the previous read: the updated pose and the
    /// mean wheel speeds over the interval (the tick differences × 2π/N ÷ `elapsed_s`),
    /// what a [navigator](https://docs.rs/fuzzydrive) checks the wheels with.
    ///
    /// Never panics: for a NaN, infinite, zero or negative `elapsed_s` the pose is updated
    /// and the speeds are zero.
    ///
    /// ```
    /// use diffdrive::{Geometry, Odometry, Pose, Ticks};
    /// let g = Geometry::<f64>::new(0.05, 0.3);
    /// let mut odo = Odometry::try_new(g, 1000, Ticks::default(), Pose::default()).unwrap();
    /// let r = odo.read(Ticks { right: 10, left: 10 }, 0.01);
    /// let radps = 10.0 * core::f64::consts::TAU / 1000.0 / 0.01;
    /// assert!((r.wheels.right_radps - radps).abs() < 1e-12 && r.pose.x_m > 0.0);
    /// ```
    pub fn read(&mut self, ticks: Ticks, elapsed_s: T) -> OdometryReading<T> {
        let angles = self.advance(ticks);
        let wheels = if elapsed_s > T::ZERO && elapsed_s.is_finite() {
            let w = WheelSpeeds::new(
                angles.right_radps / elapsed_s,
                angles.left_radps / elapsed_s,
            );
            if w.is_finite() { w } else { WheelSpeeds::ZERO }
        } else {
            WheelSpeeds::ZERO
        };
        OdometryReading {
            pose: self.pose,
            wheels,
        }
    }

    /// Takes the counters: the pose moves by the arc of the tick differences, which are
    /// returned as wheel angles, rad.
    fn advance(&mut self, ticks: Ticks) -> WheelSpeeds<T> {
        let dr = ticks.right.wrapping_sub(self.last.right);
        let dl = ticks.left.wrapping_sub(self.last.left);
        self.last = ticks;
        let angles = WheelSpeeds::new(
            T::ticks_to_rad(dr, self.scale),
            T::ticks_to_rad(dl, self.scale),
        );
        // Wheel angles over the interval, as speeds over a 1 s "step".
        self.pose = self
            .pose
            .step(self.geometry.twist(angles), T::ONE, Integrator::ExactArc);
        angles
    }
}

/// What one [`Odometry::read`] gives: the pose and the mean wheel speeds since the
/// previous read.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct OdometryReading<T> {
    /// The odometry pose.
    pub pose: Pose<T>,
    /// Mean wheel speeds over the interval, rad/s.
    pub wheels: WheelSpeeds<T>,
}

#[cfg(all(test, feature = "libm"))]
mod tests {
    use super::*;
    use core::f64::consts::PI;

    #[test]
    fn counts_are_floor_of_the_angle() {
        let mut e = Encoders::<f64>::try_new(100).unwrap();
        let per = 2.0 * PI / 100.0;
        for _ in 0..1000 {
            e.turn(WheelSpeeds::new(0.25 * per, -0.25 * per), 1.0);
        }
        assert_eq!(
            e.ticks(),
            Ticks {
                right: 250,
                left: -250
            }
        );
        e.turn(WheelSpeeds::new(0.5 * per, 0.0), 1.0);
        assert_eq!(e.ticks().right, 250);
        e.turn(WheelSpeeds::new(0.6 * per, 0.0), 1.0);
        assert_eq!(e.ticks().right, 251);
        assert!(Encoders::<f32>::try_new(0).is_err());
    }

    #[test]
    fn bad_inputs_leave_counters() {
        let mut e = Encoders::<f32>::try_new(64).unwrap();
        e.turn(WheelSpeeds::new(10.0, 10.0), 1.0);
        let t = e.ticks();
        e.turn(WheelSpeeds::new(f32::NAN, 1.0), 1.0);
        e.turn(WheelSpeeds::new(1.0, 1.0), -1.0);
        e.turn(WheelSpeeds::new(1.0, 1.0), f32::INFINITY);
        assert_eq!(e.ticks(), t);
        e.turn(WheelSpeeds::new(f32::MAX, -f32::MAX), 1.0);
        assert!(e.ticks().right > t.right && e.ticks().left < t.left);
    }

    #[test]
    fn read_gives_the_wheel_speeds_and_zero_for_a_bad_interval() {
        assert!(
            (Encoders::<f64>::try_new(1000).unwrap().rad_per_tick() - 2.0 * PI / 1000.0).abs()
                < 1e-18
        );
        let g = Geometry::<f64>::new(0.05, 0.3);
        let mut odo = Odometry::try_new(g, 1000, Ticks::default(), Pose::default()).unwrap();
        let per = 2.0 * PI / 1000.0 / 0.01;
        let r = odo.read(
            Ticks {
                right: 10,
                left: -20,
            },
            0.01,
        );
        assert!((r.wheels.right_radps - 10.0 * per).abs() < 1e-12, "{r:?}");
        assert!((r.wheels.left_radps + 20.0 * per).abs() < 1e-12, "{r:?}");
        let mut ticks = Ticks {
            right: 10,
            left: -20,
        };
        for bad in [0.0, -0.01, f64::NAN, f64::INFINITY] {
            ticks.right += 5;
            let before = odo.pose();
            let r = odo.read(ticks, bad);
            assert_eq!(r.wheels, WheelSpeeds::ZERO, "{bad}");
            assert!(r.pose != before, "the pose still moves: {bad}");
        }
    }

    #[test]
    fn odometry_follows_wrapping_counters() {
        let g = Geometry::<f64>::new(0.05, 0.3);
        let start = Ticks {
            right: i32::MAX - 10,
            left: i32::MIN + 10,
        };
        let mut odo = Odometry::try_new(g, 1000, start, Pose::default()).unwrap();
        let p = odo.update(Ticks {
            right: start.right.wrapping_add(1000),
            left: start.left.wrapping_add(1000),
        });
        assert!((p.x_m - 2.0 * PI * 0.05).abs() < 1e-12 && p.y_m.abs() < 1e-15);
    }

    #[test]
    fn odometry_tracks_the_true_pose_up_to_quantisation() {
        let g = Geometry::<f64>::new(0.05, 0.3);
        let w = WheelSpeeds::new(12.0, 8.0);
        let mut enc = Encoders::try_new(4096).unwrap();
        let mut odo = Odometry::try_new(g, 4096, enc.ticks(), Pose::default()).unwrap();
        let mut truth = Pose::default();
        for k in 0..1000 {
            truth = truth.step(g.twist(w), 0.001, Integrator::ExactArc);
            enc.turn(w, 0.001);
            if k % 10 == 9 {
                odo.update(enc.ticks());
            }
        }
        let p = odo.pose();
        assert!(
            libm::hypot(p.x_m - truth.x_m, p.y_m - truth.y_m) < 2e-4,
            "{p:?} {truth:?}"
        );
        assert!((p.theta_rad - truth.theta_rad).abs() < 2e-3);
    }

    /// In `Q16` the scale is ticks per radian: a fine encoder counts as precisely as a coarse
    /// one (with the angle of a tick in steps of 2⁻¹⁶, N = 16384 read 0.5 % short), and one
    /// with more ticks per radian than `Q16` holds is refused.
    #[cfg(feature = "fixed")]
    #[test]
    fn q16_odometry_is_exact_for_fine_encoders() {
        use fuzzy_core::Q16;
        let g = Geometry::<Q16>::new(Q16::from_f64(0.05), Q16::from_f64(0.3));
        for n in [12, 1440, 2048, 16384, 65536, 205_887] {
            let mut odo = Odometry::try_new(g, n, Ticks::default(), Pose::default()).unwrap();
            // Ten turns of both wheels, in reads of a quarter turn (at most 30,000 ticks):
            // long reads, so that rounding each read's arc to 2⁻¹⁶ m does not hide the scale.
            let chunk = i64::from(n / 4).clamp(1, 30_000);
            let total = 10 * i64::from(n);
            let (mut at, mut reads) = (0i64, 0u32);
            while at < total {
                at = (at + chunk).min(total);
                reads += 1;
                let t = i32::try_from(at).unwrap();
                odo.update(Ticks { right: t, left: t });
            }
            // The wheel radius as Q16 has it (0.05 is 0.0500030...).
            let want = 10.0 * 2.0 * PI * g.wheel_radius_m().to_f64();
            let got = odo.pose().x_m.to_f64();
            // Each read rounds its angle and its arc once (half a step each, the angle times
            // the radius): the bound, with the scale's own 6·10⁻¹⁰.
            let bound = f64::from(reads) * (0.5 + 0.5 * 0.05) / 65536.0 + want * 1e-9;
            assert!(
                (got - want).abs() <= bound,
                "N = {n}: {got} m, want {want} ± {bound}"
            );
            let rpt = Encoders::<Q16>::try_new(n).unwrap().rad_per_tick().to_f64();
            assert!(
                (rpt - 2.0 * PI / f64::from(n)).abs() <= 1.0 / 65536.0,
                "N = {n}"
            );
        }
        assert_eq!(
            Encoders::<Q16>::try_new(205_888).map(|_| ()),
            Err(Error::OutOfRange("ticks_per_rev"))
        );
        assert_eq!(
            Encoders::<Q16>::try_new(0).map(|_| ()),
            Err(Error::NonPositive("ticks_per_rev"))
        );
    }
}
