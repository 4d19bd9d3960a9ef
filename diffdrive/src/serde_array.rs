//! Serde for `[T; N]` with a const-generic `N`, which serde's own impls do not cover (they stop
//! at fixed sizes up to 32). Used as `#[serde(with = "crate::serde_array")]` on array fields.
//!
//! An array is a tuple of exactly `N` elements (as serde writes its own arrays: a JSON list);
//! deserialising checks the length and needs no heap.

use core::fmt;
use core::marker::PhantomData;

use serde::de::{Deserialize, Deserializer, Error, SeqAccess, Visitor};
use serde::ser::{Serialize, SerializeTuple, Serializer};

/// Writes `array` as a tuple of `N` elements.
pub(crate) fn serialize<S, T, const N: usize>(
    array: &[T; N],
    serializer: S,
) -> Result<S::Ok, S::Error>
where
    S: Serializer,
    T: Serialize,
{
    let mut tuple = serializer.serialize_tuple(N)?;
    for element in array {
        tuple.serialize_element(element)?;
    }
    tuple.end()
}

/// Reads a tuple of exactly `N` elements; fewer or more is an `invalid_length` error.
pub(crate) fn deserialize<'de, D, T, const N: usize>(deserializer: D) -> Result<[T; N], D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    struct ArrayVisitor<T, const N: usize>(PhantomData<T>);

    impl<'de, T: Deserialize<'de>, const N: usize> Visitor<'de> for ArrayVisitor<T, N> {
        type Value = [T; N];

        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            write!(f, "an array of {N} elements")
        }

        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<[T; N], A::Error> {
            let mut slots: [Option<T>; N] = core::array::from_fn(|_| None);
            for (i, slot) in slots.iter_mut().enumerate() {
                *slot = Some(
                    seq.next_element()?
                        .ok_or_else(|| A::Error::invalid_length(i, &self))?,
                );
            }
            if seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
                return Err(A::Error::invalid_length(N + 1, &self));
            }
            // Every slot was filled above, so no `None` is left to meet.
            Ok(slots.map(|slot| slot.expect("filled above")))
        }
    }

    deserializer.deserialize_tuple(N, ArrayVisitor::<T, N>(PhantomData))
}

#[cfg(all(test, feature = "serde"))]
mod tests {
    extern crate std;
    use core::fmt::Debug;
    use std::string::ToString;

    use serde::Serialize;
    use serde::de::DeserializeOwned;

    use crate::{
        DisturbanceConfig, Geometry, GoalErrors, Integrator, MotorModel, Pose, PoseSigma, Push,
        Reference, Saturation, Sigma, Ticks, Twist, WheelLimits, WheelSpeeds,
    };

    /// `value` written to JSON and read back.
    fn round_trip<V: Serialize + DeserializeOwned + PartialEq + Debug>(value: &V) -> V {
        let json = serde_json::to_string(value).unwrap();
        let back: V = serde_json::from_str(&json).unwrap();
        assert_eq!(&back, value, "{json}");
        back
    }

    #[test]
    fn configurations_and_values_round_trip() {
        round_trip(&Geometry::<f64>::new(0.05, 0.3));
        round_trip(&Geometry::<f32>::new(0.05, 0.3));
        round_trip(&WheelLimits::<f64>::new(10.0));
        round_trip(&MotorModel::<f64>::new(0.1, 40.0));
        round_trip(&Pose::new(1.0, -2.0, 0.5));
        round_trip(&WheelSpeeds::new(3.0, -4.0));
        round_trip(&Twist::new(0.4, -0.2));
        round_trip(&GoalErrors::<f64>::default());
        round_trip(&Reference::<f64>::default());
        round_trip(&Ticks { right: 7, left: -3 });
        round_trip(&Saturation::TurnPriority);
        round_trip(&Integrator::default());
        let config = DisturbanceConfig::<f64>::none().with_pushes([
            Push::Step {
                start_s: 1.0,
                end_s: 2.0,
                wheels_radps: WheelSpeeds::new(0.5, -0.5),
            },
            Push::Impulse {
                at_s: 3.0,
                displacement: Pose::new(0.1, 0.0, 0.2),
            },
        ]);
        let config = DisturbanceConfig {
            wheel_noise: Sigma::Intensity(0.2),
            measurement_noise: PoseSigma {
                x: Sigma::PerSample(0.01),
                y: Sigma::PerSample(0.01),
                theta: Sigma::PerSample(0.02),
            },
            ..config
        };
        round_trip(&config);
        let json = serde_json::to_string(&config).unwrap();
        let err = serde_json::from_str::<DisturbanceConfig<f64, 3>>(&json).unwrap_err();
        assert!(err.to_string().contains("an array of 3 elements"), "{err}");
    }

    #[test]
    fn deserialising_checks_what_the_constructors_check() {
        let err =
            serde_json::from_str::<Geometry<f64>>(r#"{"wheel_radius_m":0.0,"track_width_m":0.3}"#)
                .unwrap_err();
        assert!(err.to_string().contains("wheel_radius_m"), "{err}");
        let err = serde_json::from_str::<WheelLimits<f32>>(r#"{"max_radps":-1.0}"#).unwrap_err();
        assert!(err.to_string().contains("max_radps"), "{err}");
        let err = serde_json::from_str::<MotorModel<f64>>(
            r#"{"time_constant_s":-0.1,"max_accel_radps2":1.0}"#,
        )
        .unwrap_err();
        assert!(err.to_string().contains("time_constant_s"), "{err}");
    }
}
