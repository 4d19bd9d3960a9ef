//! Seeded, reproducible disturbances: process noise, measurement noise, bias
//! and pushes.
//!
//! Uniform bits come from `rand_xoshiro`'s xoshiro128++ (seeded from a `u64`
//! with SplitMix64, as its authors recommend); the normal deviates from the
//! Box–Muller transform computed with this crate's explicit `libm` backend.
//! Both are integer or pure-Rust float code, so a seed gives the same bits on
//! the host and on a microcontroller. (`rand_distr`'s ziggurat was not used: its
//! `exp`/`ln` switch silently from `libm` to the platform's `std` maths when any
//! crate in the build enables `num-traits/std`, as `proptest` does, so host tests
//! and firmware could differ.)

use crate::error::Error;
use crate::float::{Float, wrap_angle};
use crate::kinematics::{Pose, WheelSpeeds};
use rand_core::SeedableRng;
use rand_xoshiro::Xoshiro128PlusPlus;

/// A seeded source of standard normal deviates N(0, 1).
///
/// Box–Muller on uniforms in (0, 1] (24 bits for `f32`, 53 for `f64`), so every
/// sample is finite: |z| ≤ 5.77 for `f32`, ≤ 8.58 for `f64` (the tails beyond
/// have probability 8·10⁻⁹ and 10⁻¹⁷). Same seed, same sequence, on every target.
///
/// ```
/// use diffdrive::Gaussian;
/// let mut a = Gaussian::<f64>::from_seed(7);
/// let mut b = Gaussian::<f64>::from_seed(7);
/// assert_eq!(a.sample(), b.sample());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Gaussian<T> {
    rng: Xoshiro128PlusPlus,
    spare: Option<T>,
}

impl<T: Float> Gaussian<T> {
    /// A generator seeded from `seed`.
    pub fn from_seed(seed: u64) -> Self {
        Self {
            rng: Xoshiro128PlusPlus::seed_from_u64(seed),
            spare: None,
        }
    }

    /// The next N(0, 1) sample (finite).
    pub fn sample(&mut self) -> T {
        if let Some(z) = self.spare.take() {
            return z;
        }
        let u1 = T::unit_open_closed(&mut self.rng);
        let u2 = T::unit_open_closed(&mut self.rng);
        let radius = (-T::TWO * u1.ln()).sqrt();
        let angle = T::TAU * u2;
        self.spare = Some(radius * angle.sin());
        radius * angle.cos()
    }

    /// An independent stream: this one advanced by 2⁶⁴ draws.
    fn jumped(&self) -> Self {
        let mut rng = self.rng.clone();
        rng.jump();
        Self { rng, spare: None }
    }
}

/// A noise level: σ of each sample, or the intensity of continuous white noise.
///
/// With `Intensity(σ_c)` the per-sample σ is σ_d = σ_c / √dt, so changing the
/// step does not silently change the disturbance: the variance of its integral
/// over a time t is σ_c²·t for any dt. σ_c is in the sample's unit times √s.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Sigma<T> {
    /// σ of each sample, in the quantity's unit. Independent of dt.
    PerSample(T),
    /// Continuous-time intensity σ_c (the quantity's unit·√s).
    Intensity(T),
}

impl<T: Float> Default for Sigma<T> {
    fn default() -> Self {
        Sigma::PerSample(T::ZERO)
    }
}

impl<T: Float> Sigma<T> {
    /// The per-sample σ for a sample period `dt_s`. An `Intensity` with a NaN,
    /// infinite, zero or negative `dt_s` gives 0 (no noise); a `PerSample` σ
    /// ignores `dt_s`. Finite for validated values.
    pub fn per_sample(self, dt_s: T) -> T {
        match self {
            Sigma::PerSample(s) => s,
            Sigma::Intensity(c) if dt_s > T::ZERO && dt_s.is_finite() => {
                let s = c / dt_s.sqrt();
                if s.is_finite() { s } else { T::ZERO }
            }
            Sigma::Intensity(_) => T::ZERO,
        }
    }

    fn value(self) -> T {
        match self {
            Sigma::PerSample(s) | Sigma::Intensity(s) => s,
        }
    }

    fn is_zero(self) -> bool {
        self.value() == T::ZERO
    }

    fn check(self, name: &'static str) -> Result<(), Error> {
        let s = self.value();
        if !s.is_finite() {
            Err(Error::NonFinite(name))
        } else if s < T::ZERO {
            Err(Error::Negative(name))
        } else {
            Ok(())
        }
    }
}

/// Independent noise levels on the three pose coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct PoseSigma<T> {
    /// On x.
    pub x: Sigma<T>,
    /// On y.
    pub y: Sigma<T>,
    /// On θ.
    pub theta: Sigma<T>,
}

impl<T: Float> Default for PoseSigma<T> {
    fn default() -> Self {
        Self {
            x: Sigma::default(),
            y: Sigma::default(),
            theta: Sigma::default(),
        }
    }
}

impl<T: Float> PoseSigma<T> {
    fn is_zero(&self) -> bool {
        self.x.is_zero() && self.y.is_zero() && self.theta.is_zero()
    }
}

/// A deterministic disturbance event on the plant's time axis.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Push<T> {
    /// Adds `wheels_radps` to the wheel speeds of every plant step that starts
    /// in [`start_s`, `end_s`): a step (`end_s` = +∞) or a pulse. `start_s`
    /// must be finite, `end_s` finite or +∞.
    Step {
        /// Start time, s.
        start_s: T,
        /// End time, s (+∞: never ends).
        end_s: T,
        /// The wheel-speed offset, rad/s.
        wheels_radps: WheelSpeeds<T>,
    },
    /// Displaces the pose once, by `displacement` (world frame), in the first
    /// plant step that ends after `at_s`: an impulse, "a push".
    Impulse {
        /// Time of the push, s.
        at_s: T,
        /// Jump of x, y (m) and θ (rad).
        displacement: Pose<T>,
    },
}

impl<T: Float> Push<T> {
    fn check(&self) -> Result<(), Error> {
        match *self {
            Push::Step {
                start_s,
                end_s,
                wheels_radps,
            } => {
                if !start_s.is_finite() {
                    return Err(Error::NonFinite("start_s"));
                }
                if !(end_s.is_finite() || end_s == T::INFINITY) {
                    return Err(Error::NonFinite("end_s"));
                }
                if !wheels_radps.is_finite() {
                    return Err(Error::NonFinite("wheels_radps"));
                }
            }
            Push::Impulse { at_s, displacement } => {
                if !at_s.is_finite() {
                    return Err(Error::NonFinite("at_s"));
                }
                if !displacement.is_finite() {
                    return Err(Error::NonFinite("displacement"));
                }
            }
        }
        Ok(())
    }
}

/// What disturbs the robot (configuration). `P` is the number of [`Push`]
/// events (a shape, so it lives in the type: no heap).
///
/// All σ must be finite and ≥ 0; zero turns a channel off.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct DisturbanceConfig<T, const P: usize = 0> {
    /// Process noise added to each wheel speed every plant step, independent
    /// per wheel: rad/s per sample, or rad/√s as an intensity. The wheels
    /// really turn this way, so encoders see it.
    pub wheel_noise: Sigma<T>,
    /// Constant offset of the wheel speeds, rad/s (e.g. a motor that runs slow).
    pub wheel_bias_radps: WheelSpeeds<T>,
    /// Process noise on the world-frame pose rate (ẋ, ẏ, θ̇): m/s, m/s, rad/s
    /// per sample (or m/√s, rad/√s as intensities), integrated over the step.
    /// Slip: encoders do not see it.
    pub pose_rate_noise: PoseSigma<T>,
    /// Measurement noise on the measured pose: m, m, rad per sample (or ·√s as
    /// intensities over the control period).
    pub measurement_noise: PoseSigma<T>,
    /// Steps and impulses.
    #[cfg_attr(feature = "serde", serde(with = "serde_big_array::BigArray"))]
    pub pushes: [Push<T>; P],
}

impl<T: Float> DisturbanceConfig<T, 0> {
    /// No disturbance at all.
    pub fn none() -> Self {
        Self {
            wheel_noise: Sigma::default(),
            wheel_bias_radps: WheelSpeeds::ZERO,
            pose_rate_noise: PoseSigma::default(),
            measurement_noise: PoseSigma::default(),
            pushes: [],
        }
    }
}

impl<T: Float> Default for DisturbanceConfig<T, 0> {
    fn default() -> Self {
        Self::none()
    }
}

impl<T: Float, const P: usize> DisturbanceConfig<T, P> {
    /// The same configuration with `pushes` as its events.
    pub fn with_pushes<const Q: usize>(self, pushes: [Push<T>; Q]) -> DisturbanceConfig<T, Q> {
        DisturbanceConfig {
            wheel_noise: self.wheel_noise,
            wheel_bias_radps: self.wheel_bias_radps,
            pose_rate_noise: self.pose_rate_noise,
            measurement_noise: self.measurement_noise,
            pushes,
        }
    }

    /// Checks every value.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::Negative`] naming the field
    /// (`"wheel_noise"`, `"pose_rate_noise.x"`, `"measurement_noise.theta"`,
    /// `"wheel_bias_radps"`, or a push's `"start_s"`, `"end_s"`, `"at_s"`,
    /// `"wheels_radps"`, `"displacement"`).
    pub fn validate(&self) -> Result<(), Error> {
        self.wheel_noise.check("wheel_noise")?;
        if !self.wheel_bias_radps.is_finite() {
            return Err(Error::NonFinite("wheel_bias_radps"));
        }
        self.pose_rate_noise.x.check("pose_rate_noise.x")?;
        self.pose_rate_noise.y.check("pose_rate_noise.y")?;
        self.pose_rate_noise.theta.check("pose_rate_noise.theta")?;
        self.measurement_noise.x.check("measurement_noise.x")?;
        self.measurement_noise.y.check("measurement_noise.y")?;
        self.measurement_noise
            .theta
            .check("measurement_noise.theta")?;
        self.pushes.iter().try_for_each(Push::check)
    }
}

/// The process disturbance of one plant step, from [`Disturbances::process`].
/// Always finite.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct ProcessDisturbance<T> {
    /// Offset to add to the actual wheel speeds (noise + bias + steps), rad/s.
    pub wheels_radps: WheelSpeeds<T>,
    /// Offset to add to the pose after integrating the step (pose-rate noise ×
    /// dt + any impulse), m, m, rad.
    pub pose: Pose<T>,
}

impl<T: Float> ProcessDisturbance<T> {
    /// `wheels` plus the wheel offset (plain addition: a non-finite `wheels`
    /// stays non-finite, and saturation or the integrator then rejects it).
    pub fn apply_to_wheels(&self, wheels: WheelSpeeds<T>) -> WheelSpeeds<T> {
        WheelSpeeds::new(
            wheels.right_radps + self.wheels_radps.right_radps,
            wheels.left_radps + self.wheels_radps.left_radps,
        )
    }

    /// `pose` plus the pose offset, θ wrapped to (−π, π]. A non-finite result
    /// (non-finite `pose`, overflow) returns `pose` unchanged.
    pub fn apply_to_pose(&self, pose: Pose<T>) -> Pose<T> {
        add_pose(pose, self.pose)
    }
}

fn add_pose<T: Float>(pose: Pose<T>, d: Pose<T>) -> Pose<T> {
    let p = Pose::new(
        pose.x_m + d.x_m,
        pose.y_m + d.y_m,
        pose.theta_rad + d.theta_rad,
    );
    if p.is_finite() {
        Pose {
            theta_rad: wrap_angle(p.theta_rad),
            ..p
        }
    } else {
        pose
    }
}

/// `sigma · z`, or 0 if that is not finite.
fn scaled<T: Float>(sigma: T, z: T) -> T {
    let v = sigma * z;
    if v.is_finite() { v } else { T::ZERO }
}

/// The seeded disturbance generator (state): a clock and three independent
/// random streams (wheels, pose rate, measurement), so switching one channel on
/// or changing the control period does not change the others' realisations.
///
/// Each channel draws only when its σ are not all zero, and always the same
/// number of samples per call, so the same configuration and seed give the same
/// run, bit for bit, on every target.
///
/// ```
/// use diffdrive::{DisturbanceConfig, Disturbances, Pose, Sigma, WheelSpeeds};
/// let mut config = DisturbanceConfig::<f64>::none();
/// config.wheel_noise = Sigma::Intensity(0.5);
/// let mut a = Disturbances::try_new(config, 42).unwrap();
/// let mut b = Disturbances::try_new(config, 42).unwrap();
/// let d = a.process(0.01);
/// assert_eq!(d, b.process(0.01));
/// let wheels = d.apply_to_wheels(WheelSpeeds::new(5.0, 5.0));
/// assert_ne!(wheels.right_radps, 5.0);
/// assert_eq!(a.time_s(), 0.01);
/// ```
#[derive(Clone, Debug)]
pub struct Disturbances<T, const P: usize = 0> {
    config: DisturbanceConfig<T, P>,
    wheels: Gaussian<T>,
    pose: Gaussian<T>,
    measurement: Gaussian<T>,
    time_s: T,
    fired: [bool; P],
}

impl<T: Float, const P: usize> Disturbances<T, P> {
    /// A generator for `config`, seeded from `seed`, with its clock at 0.
    ///
    /// # Errors
    /// As [`DisturbanceConfig::validate`].
    pub fn try_new(config: DisturbanceConfig<T, P>, seed: u64) -> Result<Self, Error> {
        config.validate()?;
        let wheels = Gaussian::from_seed(seed);
        let pose = wheels.jumped();
        let measurement = pose.jumped();
        Ok(Self {
            config,
            wheels,
            pose,
            measurement,
            time_s: T::ZERO,
            fired: [false; P],
        })
    }

    /// The configuration.
    pub fn config(&self) -> &DisturbanceConfig<T, P> {
        &self.config
    }

    /// Plant time: the sum of the `dt_s` of all valid [`process`](Self::process)
    /// calls, s.
    pub fn time_s(&self) -> T {
        self.time_s
    }

    /// Draws the process disturbance of one plant step of `dt_s` starting at
    /// [`time_s`](Self::time_s), then advances the clock by `dt_s`. Call it once
    /// per plant step.
    ///
    /// Never panics, always finite: a NaN, infinite, zero or negative `dt_s`
    /// gives zero offsets, draws nothing and leaves the clock unchanged.
    pub fn process(&mut self, dt_s: T) -> ProcessDisturbance<T> {
        if !(dt_s > T::ZERO && dt_s.is_finite()) {
            return ProcessDisturbance::default();
        }
        let c = &self.config;
        let t = self.time_s;
        let mut wheels = c.wheel_bias_radps;
        if !c.wheel_noise.is_zero() {
            let s = c.wheel_noise.per_sample(dt_s);
            wheels.right_radps = wheels.right_radps + scaled(s, self.wheels.sample());
            wheels.left_radps = wheels.left_radps + scaled(s, self.wheels.sample());
        }
        let mut pose = Pose::default();
        if !c.pose_rate_noise.is_zero() {
            let n = &c.pose_rate_noise;
            pose.x_m = scaled(n.x.per_sample(dt_s) * dt_s, self.pose.sample());
            pose.y_m = scaled(n.y.per_sample(dt_s) * dt_s, self.pose.sample());
            pose.theta_rad = scaled(n.theta.per_sample(dt_s) * dt_s, self.pose.sample());
        }
        let end = t + dt_s;
        for (push, fired) in c.pushes.iter().zip(self.fired.iter_mut()) {
            match *push {
                Push::Step {
                    start_s,
                    end_s,
                    wheels_radps,
                } => {
                    if start_s <= t && t < end_s {
                        wheels = WheelSpeeds::new(
                            wheels.right_radps + wheels_radps.right_radps,
                            wheels.left_radps + wheels_radps.left_radps,
                        );
                    }
                }
                Push::Impulse { at_s, displacement } => {
                    if !*fired && at_s < end {
                        *fired = true;
                        pose = Pose::new(
                            pose.x_m + displacement.x_m,
                            pose.y_m + displacement.y_m,
                            pose.theta_rad + displacement.theta_rad,
                        );
                    }
                }
            }
        }
        self.time_s = end;
        let finite = |x: T| if x.is_finite() { x } else { T::ZERO };
        ProcessDisturbance {
            wheels_radps: WheelSpeeds::new(finite(wheels.right_radps), finite(wheels.left_radps)),
            pose: Pose::new(finite(pose.x_m), finite(pose.y_m), finite(pose.theta_rad)),
        }
    }

    /// The measured pose: `pose` plus measurement noise, θ wrapped to (−π, π].
    /// Call it once per control step; `period_s` (the control period) is used
    /// by [`Sigma::Intensity`] levels only.
    ///
    /// Never panics: a non-finite `pose` is returned unchanged; an intensity
    /// with an invalid `period_s` adds no noise on that coordinate.
    pub fn measure(&mut self, pose: Pose<T>, period_s: T) -> Pose<T> {
        let n = self.config.measurement_noise;
        if n.is_zero() {
            return pose;
        }
        let d = Pose::new(
            scaled(n.x.per_sample(period_s), self.measurement.sample()),
            scaled(n.y.per_sample(period_s), self.measurement.sample()),
            scaled(n.theta.per_sample(period_s), self.measurement.sample()),
        );
        add_pose(pose, d)
    }
}

#[cfg(all(test, feature = "libm"))]
#[expect(clippy::float_cmp, reason = "these tests check exact results")]
mod tests {
    use super::*;

    #[test]
    fn gaussian_moments_and_tails() {
        // Measured quality of the transform on 200 000 samples per type.
        fn check<T: Float + Into<f64>>(seed: u64) {
            let mut g = Gaussian::<T>::from_seed(seed);
            let n = 200_000;
            let (mut m1, mut m2, mut m4, mut inside1) = (0.0, 0.0, 0.0, 0u32);
            for _ in 0..n {
                let z: f64 = g.sample().into();
                assert!(z.is_finite() && z.abs() < 9.0);
                m1 += z;
                m2 += z * z;
                m4 += z * z * z * z;
                inside1 += u32::from(z.abs() < 1.0);
            }
            let nf = f64::from(n);
            let (mean, var, kurt) = (m1 / nf, m2 / nf, m4 / nf);
            // 5-standard-error bounds: mean 0.011, var 0.016, kurtosis 0.11.
            assert!(mean.abs() < 0.011, "mean {mean}");
            assert!((var - 1.0).abs() < 0.016, "var {var}");
            assert!((kurt - 3.0).abs() < 0.11, "kurtosis {kurt}");
            let p1 = f64::from(inside1) / nf; // P(|z| < 1) = 0.682 689
            assert!((p1 - 0.682_689).abs() < 0.005, "P(|z|<1) {p1}");
        }
        check::<f32>(1);
        check::<f64>(2);
    }

    #[test]
    fn seeded_determinism() {
        let mut a = Gaussian::<f32>::from_seed(123);
        let mut b = Gaussian::<f32>::from_seed(123);
        let mut c = Gaussian::<f32>::from_seed(124);
        let mut differ = 0;
        for _ in 0..100 {
            let (x, y, z) = (a.sample(), b.sample(), c.sample());
            assert_eq!(x.to_bits(), y.to_bits());
            differ += u32::from(x != z);
        }
        assert!(differ > 95);
    }

    #[test]
    fn reference_values_pin_the_sequence() {
        // These bits are what every target must produce for seed 0 (they also
        // catch a change of the generator's seeding upstream).
        extern crate std;
        let mut g = Gaussian::<f64>::from_seed(0);
        let mut h = Gaussian::<f32>::from_seed(0);
        let a: std::vec::Vec<u64> = (0..4).map(|_| g.sample().to_bits()).collect();
        let b: std::vec::Vec<u32> = (0..4).map(|_| h.sample().to_bits()).collect();
        assert_eq!(
            a,
            [
                0x3fe8_065a_3871_f769,
                0xbff0_36c4_db9a_e0b1,
                0x3ff2_af4e_b27a_dd21,
                0x3ffb_cd46_0b43_71cf
            ]
        );
        assert_eq!(b, [0xbfc4_4256, 0x3ef7_31b7, 0x3ef7_5be9, 0xbf26_f037]);
    }

    #[test]
    fn sigma_scaling() {
        assert_eq!(Sigma::PerSample(0.3_f64).per_sample(0.01), 0.3);
        assert!((Sigma::Intensity(0.3_f64).per_sample(0.01) - 3.0).abs() < 1e-15);
        for dt in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(Sigma::Intensity(0.3_f64).per_sample(dt), 0.0);
        }
        assert_eq!(Sigma::Intensity(1e30_f32).per_sample(1e-30), 0.0);
    }

    #[test]
    fn intensity_keeps_the_random_walk_independent_of_dt() {
        // Variance of ∫ noise dt over 1 s must be σ_c² for dt = 1 ms and 10 ms.
        let mut config = DisturbanceConfig::<f64>::none();
        config.wheel_noise = Sigma::Intensity(2.0);
        for (dt, steps) in [(0.001, 1000), (0.01, 100)] {
            let mut d = Disturbances::try_new(config, 9).unwrap();
            let runs = 2000;
            let mut var = 0.0;
            for _ in 0..runs {
                let mut angle = 0.0;
                for _ in 0..steps {
                    angle += d.process(dt).wheels_radps.right_radps * dt;
                }
                var += angle * angle;
            }
            var /= f64::from(runs);
            assert!((var - 4.0).abs() < 0.5, "dt {dt}: var {var}");
        }
    }

    #[test]
    fn channels_are_independent_streams() {
        let mut base = DisturbanceConfig::<f64>::none();
        base.wheel_noise = Sigma::PerSample(1.0);
        let mut more = base;
        more.pose_rate_noise.theta = Sigma::PerSample(0.1);
        more.measurement_noise.x = Sigma::PerSample(0.01);
        let mut a = Disturbances::try_new(base, 5).unwrap();
        let mut b = Disturbances::try_new(more, 5).unwrap();
        for _ in 0..50 {
            let m = b.measure(Pose::default(), 0.1);
            assert!(m.x_m != 0.0 && m.y_m == 0.0);
            assert_eq!(a.process(0.01).wheels_radps, b.process(0.01).wheels_radps);
        }
    }

    #[test]
    fn bias_step_and_impulse() {
        // Binary-exact times, so the clock sum is exact.
        let dt = 1.0 / 64.0;
        let push = [
            Push::Step {
                start_s: 4.0 * dt,
                end_s: 8.0 * dt,
                wheels_radps: WheelSpeeds::new(1.0, 0.0),
            },
            Push::Impulse {
                at_s: 0.03,
                displacement: Pose::new(0.1, -0.2, 0.5),
            },
        ];
        let mut config = DisturbanceConfig::<f64>::none().with_pushes(push);
        config.wheel_bias_radps = WheelSpeeds::new(0.0, -0.5);
        let mut d = Disturbances::try_new(config, 0).unwrap();
        let mut jumps = 0;
        for k in 0..20 {
            let p = d.process(dt);
            let step_on = (4..8).contains(&k);
            assert_eq!(
                p.wheels_radps.right_radps,
                if step_on { 1.0 } else { 0.0 },
                "step {k}"
            );
            assert_eq!(p.wheels_radps.left_radps, -0.5);
            if p.pose != Pose::default() {
                jumps += 1;
                assert_eq!(k, 1, "fires in the step that ends after at_s");
                let q = p.apply_to_pose(Pose::new(0.0, 0.0, 3.0));
                assert_eq!(q.theta_rad, 3.5 - 2.0 * core::f64::consts::PI);
            }
        }
        assert_eq!(jumps, 1);
        assert_eq!(d.time_s(), 20.0 * dt);
    }

    #[test]
    fn invalid_config_and_steps() {
        let mut c = DisturbanceConfig::<f32>::none();
        c.measurement_noise.theta = Sigma::Intensity(-1.0);
        assert_eq!(
            Disturbances::try_new(c, 0).err(),
            Some(Error::Negative("measurement_noise.theta"))
        );
        let c = DisturbanceConfig::<f32>::none().with_pushes([Push::Impulse {
            at_s: f32::NAN,
            displacement: Pose::default(),
        }]);
        assert_eq!(
            Disturbances::try_new(c, 0).err(),
            Some(Error::NonFinite("at_s"))
        );

        let mut c = DisturbanceConfig::<f32>::none();
        c.wheel_noise = Sigma::PerSample(1.0);
        let mut d = Disturbances::try_new(c, 0).unwrap();
        for dt in [0.0, -1.0, f32::NAN, f32::INFINITY] {
            assert_eq!(d.process(dt), ProcessDisturbance::default());
        }
        assert_eq!(d.time_s(), 0.0);
        let bad = Pose::new(f32::NAN, 0.0, 0.0);
        assert!(d.measure(bad, 0.1).x_m.is_nan());
    }
}
