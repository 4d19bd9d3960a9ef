//! The fuzzy controller adapter: a fuzzy-core engine as the navigator's [`Controller`].

use diffdrive::{Float, GoalErrors, Pose, WheelSpeeds};

use super::Controller;

/// The fuzzy controller adapter, a [`Controller`]: feeds `[angle_error_rad, distance_m]` to a two-input,
/// two-output Mamdani engine shaped like [`PaperController`](crate::controllers::PaperController)
/// (inputs [`ANGLE_ERROR`](crate::controllers::ANGLE_ERROR),
/// [`DISTANCE`](crate::controllers::DISTANCE); outputs
/// [`RIGHT`](crate::controllers::RIGHT), [`LEFT`](crate::controllers::LEFT)).
///
/// ```
/// use fuzzydrive::controllers::PAPER;
/// use fuzzydrive::navigator::{Fuzzy, Navigator, NavigatorConfig};
/// use fuzzydrive::scenario::{ROBOT, Scenario};
/// use fuzzydrive::sim::Simulation;
/// let summary = Simulation::try_new(
///     ROBOT,
///     Scenario::paper_case_a(),
///     NavigatorConfig::default(),
///     Fuzzy::new(PAPER),
/// )
/// .unwrap()
/// .run(|_record| {});
/// assert!(summary.reached && summary.final_error_m < 0.1);
/// # let _ = Navigator::<f64, Fuzzy<fuzzydrive::controllers::PaperController<f64>>>::new;
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fuzzy<E> {
    /// The engine.
    pub engine: E,
}

impl<E> Fuzzy<E> {
    /// Wraps `engine`.
    pub const fn new(engine: E) -> Self {
        Self { engine }
    }
}

impl<T, const NT: usize, const NR: usize, A, O, I, G, M> Controller<T>
    for Fuzzy<fuzzy_core::Mamdani<T, 2, 2, NT, NR, A, O, I, G, M>>
where
    T: Float + fuzzy_core::Real,
    A: fuzzy_core::TNorm<T>,
    O: fuzzy_core::SNorm<T>,
    I: fuzzy_core::Implication<T>,
    G: fuzzy_core::Aggregation<T>,
    M: fuzzy_core::Math<T>,
{
    fn command(&mut self, errors: &GoalErrors<T>, _: &Pose<T>) -> WheelSpeeds<T> {
        fuzzy_command(&self.engine, errors)
    }
}

/// By reference: a `static` engine in flash, without a copy.
impl<T, const NT: usize, const NR: usize, A, O, I, G, M> Controller<T>
    for Fuzzy<&fuzzy_core::Mamdani<T, 2, 2, NT, NR, A, O, I, G, M>>
where
    T: Float + fuzzy_core::Real,
    A: fuzzy_core::TNorm<T>,
    O: fuzzy_core::SNorm<T>,
    I: fuzzy_core::Implication<T>,
    G: fuzzy_core::Aggregation<T>,
    M: fuzzy_core::Math<T>,
{
    fn command(&mut self, errors: &GoalErrors<T>, _: &Pose<T>) -> WheelSpeeds<T> {
        fuzzy_command(self.engine, errors)
    }
}

/// `[angle error, distance]` in, `[right, left]` out.
fn fuzzy_command<T, const NT: usize, const NR: usize, A, O, I, G, M>(
    engine: &fuzzy_core::Mamdani<T, 2, 2, NT, NR, A, O, I, G, M>,
    errors: &GoalErrors<T>,
) -> WheelSpeeds<T>
where
    T: Float + fuzzy_core::Real,
    A: fuzzy_core::TNorm<T>,
    O: fuzzy_core::SNorm<T>,
    I: fuzzy_core::Implication<T>,
    G: fuzzy_core::Aggregation<T>,
    M: fuzzy_core::Math<T>,
{
    use crate::controllers::{ANGLE_ERROR, DISTANCE, LEFT, RIGHT};
    let mut x = [errors.distance_m; 2];
    x[ANGLE_ERROR] = errors.angle_error_rad;
    x[DISTANCE] = errors.distance_m;
    let y = engine.eval(&x);
    WheelSpeeds::new(y[RIGHT], y[LEFT])
}

/// The [`Q16`](fuzzy_core::Q16) engines in floating-point loops: goal errors rounded to `Q16`,
/// wheel speeds back in floating point.
#[cfg(feature = "fixed")]
mod q16 {
    use diffdrive::{GoalErrors, Pose, WheelSpeeds};
    use fuzzy_core::{Aggregation, Implication, Mamdani, Math, Q16, SNorm, TNorm};

    use super::{Controller, Fuzzy};
    use crate::controllers::{ANGLE_ERROR, DISTANCE, LEFT, RIGHT};

    macro_rules! controller_q16 {
        ($f:ty, $from:ident, $to:ident) => {
            /// Goal errors rounded to [`Q16`], wheel speeds back in floating point.
            impl<const NT: usize, const NR: usize, A, O, I, G, M> Controller<$f>
                for Fuzzy<Mamdani<Q16, 2, 2, NT, NR, A, O, I, G, M>>
            where
                A: TNorm<Q16>,
                O: SNorm<Q16>,
                I: Implication<Q16>,
                G: Aggregation<Q16>,
                M: Math<Q16>,
            {
                fn command(
                    &mut self,
                    errors: &GoalErrors<$f>,
                    estimate: &Pose<$f>,
                ) -> WheelSpeeds<$f> {
                    Fuzzy::new(&self.engine).command(errors, estimate)
                }
            }

            /// By reference: a `static` engine in flash, without a copy. Goal errors rounded to
            /// [`Q16`], wheel speeds back in floating point.
            impl<const NT: usize, const NR: usize, A, O, I, G, M> Controller<$f>
                for Fuzzy<&Mamdani<Q16, 2, 2, NT, NR, A, O, I, G, M>>
            where
                A: TNorm<Q16>,
                O: SNorm<Q16>,
                I: Implication<Q16>,
                G: Aggregation<Q16>,
                M: Math<Q16>,
            {
                fn command(&mut self, errors: &GoalErrors<$f>, _: &Pose<$f>) -> WheelSpeeds<$f> {
                    let mut x = [Q16::ZERO; 2];
                    x[ANGLE_ERROR] = Q16::$from(errors.angle_error_rad);
                    x[DISTANCE] = Q16::$from(errors.distance_m);
                    let y = self.engine.eval(&x);
                    WheelSpeeds::new(y[RIGHT].$to(), y[LEFT].$to())
                }
            }
        };
    }
    controller_q16!(f32, from_f32, to_f32);
    controller_q16!(f64, from_f64, to_f64);
}
