//! Batteries of go-to-goal runs and the cost that judges a controller on one: the tuner's
//! closed-loop objective, and the comparisons in the README and `tests/`.
//!
//! A [`Battery`] is a list of [`Scenario`]s made from three families, all with the paper's
//! case-B disturbance scaled by [`Battery::noise_scale`]:
//!
//! * the paper's case B (from (0, 0) to (20 m, 15 m)), one run per seed;
//! * goals close by ([`Scenario::near_goal`]): 0.2 to 2 m away in 8 directions, from 4 headings,
//!   where a controller that cannot turn on the spot circles the goal;
//! * random starts and goals ([`Scenario::random`]), 5 to 30 m apart, any heading.
//!
//! [`Battery::score`] runs each scenario through the same [`Simulation`] (plant, navigator,
//! noise, judging on the true state) and folds each run's [`Summary`] into a [`Score`]: the
//! mean of [`Weights::run_cost`] and the means of what it combines. It is heap-free and
//! sequential; the tuner (`fuzzydrive_tune::goal::GoToGoal::score`) runs the same scenarios
//! in parallel and adds them up in the same order, for the same score bit for bit.
//!
//! ```
//! use fuzzydrive::battery::{Battery, Weights};
//! use fuzzydrive::baselines::MoveToPoint;
//! use fuzzydrive::controllers::{AGILE, Fuzzy};
//! use fuzzydrive::navigator::NavigatorConfig;
//! use fuzzydrive::scenario::ROBOT;
//! let battery = Battery { case_b: 1, near: 4, random: 3, ..Battery::TUNING };
//! let nav = NavigatorConfig::default();
//! let agile = battery.score(&ROBOT, &nav, &Weights::DEFAULT, |_| Fuzzy::new(&AGILE));
//! let point = battery.score(&ROBOT, &nav, &Weights::DEFAULT, |_| MoveToPoint::corke(ROBOT.geometry));
//! assert_eq!((agile.runs, agile.failures), (8, 0));
//! assert!(agile.cost < point.cost);
//! ```

use diffdrive::Float;

use crate::navigator::{Controller, NavigatorConfig};
use crate::scenario::{NEAR_GOALS, Robot, Scenario, case_b_disturbance_scaled};
use crate::sim::{Simulation, Summary};

/// A list of go-to-goal scenarios (see the [module docs](self)): `case_b` + `near` + `random`
/// runs, in that order.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Battery {
    /// Runs of the paper's case B, seeds `first_seed ..`.
    pub case_b: u32,
    /// Goals close by, spread evenly over the [`NEAR_GOALS`] of [`Scenario::near_goal`]
    /// (at most that many), seeds `first_seed ..`.
    pub near: u32,
    /// Random starts and goals, [`Scenario::random`] of seeds `first_seed ..`.
    pub random: u32,
    /// The first seed of each family.
    pub first_seed: u64,
    /// Every run's disturbance is case B's scaled by this (0: none).
    pub noise_scale: f64,
}

impl Battery {
    /// What `fuzzydrive tune --task go-to-goal` scores by default: 4 runs of case B, 32 goals
    /// close by and 28 random ones (64 runs, about 0.4 s of one core per candidate), at the
    /// paper's noise, seeds from 0.
    pub const TUNING: Self = Self {
        case_b: 4,
        near: 32,
        random: 28,
        first_seed: 0,
        noise_scale: 1.0,
    };

    /// What the README's before-and-after figures are measured on: 100 runs of case B, all
    /// 128 goals close by and 400 random ones, at the paper's noise, on seeds (from 10⁶)
    /// that no tuning run saw.
    pub const EVALUATION: Self = Self {
        case_b: 100,
        near: NEAR_GOALS as u32,
        random: 400,
        first_seed: 1_000_000,
        noise_scale: 1.0,
    };

    /// The number of runs.
    pub fn len(&self) -> usize {
        self.case_b as usize + self.near_count() + self.random as usize
    }

    /// `true` if there are no runs.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    fn near_count(&self) -> usize {
        (self.near as usize).min(NEAR_GOALS)
    }

    /// Run `i` (`None` past [`Battery::len`]).
    pub fn scenario(&self, i: usize) -> Option<Scenario<f64>> {
        let seed = |k: usize| self.first_seed.wrapping_add(k as u64);
        let (b, n) = (self.case_b as usize, self.near_count());
        let mut s = if i < b {
            Scenario::paper_case_b(seed(i))
        } else if i < b + n {
            let k = i - b;
            let mut s = Scenario::near_goal(k * NEAR_GOALS / n);
            s.seed = seed(k);
            s
        } else if i < self.len() {
            Scenario::random(seed(i - b - n))
        } else {
            return None;
        };
        s.disturbance = case_b_disturbance_scaled(self.noise_scale);
        Some(s)
    }

    /// The runs, in order.
    pub fn scenarios(&self) -> impl Iterator<Item = Scenario<f64>> + '_ {
        (0..self.len()).filter_map(|i| self.scenario(i))
    }

    /// Runs every scenario with the controller `make` builds for it and judges the runs with
    /// `weights`. A configuration the simulation rejects counts as a failed run.
    pub fn score<C: Controller<f64>>(
        &self,
        robot: &Robot<f64>,
        nav: &NavigatorConfig<f64>,
        weights: &Weights<f64>,
        mut make: impl FnMut(&Scenario<f64>) -> C,
    ) -> Score {
        let mut score = Score::default();
        for scenario in self.scenarios() {
            let summary = Simulation::try_new(*robot, scenario, *nav, make(&scenario))
                .ok()
                .map(|sim| sim.run(|_| {}));
            score.add(robot, &scenario, summary.as_ref(), weights);
        }
        score.finish()
    }
}

/// How one run is judged: each term is a ratio near 1 for a good run, times its weight.
///
/// * **time**: time to goal over [`Summary::time_lower_bound_s`] (the pure turn plus the
///   straight run at the wheel limit), ≥ 1;
/// * **path**: path length over the straight line up to the tolerance (ρ₀ − tolerance),
///   about 1 for a straight run;
/// * **effort**: [`Summary::control_effort`] over 2 ω_max² × the time bound (about 1 for a
///   run at the wheel limit);
/// * **smoothness**: [`Summary::command_variation`] over 2 ω_max (a start and a stop of both
///   wheels is 2; each reversal of a wheel at full speed adds 2);
/// * **failure**: added once for a run that does not reach the goal (whose time is then the
///   whole run).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Weights<T> {
    /// Weight of the time ratio.
    pub time: T,
    /// Weight of the path ratio.
    pub path: T,
    /// Weight of the effort ratio.
    pub effort: T,
    /// Weight of the command variation.
    pub smoothness: T,
    /// Penalty of a failed run.
    pub failure: T,
}

impl Weights<f64> {
    /// Time 1, path 1, effort 0.1, smoothness 0.1, failure 100: a failed run costs as much as
    /// a hundred slow ones; effort and smoothness break ties between controllers that are
    /// about as fast.
    pub const DEFAULT: Self = Self {
        time: 1.0,
        path: 1.0,
        effort: 0.1,
        smoothness: 0.1,
        failure: 100.0,
    };
}

/// The ratios of one run ([`Weights`] says what each is).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Ratios<T> {
    /// Time to goal (or run time, if not reached) over the lower bound.
    pub time: T,
    /// Path length over the straight line.
    pub path: T,
    /// Control effort over 2 ω_max² × the time bound.
    pub effort: T,
    /// Command variation over 2 ω_max.
    pub smoothness: T,
}

impl<T: Float> Ratios<T> {
    /// The ratios of `summary`, a run of `scenario` by `robot`.
    pub fn of(robot: &Robot<T>, scenario: &Scenario<T>, summary: &Summary<T>) -> Self {
        let w = robot.limits.max_radps();
        // A start within the tolerance has bound 0: judge it against one control period.
        let bound = summary.time_lower_bound_s.max_of(robot.control_period_s);
        // The path ends where the tolerance is first entered: compare it with the line up to there.
        let line = (scenario.straight_line_m() - scenario.tolerance_m).max_of(scenario.tolerance_m);
        let time = summary.time_to_goal_s.unwrap_or(summary.duration_s);
        Self {
            time: time / bound,
            path: summary.path_length_m / line,
            effort: summary.control_effort / (T::TWO * w * w * bound),
            smoothness: summary.command_variation / (T::TWO * w),
        }
    }
}

impl<T: Float> Weights<T> {
    /// The cost of one run: the weighted ratios, plus the failure penalty if it did not reach
    /// the goal.
    pub fn run_cost(&self, r: &Ratios<T>, reached: bool) -> T {
        let fail = if reached { T::ZERO } else { self.failure };
        self.time * r.time
            + self.path * r.path
            + self.effort * r.effort
            + self.smoothness * r.smoothness
            + fail
    }
}

/// A battery's result: the mean cost and the means it combines.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Score {
    /// The mean of [`Weights::run_cost`] over the runs (+∞ for a run whose metrics are not
    /// finite, 0 for an empty battery).
    pub cost: f64,
    /// Runs.
    pub runs: u32,
    /// Runs that did not reach the goal (a rejected configuration counts as one).
    pub failures: u32,
    /// Mean time ratio of the runs that reached the goal.
    pub time_ratio: f64,
    /// Mean path ratio of the runs that reached the goal.
    pub path_ratio: f64,
    /// Mean effort ratio over all runs.
    pub effort_ratio: f64,
    /// Mean command-variation ratio over all runs.
    pub smoothness_ratio: f64,
    /// Mean time to goal of the runs that reached it, s.
    pub mean_time_s: f64,
}

impl Score {
    /// Adds one run (`None`: the simulation rejected its configuration).
    pub fn add(
        &mut self,
        robot: &Robot<f64>,
        scenario: &Scenario<f64>,
        summary: Option<&Summary<f64>>,
        weights: &Weights<f64>,
    ) {
        self.runs += 1;
        let Some(summary) = summary else {
            self.failures += 1;
            self.cost += weights.failure;
            return;
        };
        let r = Ratios::of(robot, scenario, summary);
        let c = weights.run_cost(&r, summary.reached);
        self.cost += if c.is_finite() { c } else { f64::INFINITY };
        self.effort_ratio += r.effort;
        self.smoothness_ratio += r.smoothness;
        match summary.time_to_goal_s.filter(|_| summary.reached) {
            Some(t) => {
                self.time_ratio += r.time;
                self.path_ratio += r.path;
                self.mean_time_s += t;
            }
            None => self.failures += 1,
        }
    }

    /// Turns the sums of [`Score::add`] into means.
    pub fn finish(mut self) -> Self {
        let n = f64::from(self.runs.max(1));
        let reached = f64::from((self.runs - self.failures).max(1));
        self.cost /= n;
        self.effort_ratio /= n;
        self.smoothness_ratio /= n;
        self.time_ratio /= reached;
        self.path_ratio /= reached;
        self.mean_time_s /= reached;
        self
    }

    /// The share of runs that reached the goal.
    pub fn success_rate(&self) -> f64 {
        f64::from(self.runs - self.failures) / f64::from(self.runs.max(1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::baselines::MoveToPoint;
    use crate::scenario::ROBOT;

    #[test]
    fn runs_in_order_case_b_then_near_then_random() {
        let b = Battery {
            case_b: 2,
            near: 4,
            random: 3,
            first_seed: 10,
            noise_scale: 2.0,
        };
        assert_eq!(b.len(), 9);
        let noisy = |mut s: Scenario<f64>| {
            s.disturbance = case_b_disturbance_scaled(2.0);
            s
        };
        let near = |i: usize, seed| {
            let mut s = Scenario::near_goal(i);
            s.seed = seed;
            noisy(s)
        };
        assert_eq!(b.scenario(1), Some(noisy(Scenario::paper_case_b(11))));
        assert_eq!(b.scenario(2), Some(near(0, 10)));
        assert_eq!(b.scenario(3), Some(near(32, 11)));
        assert_eq!(b.scenario(5), Some(near(96, 13)));
        assert_eq!(b.scenario(8), Some(noisy(Scenario::random(12))));
        assert_eq!(b.scenario(9), None);
        assert_eq!(b.scenarios().count(), 9);
        // At most every goal close by, once.
        let all = Battery { near: 1000, ..b };
        assert_eq!(all.len(), 2 + NEAR_GOALS + 3);
        assert!(
            !all.is_empty()
                && Battery {
                    case_b: 0,
                    near: 0,
                    random: 0,
                    ..b
                }
                .is_empty()
        );
    }

    #[test]
    fn a_run_costs_its_weighted_ratios_and_a_failure_its_penalty() {
        let scenario = Scenario::near_goal(70);
        let nav = NavigatorConfig::default();
        let point = MoveToPoint::corke(ROBOT.geometry);
        let summary = Simulation::try_new(ROBOT, scenario, nav, point)
            .unwrap()
            .run(|_| {});
        assert!(summary.reached);
        let w = Weights::DEFAULT;
        let r = Ratios::of(&ROBOT, &scenario, &summary);
        assert!(
            r.time > 1.0 && r.path > 0.9 && r.effort > 0.0 && r.smoothness > 0.0,
            "{r:?}"
        );
        let expected = r.time + r.path + 0.1 * (r.effort + r.smoothness);
        assert!((w.run_cost(&r, true) - expected).abs() < 1e-12);
        assert!((w.run_cost(&r, false) - expected - 100.0).abs() < 1e-12);
        let mut score = Score::default();
        score.add(&ROBOT, &scenario, Some(&summary), &w);
        score.add(&ROBOT, &scenario, None, &w);
        let score = score.finish();
        assert_eq!((score.runs, score.failures), (2, 1));
        assert!((score.cost - (expected + 100.0) / 2.0).abs() < 1e-12);
        assert!((score.time_ratio - r.time).abs() < 1e-12);
        assert!((score.mean_time_s - summary.time_to_goal_s.unwrap()).abs() < 1e-12);
        assert!((score.success_rate() - 0.5).abs() < 1e-15);
    }
}
