//! The closed-loop go-to-goal task: a candidate's cost is its [`Score`] on a [`Battery`] of
//! runs, the same plant, navigator, noise and judging for a fuzzy system and for a classical
//! law's gains.
//!
//! ```
//! use fuzzydrive::battery::Battery;
//! use fuzzydrive::controllers::AGILE;
//! use fuzzydrive_tune::goal::{GoToGoal, Law};
//! use fuzzydrive_tune::Task;
//! let task = GoToGoal {
//!     battery: Battery { case_b: 1, near: 4, random: 3, ..Battery::TUNING },
//!     ..GoToGoal::default()
//! };
//! // Any two-input, two-output engine (angle error and distance in, right and left wheel
//! // speed out), and the classical laws, on the same cost.
//! assert!(task.cost(&AGILE) < task.cost(&Law::CORKE));
//! ```

use fuzzy_core::Engine;
use fuzzydrive::baselines::{MoveToPoint, MoveToPose};
use fuzzydrive::battery::{Battery, Score, Weights};
use fuzzydrive::controllers::Fuzzy;
use fuzzydrive::navigator::{Controller, NavigatorConfig};
use fuzzydrive::scenario::{ROBOT, Robot, Scenario};
use fuzzydrive::sim::Simulation;
use rayon::prelude::*;

use crate::Task;
use crate::optim::Bounds;
use crate::task::VectorSpace;

/// Go to the goal on every run of [`GoToGoal::battery`]; the cost is the [`Score`]'s mean run
/// cost under [`GoToGoal::weights`] (lower is better).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GoToGoal {
    /// The runs.
    pub battery: Battery,
    /// How each run is judged.
    pub weights: Weights<f64>,
    /// The robot (plant, limits, control period).
    pub robot: Robot<f64>,
    /// The navigator around the controller.
    pub nav: NavigatorConfig<f64>,
}

impl Default for GoToGoal {
    /// [`Battery::TUNING`], [`Weights::DEFAULT`], the paper's robot, the default navigator.
    fn default() -> Self {
        Self {
            battery: Battery::TUNING,
            weights: Weights::DEFAULT,
            robot: ROBOT,
            nav: NavigatorConfig::default(),
        }
    }
}

impl GoToGoal {
    /// The score of the controller that `make` builds for each scenario. The runs go in
    /// parallel (rayon; nested inside the optimiser's parallel candidates, so that one slow
    /// candidate does not hold a generation on one core) and are added up in battery order:
    /// the same score as [`Battery::score`], bit for bit.
    pub fn score<C: Controller<f64>>(&self, make: impl Fn(&Scenario<f64>) -> C + Sync) -> Score {
        let runs: Vec<_> = (0..self.battery.len())
            .into_par_iter()
            .filter_map(|i| self.battery.scenario(i))
            .map(|scenario| {
                let summary = Simulation::try_new(self.robot, scenario, self.nav, make(&scenario))
                    .ok()
                    .map(|sim| sim.run(|_| {}));
                (scenario, summary)
            })
            .collect();
        let mut score = Score::default();
        for (scenario, summary) in &runs {
            score.add(&self.robot, scenario, summary.as_ref(), &self.weights);
        }
        score.finish()
    }

    /// The score of a fuzzy engine: inputs angle error and distance, outputs right and left
    /// wheel speed ([`fuzzydrive::controllers::Fuzzy`]).
    pub fn score_engine<E: Engine<2, 2, Num = f64> + Sync>(&self, engine: &E) -> Score {
        self.score(|_| Fuzzy::new(engine))
    }
}

impl<E: Engine<2, 2, Num = f64> + Sync> Task<E> for GoToGoal {
    fn cost(&self, system: &E) -> f64 {
        self.score_engine(system).cost
    }
}

/// A classical go-to-goal law and its gains ([`fuzzydrive::baselines`]), as a tunable
/// system.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Law {
    /// [`MoveToPoint`]: v = k_v ρ, ω = k_h α.
    MoveToPoint {
        /// Speed gain, 1/s.
        k_v: f64,
        /// Heading gain, 1/s.
        k_h: f64,
    },
    /// [`MoveToPose`] towards the heading of the straight line from the start to the goal.
    MoveToPose {
        /// Distance gain.
        k_rho: f64,
        /// Angle-error gain.
        k_alpha: f64,
        /// Goal-heading gain (< 0).
        k_beta: f64,
    },
}

impl Law {
    /// Corke's move-to-point gains (0.5, 1.5), the examples' default.
    pub const CORKE: Self = Self::MoveToPoint { k_v: 0.5, k_h: 1.5 };
    /// The standard move-to-pose gains (1, 5, −2).
    pub const STANDARD_POSE: Self = Self::MoveToPose {
        k_rho: 1.0,
        k_alpha: 5.0,
        k_beta: -2.0,
    };

    /// The law's name as the examples and the CLI spell it.
    pub const fn name(&self) -> &'static str {
        match self {
            Self::MoveToPoint { .. } => "move-to-point",
            Self::MoveToPose { .. } => "move-to-pose",
        }
    }

    /// The gains, in the order of [`Law::names`].
    pub fn gains(&self) -> Vec<f64> {
        match *self {
            Self::MoveToPoint { k_v, k_h } => vec![k_v, k_h],
            Self::MoveToPose {
                k_rho,
                k_alpha,
                k_beta,
            } => vec![k_rho, k_alpha, k_beta],
        }
    }

    /// The gains' names.
    pub const fn names(&self) -> &'static [&'static str] {
        match self {
            Self::MoveToPoint { .. } => &["k_v", "k_h"],
            Self::MoveToPose { .. } => &["k_rho", "k_alpha", "k_beta"],
        }
    }

    /// The same law with `gains` (in the order of [`Law::names`]), if the law accepts them
    /// (finite, positive, and for move-to-pose the stability conditions of
    /// [`MoveToPose::try_new`]).
    pub fn with_gains(&self, gains: &[f64]) -> Option<Self> {
        let law = match (*self, gains) {
            (Self::MoveToPoint { .. }, &[k_v, k_h]) => Self::MoveToPoint { k_v, k_h },
            (Self::MoveToPose { .. }, &[k_rho, k_alpha, k_beta]) => Self::MoveToPose {
                k_rho,
                k_alpha,
                k_beta,
            },
            _ => return None,
        };
        law.controller(&Scenario::paper_case_a(), &ROBOT)
            .map(|_| law)
    }

    /// The controller for `scenario` on `robot` (`None` if the gains are rejected).
    pub fn controller(&self, scenario: &Scenario<f64>, robot: &Robot<f64>) -> Option<Classical> {
        match *self {
            Self::MoveToPoint { k_v, k_h } => MoveToPoint::try_new(robot.geometry, k_v, k_h)
                .ok()
                .map(Classical::Point),
            Self::MoveToPose {
                k_rho,
                k_alpha,
                k_beta,
            } => {
                let heading = (scenario.goal_y_m - scenario.start.y_m)
                    .atan2(scenario.goal_x_m - scenario.start.x_m);
                MoveToPose::try_new(robot.geometry, k_rho, k_alpha, k_beta, heading)
                    .ok()
                    .map(Classical::Pose)
            }
        }
    }

    /// The space of this law's gains: log-wide bounds around the published ones (move-to-point
    /// k_v, k_h in [0.05, 20]; move-to-pose k_ρ in [0.05, 20], k_α in [0.1, 40], k_β in
    /// [−20, −0.01]), starting from this law's gains; gains the law rejects are infeasible.
    pub fn space(self) -> VectorSpace<impl Fn(&[f64]) -> Option<Law> + Sync> {
        let pairs: &[(f64, f64)] = match self {
            Self::MoveToPoint { .. } => &[(0.05, 20.0), (0.05, 20.0)],
            Self::MoveToPose { .. } => &[(0.05, 20.0), (0.1, 40.0), (-20.0, -0.01)],
        };
        let bounds = Bounds::new(pairs).expect("the bounds above are ordered");
        VectorSpace::new(bounds, self.gains(), move |x: &[f64]| self.with_gains(x))
    }
}

/// A classical law's controller ([`Law::controller`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Classical {
    /// Move to point.
    Point(MoveToPoint<f64>),
    /// Move to pose.
    Pose(MoveToPose<f64>),
}

impl Controller<f64> for Classical {
    fn command(
        &mut self,
        e: &fuzzydrive::diffdrive::GoalErrors<f64>,
        p: &fuzzydrive::diffdrive::Pose<f64>,
    ) -> fuzzydrive::diffdrive::WheelSpeeds<f64> {
        match self {
            Self::Point(c) => c.command(e, p),
            Self::Pose(c) => c.command(e, p),
        }
    }
    fn reset(&mut self) {
        match self {
            Self::Point(c) => c.reset(),
            Self::Pose(c) => c.reset(),
        }
    }
}

impl Task<Law> for GoToGoal {
    fn cost(&self, law: &Law) -> f64 {
        // Gains that a scenario's controller rejects make the whole candidate infeasible.
        if self
            .battery
            .scenarios()
            .any(|s| law.controller(&s, &self.robot).is_none())
        {
            return f64::INFINITY;
        }
        self.score(|s| {
            law.controller(s, &self.robot)
                .unwrap_or(Classical::Point(MoveToPoint::corke(self.robot.geometry)))
        })
        .cost
    }
}
