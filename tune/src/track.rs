//! The closed-loop tracking task: a candidate's cost is its mean run cost on a battery of
//! tracking runs (every reference, on it under case-B noise and from offset starts), the same
//! plant, navigator, noise and judging for the fuzzy tracker and for a classical law's gains.
//!
//! ```
//! use fuzzydrive::controllers::TRACKER;
//! use fuzzydrive_tune::track::{Track, TrackLaw};
//! use fuzzydrive_tune::Task;
//! let task = Track { noisy: 1, offsets: 1, duration_s: 15.0, ..Track::TUNING };
//! // The fuzzy tracker's engine (e_y and e_θ in, the turn correction out) and the classical
//! // laws, on the same cost: the published Kanayama gains lose the reference from an offset.
//! assert!(task.cost(&TRACKER) < task.cost(&TrackLaw::KANAYAMA_PUBLISHED));
//! ```

use fuzzy_core::Engine;
use fuzzydrive::baselines::{Kanayama, LinearTracker};
use fuzzydrive::controllers::Tracker;
use fuzzydrive::diffdrive::{Pose, TrackingErrors, Trajectory, WheelSpeeds};
use fuzzydrive::navigator::{Controller, NavigatorConfig};
use fuzzydrive::scenario::{ROBOT, Robot};
use fuzzydrive::tracking::{Course, TrackSimulation, TrackSummary, TrackTask};
use rayon::prelude::*;

use crate::Task;
use crate::optim::Bounds;
use crate::task::VectorSpace;

/// The offset starts, in order: (across, heading) = (0.5 m, 0.5 rad), (−0.5, −0.5),
/// (0.5, −0.5), (−0.5, 0.5).
pub const OFFSETS: [(f64, f64); 4] = [(0.5, 0.5), (-0.5, -0.5), (0.5, -0.5), (-0.5, 0.5)];

/// One tracking task of a battery.
pub type Run = TrackTask<f64, Course<f64>>;

/// A run whose steady RMS error exceeds this lost the reference, m.
pub const LOST_M: f64 = 0.1;

/// Track every reference of [`Course::all`]: `noisy` runs from on it under case-B noise
/// (seeds `first_seed`…), and the first `offsets` of [`OFFSETS`] without noise. A run's cost
/// is `error` × its RMS position error over the whole run in cm + `effort` × 10 × (its control
/// effort over the feed-forward's − 1) + `smoothness` × its command variation / 100 rad/s,
/// plus `lost` if it lost the reference ([`LOST_M`]); the task's cost is the mean.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Track {
    /// Noisy runs per reference.
    pub noisy: u32,
    /// Offset starts per reference (at most 4).
    pub offsets: u32,
    /// The first seed of the noisy runs.
    pub first_seed: u64,
    /// Length of each run, s (the steady window starts at 10 s).
    pub duration_s: f64,
    /// Weight of the RMS error (per cm).
    pub error: f64,
    /// Weight of the excess effort.
    pub effort: f64,
    /// Weight of the command variation (per 100 rad/s).
    pub smoothness: f64,
    /// Penalty of a lost run.
    pub lost: f64,
    /// The robot.
    pub robot: Robot<f64>,
    /// The navigator.
    pub nav: NavigatorConfig<f64>,
}

impl Track {
    /// The tuning battery: per reference 10 noisy runs (seeds 0 to 9) and 2 offset starts,
    /// 60 s each (36 runs: the mix of the evaluation battery, a sixth of the runs from an
    /// offset); weights 1, 1, 0.2, 100.
    pub const TUNING: Self = Self {
        noisy: 10,
        offsets: 2,
        first_seed: 0,
        duration_s: 60.0,
        error: 1.0,
        effort: 1.0,
        smoothness: 0.2,
        lost: 100.0,
        robot: ROBOT,
        nav: NavigatorConfig {
            feedback: fuzzydrive::navigator::Feedback::Smoothed { gain: 0.05 },
            arrival: fuzzydrive::navigator::Arrival {
                stop_radius_m: 0.05,
                resume_radius_m: 0.25,
            },
            supervision: fuzzydrive::navigator::Supervision {
                max_coast_s: 0.2,
                max_jump_m: 0.75,
                max_elapsed_periods: 5.0,
                wheel_min_radps: 3.0,
                wheel_window_s: 0.1,
            },
        },
    };

    /// The evaluation battery: per reference 20 noisy runs on seeds from 10⁶ (which no tuning
    /// run sees) and all 4 offset starts, 60 s each (72 runs).
    pub const EVALUATION: Self = Self {
        noisy: 20,
        offsets: 4,
        first_seed: 1_000_000,
        duration_s: 60.0,
        ..Self::TUNING
    };

    /// The tasks of the battery, in order (per reference: the noisy runs, then the offsets).
    pub fn tasks(&self) -> Vec<TrackTask<f64, Course<f64>>> {
        let mut v = Vec::new();
        for course in Course::all() {
            let on = TrackTask {
                duration_s: self.duration_s,
                ..TrackTask::on(course)
            };
            for k in 0..u64::from(self.noisy) {
                v.push(on.with_noise(1.0, self.first_seed + k));
            }
            for &(across, heading) in OFFSETS.iter().take(self.offsets as usize) {
                v.push(on.with_offset(across, heading));
            }
        }
        v
    }

    /// The summaries of the controller `make` builds, one per task, in order (runs in
    /// parallel); `None` for a task the simulation rejects.
    pub fn summaries<C: Controller<f64, TrackingErrors<f64>>>(
        &self,
        make: impl Fn() -> C + Sync,
    ) -> Vec<(Run, Option<TrackSummary<f64>>)> {
        self.tasks()
            .into_par_iter()
            .map(|task| {
                let s = TrackSimulation::try_new(self.robot, task, self.nav, make())
                    .ok()
                    .map(|sim| sim.run(|_| {}));
                (task, s)
            })
            .collect()
    }

    /// The control effort of the reference's feed-forward wheel speeds over `task`.
    fn feed_forward_effort(&self, task: &TrackTask<f64, Course<f64>>) -> f64 {
        let tc = self.robot.control_period_s;
        let n = (task.duration_s / tc).round() as u32;
        (0..n)
            .map(|k| {
                let w: WheelSpeeds<f64> = self
                    .robot
                    .geometry
                    .wheel_speeds(task.reference.at(f64::from(k) * tc).twist);
                (w.right_radps.powi(2) + w.left_radps.powi(2)) * tc
            })
            .sum()
    }

    /// The cost of one run (see [`Track`]); a rejected run costs the lost penalty twice.
    pub fn run_cost(
        &self,
        task: &TrackTask<f64, Course<f64>>,
        s: Option<&TrackSummary<f64>>,
    ) -> f64 {
        let Some(s) = s else {
            return 2.0 * self.lost;
        };
        let ff = self.feed_forward_effort(task).max(1e-9);
        let lost = if s.rms_error_steady_m > LOST_M || !s.rms_error_m.is_finite() {
            self.lost
        } else {
            0.0
        };
        let cost = self.error * s.rms_error_m * 100.0
            + self.effort * 10.0 * (s.control_effort / ff - 1.0).max(0.0)
            + self.smoothness * s.command_variation / 100.0
            + lost;
        if cost.is_finite() {
            cost
        } else {
            2.0 * self.lost
        }
    }

    /// The mean run cost of the controller `make` builds.
    pub fn cost_of<C: Controller<f64, TrackingErrors<f64>>>(
        &self,
        make: impl Fn() -> C + Sync,
    ) -> f64 {
        let runs = self.summaries(make);
        let total: f64 = runs.iter().map(|(t, s)| self.run_cost(t, s.as_ref())).sum();
        total / runs.len().max(1) as f64
    }
}

/// A fuzzy tracker's engine: e_y and e_θ in, the turn correction out ([`Tracker`]).
impl<E: Engine<2, 1, Num = f64> + Sync> Task<E> for Track {
    fn cost(&self, system: &E) -> f64 {
        self.cost_of(|| Tracker::new(system, self.robot.geometry))
    }
}

/// A classical tracking law and its gains ([`fuzzydrive::baselines`]), as a tunable system.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TrackLaw {
    /// [`Kanayama`]: v = v_r cos e_θ + K_x e_x, ω = ω_r + v_r (K_y e_y + K_θ sin e_θ).
    Kanayama {
        /// K_x, 1/s.
        k_x: f64,
        /// K_y, 1/m².
        k_y: f64,
        /// K_θ, 1/m.
        k_theta: f64,
    },
    /// [`LinearTracker`]: k_x = k_θ = 2ζ√(ω_r² + g v_r²), k_y = g v_r.
    Linear {
        /// ζ.
        zeta: f64,
        /// g, 1/m².
        g: f64,
    },
}

impl TrackLaw {
    /// Kanayama's published gains (10, 64, 16).
    pub const KANAYAMA_PUBLISHED: Self = Self::Kanayama {
        k_x: 10.0,
        k_y: 64.0,
        k_theta: 16.0,
    };
    /// The soft Kanayama gains (1, 4, 4).
    pub const KANAYAMA_SOFT: Self = Self::Kanayama {
        k_x: 1.0,
        k_y: 4.0,
        k_theta: 4.0,
    };
    /// The tuned Kanayama gains, `Kanayama::tuned` (0.913, 5.49, 3.42): the default.
    pub const KANAYAMA_TUNED: Self = Self::Kanayama {
        k_x: 0.913,
        k_y: 5.49,
        k_theta: 3.42,
    };
    /// Klančar's ζ = 0.9, g = 85.
    pub const KLANCAR: Self = Self::Linear { zeta: 0.9, g: 85.0 };
    /// The tuned linear law, `LinearTracker::tuned` (ζ 0.466, g 5.66): the default.
    pub const LINEAR_TUNED: Self = Self::Linear {
        zeta: 0.466,
        g: 5.66,
    };

    /// `kanayama` or `linear`.
    pub const fn name(&self) -> &'static str {
        match self {
            Self::Kanayama { .. } => "kanayama",
            Self::Linear { .. } => "linear",
        }
    }

    /// The gains, in the order of [`TrackLaw::names`].
    pub fn gains(&self) -> Vec<f64> {
        match *self {
            Self::Kanayama { k_x, k_y, k_theta } => vec![k_x, k_y, k_theta],
            Self::Linear { zeta, g } => vec![zeta, g],
        }
    }

    /// The gains' names.
    pub const fn names(&self) -> &'static [&'static str] {
        match self {
            Self::Kanayama { .. } => &["k_x", "k_y", "k_theta"],
            Self::Linear { .. } => &["zeta", "g"],
        }
    }

    /// The same law with `gains`, if the law accepts them.
    pub fn with_gains(&self, gains: &[f64]) -> Option<Self> {
        let law = match (*self, gains) {
            (Self::Kanayama { .. }, &[k_x, k_y, k_theta]) => Self::Kanayama { k_x, k_y, k_theta },
            (Self::Linear { .. }, &[zeta, g]) => Self::Linear { zeta, g },
            _ => return None,
        };
        law.controller(&ROBOT).map(|_| law)
    }

    /// The controller on `robot` (`None` if the gains are rejected).
    pub fn controller(&self, robot: &Robot<f64>) -> Option<ClassicalTracker> {
        match *self {
            Self::Kanayama { k_x, k_y, k_theta } => {
                Kanayama::try_new(robot.geometry, k_x, k_y, k_theta)
                    .ok()
                    .map(ClassicalTracker::Kanayama)
            }
            Self::Linear { zeta, g } => LinearTracker::try_new(robot.geometry, zeta, g)
                .ok()
                .map(ClassicalTracker::Linear),
        }
    }

    /// The space of this law's gains, log-wide around the published ones (Kanayama K_x in
    /// [0.1, 20], K_y in [0.5, 200], K_θ in [0.5, 50]; linear ζ in [0.1, 3], g in [0.5, 200]),
    /// starting from this law's gains.
    pub fn space(self) -> VectorSpace<impl Fn(&[f64]) -> Option<TrackLaw> + Sync> {
        let pairs: &[(f64, f64)] = match self {
            Self::Kanayama { .. } => &[(0.1, 20.0), (0.5, 200.0), (0.5, 50.0)],
            Self::Linear { .. } => &[(0.1, 3.0), (0.5, 200.0)],
        };
        let bounds = Bounds::new(pairs).expect("the bounds above are ordered");
        VectorSpace::new(bounds, self.gains(), move |x: &[f64]| self.with_gains(x))
    }
}

/// A classical tracking law's controller ([`TrackLaw::controller`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ClassicalTracker {
    /// Kanayama.
    Kanayama(Kanayama<f64>),
    /// The linear law.
    Linear(LinearTracker<f64>),
}

impl Controller<f64, TrackingErrors<f64>> for ClassicalTracker {
    fn command(&mut self, e: &TrackingErrors<f64>, p: &Pose<f64>) -> WheelSpeeds<f64> {
        match self {
            Self::Kanayama(c) => c.command(e, p),
            Self::Linear(c) => c.command(e, p),
        }
    }
}

impl Task<TrackLaw> for Track {
    fn cost(&self, law: &TrackLaw) -> f64 {
        match law.controller(&self.robot) {
            Some(c) => self.cost_of(|| c),
            None => f64::INFINITY,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tuned_presets_are_the_shipped_defaults() {
        let g = ROBOT.geometry;
        assert_eq!(
            TrackLaw::KANAYAMA_TUNED.gains(),
            Kanayama::tuned(g).gains().to_vec()
        );
        assert_eq!(
            TrackLaw::LINEAR_TUNED.gains(),
            LinearTracker::tuned(g).gains().to_vec()
        );
    }
}
