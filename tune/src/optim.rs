//! The optimiser core: minimise a cost over a bounded vector, seeded and parallel.
//!
//! Any bounded parameter vector can be tuned: membership-function parameters
//! ([`crate::FisSpace`]) or a classical law's gains, on the same cost and budget. The
//! optimisers come from the `metaheuristics-nature` crate, whose random streams (one per
//! individual) give the same result on one thread or many; the population is evaluated in
//! parallel with rayon. The first individual is the starting point, so the result is never
//! worse than the start.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use metaheuristics_nature as mh;
use rand_core::{Rng as _, SeedableRng as _};
use rand_xoshiro::Xoshiro256PlusPlus;

use crate::TuneError;

/// The stack of each worker thread of the optimiser's pool.
const WORKER_STACK_BYTES: usize = 32 << 20;

/// Per-coordinate bounds `[lo, hi]`, finite, `lo <= hi` (`lo == hi` fixes a coordinate).
#[derive(Clone, Debug, PartialEq)]
pub struct Bounds {
    pairs: Vec<[f64; 2]>,
}

impl Bounds {
    /// Bounds from `(lo, hi)` pairs.
    ///
    /// # Errors
    /// [`TuneError::Bound`] naming coordinate `#i` if a bound is not finite or `lo > hi`.
    pub fn new(pairs: &[(f64, f64)]) -> Result<Self, TuneError> {
        for (i, &(lo, hi)) in pairs.iter().enumerate() {
            check_pair(&format!("#{i}"), lo, hi)?;
        }
        Ok(Self {
            pairs: pairs.iter().map(|&(lo, hi)| [lo, hi]).collect(),
        })
    }

    /// The number of coordinates.
    pub fn dim(&self) -> usize {
        self.pairs.len()
    }

    /// Bound `i` as `(lo, hi)`.
    pub fn get(&self, i: usize) -> Option<(f64, f64)> {
        self.pairs.get(i).map(|&[lo, hi]| (lo, hi))
    }

    /// `x` limited to the bounds (a NaN coordinate becomes `lo`).
    pub fn clamp(&self, x: &[f64]) -> Vec<f64> {
        x.iter()
            .zip(&self.pairs)
            .map(|(&v, &[lo, hi])| if v.is_nan() { lo } else { v.clamp(lo, hi) })
            .collect()
    }
}

/// Checks one bound pair; `name` names it in the error.
pub(crate) fn check_pair(name: &str, lo: f64, hi: f64) -> Result<(), TuneError> {
    if !lo.is_finite() || !hi.is_finite() {
        return Err(TuneError::Bound {
            parameter: name.to_owned(),
            reason: format!("[{lo}, {hi}] is not finite"),
        });
    }
    if lo > hi {
        return Err(TuneError::Bound {
            parameter: name.to_owned(),
            reason: format!("lower bound {lo} is above upper bound {hi}"),
        });
    }
    Ok(())
}

/// A global optimiser.
///
/// Measured on this project's costs (README "Tuning"): CMA-ES and DE do well; the crate's
/// PSO and TLBO are offered for comparison only. Its PSO has no velocity memory (the
/// inertia term multiplies the position, which pulls every particle towards 0), and its
/// TLBO steps by a factor drawn from [1, dim) where the method draws from [0, 1), so most
/// of its candidates land on the bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Optimizer {
    /// CMA-ES (the `cmaes` crate), run in coordinates scaled to [0, 1] per bound, with a
    /// start step of [`Settings::spread`] (0.3 if `None`); a candidate outside the box is
    /// evaluated at its nearest point in the box plus its squared scaled distance from it.
    Cmaes,
    /// Differential evolution (Storn & Price), `metaheuristics_nature::De`, strategy
    /// DE/best/1/bin with F = 0.6 and CR = 0.9 (the crate's defaults).
    De,
    /// Particle swarm optimisation, `metaheuristics_nature::Pso` (the crate's defaults).
    Pso,
    /// Teaching–learning-based optimisation, `metaheuristics_nature::Tlbo` (no settings;
    /// two evaluations per individual and generation).
    Tlbo,
}

impl Optimizer {
    /// Every optimiser, the default (DE) first.
    pub const ALL: [Self; 4] = [Self::De, Self::Cmaes, Self::Pso, Self::Tlbo];

    /// The name used on the command line and in reports.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Cmaes => "cmaes",
            Self::De => "de",
            Self::Pso => "pso",
            Self::Tlbo => "tlbo",
        }
    }

    /// The optimiser called `name` (case-insensitive).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|o| o.name().eq_ignore_ascii_case(name))
    }
}

/// How to run an optimiser.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    /// The optimiser.
    pub optimizer: Optimizer,
    /// The most cost evaluations (the last generation may end up to one population short of
    /// it; never over).
    pub budget: usize,
    /// The seed: the same seed gives the same result, whatever the thread count.
    pub seed: u64,
    /// Worker threads (`None`: rayon's default, one per core).
    pub threads: Option<usize>,
    /// Individuals per generation (`None`: `2·dim + 10`, at most 40 and at most a quarter
    /// of the budget, at least 4).
    pub population: Option<usize>,
    /// How far the first population spreads around the start: each coordinate is normal
    /// with this share of its bound's width as standard deviation (clamped into the bound);
    /// `None`: uniform over the bounds.
    pub spread: Option<f64>,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            optimizer: Optimizer::De,
            budget: 2000,
            seed: 1,
            threads: None,
            population: None,
            spread: Some(0.1),
        }
    }
}

/// Where a run is, reported once per generation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    /// Cost evaluations so far.
    pub evaluations: usize,
    /// The budget.
    pub budget: usize,
    /// The best cost so far.
    pub best_cost: f64,
    /// Seconds since the start.
    pub elapsed_s: f64,
}

/// The result of [`minimize`].
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// The best vector found.
    pub x: Vec<f64>,
    /// Its cost.
    pub cost: f64,
    /// The cost of the starting vector.
    pub initial_cost: f64,
    /// Cost evaluations made (the starting vector's included).
    pub evaluations: usize,
    /// Wall-clock seconds.
    pub seconds: f64,
}

/// The cost as the optimiser sees it: clamped into the bounds, NaN read as +∞, counted.
struct Objective<'a, C> {
    cost: &'a C,
    bound: Vec<[f64; 2]>,
    count: AtomicUsize,
}

impl<C: Fn(&[f64]) -> f64 + Sync> Objective<'_, C> {
    fn eval(&self, x: &[f64]) -> f64 {
        self.count.fetch_add(1, Ordering::Relaxed);
        let x: Vec<f64> = x
            .iter()
            .zip(&self.bound)
            .map(|(&v, &[lo, hi])| if v.is_nan() { lo } else { v.clamp(lo, hi) })
            .collect();
        let y = (self.cost)(&x);
        if y.is_nan() { f64::INFINITY } else { y }
    }
}

impl<C: Fn(&[f64]) -> f64 + Sync> mh::Bounded for Objective<'_, C> {
    fn bound(&self) -> &[[f64; 2]] {
        &self.bound
    }
}

impl<C: Fn(&[f64]) -> f64 + Sync> mh::ObjFunc for Objective<'_, C> {
    type Ys = f64;
    fn fitness(&self, xs: &[f64]) -> f64 {
        self.eval(xs)
    }
}

/// Evaluations one generation of `optimizer` makes with `pop` individuals.
const fn per_generation(optimizer: Optimizer, pop: usize) -> usize {
    match optimizer {
        Optimizer::Cmaes | Optimizer::De | Optimizer::Pso => pop,
        Optimizer::Tlbo => 2 * pop,
    }
}

/// Minimises `cost` over `bounds` from `x0` (clamped into the bounds): the first individual
/// is `x0`, the others spread around it as [`Settings::spread`] says (seeded). `progress` is called after the first
/// population and after each generation.
///
/// # Errors
/// [`TuneError::NothingToTune`] for zero coordinates; [`TuneError::Setting`] for a budget
/// smaller than 2, zero threads or population, or `x0` of the wrong length.
pub fn minimize<C>(
    cost: C,
    bounds: &Bounds,
    x0: &[f64],
    settings: &Settings,
    progress: &mut (dyn FnMut(&Progress) + Send),
) -> Result<Outcome, TuneError>
where
    C: Fn(&[f64]) -> f64 + Sync,
{
    let dim = bounds.dim();
    if dim == 0 {
        return Err(TuneError::NothingToTune);
    }
    if x0.len() != dim {
        return Err(TuneError::Setting {
            name: "start",
            reason: format!("{} coordinates where the bounds have {dim}", x0.len()),
        });
    }
    if settings.budget < 2 {
        return Err(TuneError::Setting {
            name: "budget",
            reason: format!("{} evaluations: at least 2 are needed", settings.budget),
        });
    }
    let pop = settings
        .population
        .unwrap_or_else(|| (2 * dim + 10).min(40).min(settings.budget / 4).max(4));
    if pop < 2 {
        return Err(TuneError::Setting {
            name: "population",
            reason: format!("{pop} individuals: at least 2 are needed"),
        });
    }
    let pool = match settings.threads {
        Some(0) => {
            return Err(TuneError::Setting {
                name: "threads",
                reason: "0 threads: at least 1 is needed".into(),
            });
        }
        threads => rayon::ThreadPoolBuilder::new()
            .num_threads(threads.unwrap_or(0))
            // A candidate is a whole system, copied by value: a hybrid one in the tool's
            // standard tier is some 300 KB (two engines), more than rayon's 2 MB stacks hold
            // in the copies a cost function makes.
            .stack_size(WORKER_STACK_BYTES)
            .build()
            .map_err(|e| TuneError::Setting {
                name: "threads",
                reason: e.to_string(),
            })?,
    };
    let start = Instant::now();
    let objective = Objective {
        cost: &cost,
        bound: bounds.pairs.clone(),
        count: AtomicUsize::new(0),
    };
    let x0 = bounds.clamp(x0);
    let pop = pop.min(settings.budget);
    if settings.optimizer == Optimizer::Cmaes {
        let outcome = pool.install(|| cma_es(&objective, bounds, &x0, settings, pop, progress));
        return Ok(Outcome {
            seconds: start.elapsed().as_secs_f64(),
            ..outcome
        });
    }
    // The first population: the start and uniform samples from our own seeded stream.
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(settings.seed);
    let mut individuals = vec![x0.clone()];
    while individuals.len() < pop {
        individuals.push(
            bounds
                .pairs
                .iter()
                .zip(&x0)
                .map(|(&[lo, hi], &x)| match settings.spread {
                    Some(s) => (x + s * (hi - lo) * normal(&mut rng)).clamp(lo, hi),
                    None => lo + (hi - lo) * unit(&mut rng),
                })
                .collect(),
        );
    }
    let budget = settings.budget;
    let per_gen = per_generation(settings.optimizer, pop);
    let outcome = pool.install(|| {
        use rayon::prelude::*;
        let costs: Vec<f64> = individuals.par_iter().map(|x| objective.eval(x)).collect();
        let initial_cost = costs[0];
        let task = |ctx: &mh::Ctx<Objective<'_, C>>| {
            ctx.func.count.load(Ordering::Relaxed) + per_gen > budget
        };
        let callback = |ctx: &mh::Ctx<Objective<'_, C>>| {
            progress(&Progress {
                evaluations: ctx.func.count.load(Ordering::Relaxed),
                budget,
                best_cost: ctx.best.get_eval(),
                elapsed_s: start.elapsed().as_secs_f64(),
            });
        };
        let pool = mh::Pool::Ready {
            pool: individuals,
            pool_y: costs,
        };
        let seed = settings.seed;
        let solver = match settings.optimizer {
            Optimizer::De | Optimizer::Cmaes => {
                mh::Solver::build_boxed(mh::De::default(), objective)
            }
            Optimizer::Pso => mh::Solver::build_boxed(mh::Pso::default(), objective),
            Optimizer::Tlbo => mh::Solver::build_boxed(mh::Tlbo, objective),
        }
        .seed(seed)
        .pop_num(pop)
        .init_pool(pool)
        .task(task)
        .callback(callback)
        .solve();
        let (x, &cost) = solver.as_best();
        let x = bounds.clamp(x);
        Outcome {
            cost,
            x,
            initial_cost,
            evaluations: solver.func().count.load(Ordering::Relaxed),
            seconds: 0.0,
        }
    });
    Ok(Outcome {
        seconds: start.elapsed().as_secs_f64(),
        ..outcome
    })
}

/// CMA-ES in the unit box: see [`Optimizer::Cmaes`].
fn cma_es<C: Fn(&[f64]) -> f64 + Sync>(
    objective: &Objective<'_, C>,
    bounds: &Bounds,
    x0: &[f64],
    settings: &Settings,
    pop: usize,
    progress: &mut (dyn FnMut(&Progress) + Send),
) -> Outcome {
    let start = Instant::now();
    let scale = |u: &[f64]| -> (Vec<f64>, f64) {
        let mut outside = 0.0;
        let x = u
            .iter()
            .zip(&bounds.pairs)
            .map(|(&u, &[lo, hi])| {
                let c = if u.is_nan() { 0.0 } else { u.clamp(0.0, 1.0) };
                outside += (u - c) * (u - c);
                lo + (hi - lo) * c
            })
            .collect();
        (x, outside)
    };
    let u0: Vec<f64> = x0
        .iter()
        .zip(&bounds.pairs)
        .map(|(&x, &[lo, hi])| if hi > lo { (x - lo) / (hi - lo) } else { 0.5 })
        .collect();
    let initial_cost = objective.eval(x0);
    let f = |u: &cmaes::DVector<f64>| {
        let (x, outside) = scale(u.as_slice());
        objective.eval(&x) + outside
    };
    let remaining = settings.budget.saturating_sub(1);
    let built = cmaes::CMAESOptions::new(u0, settings.spread.unwrap_or(0.3))
        .population_size(pop.min(remaining).max(2))
        .max_function_evals(remaining)
        .seed(settings.seed)
        .tol_fun(0.0)
        .tol_fun_rel(0.0)
        .tol_x(1e-12)
        .build(f);
    let (mut best_x, mut best) = (x0.to_vec(), initial_cost);
    if let Ok(mut cma) = built {
        loop {
            let done = cma.next_parallel();
            if let Some(b) = cma.overall_best_individual() {
                // Its value includes the distance term; the cost of its nearest point in the
                // box is the value without it.
                let (x, outside) = scale(b.point.as_slice());
                if b.value - outside < best {
                    best = b.value - outside;
                    best_x = x;
                }
            }
            progress(&Progress {
                evaluations: objective.count.load(Ordering::Relaxed),
                budget: settings.budget,
                best_cost: best,
                elapsed_s: start.elapsed().as_secs_f64(),
            });
            // The remaining budget may be smaller than a generation: stop before it.
            if done.is_some() || objective.count.load(Ordering::Relaxed) + pop > settings.budget {
                break;
            }
        }
    }
    Outcome {
        x: best_x,
        cost: best,
        initial_cost,
        evaluations: objective.count.load(Ordering::Relaxed),
        seconds: 0.0,
    }
}

/// A uniform number in [0, 1) from the top 53 bits.
fn unit(rng: &mut Xoshiro256PlusPlus) -> f64 {
    #[expect(clippy::cast_precision_loss, reason = "53 bits convert exactly")]
    let v = (rng.next_u64() >> 11) as f64;
    v / (1u64 << 53) as f64
}

/// A standard normal number (Box–Muller).
fn normal(rng: &mut Xoshiro256PlusPlus) -> f64 {
    let u = 1.0 - unit(rng);
    let v = unit(rng);
    (-2.0 * u.ln()).sqrt() * (core::f64::consts::TAU * v).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere(x: &[f64]) -> f64 {
        x.iter().map(|v| (v - 0.3) * (v - 0.3)).sum()
    }

    #[test]
    fn every_optimiser_finds_a_sphere_minimum_and_repeats_itself() {
        let bounds = Bounds::new(&[(-1.0, 1.0); 4]).unwrap();
        for optimizer in Optimizer::ALL {
            let run = |threads| {
                let settings = Settings {
                    optimizer,
                    budget: 3000,
                    seed: 7,
                    threads: Some(threads),
                    ..Settings::default()
                };
                minimize(sphere, &bounds, &[0.9; 4], &settings, &mut |_| {}).unwrap()
            };
            let one = run(1);
            // The crate's PSO and TLBO are flawed (see `Optimizer`): never worse than the
            // start, no more is asked of them.
            if matches!(optimizer, Optimizer::Cmaes | Optimizer::De) {
                assert!(one.cost < 1e-3, "{optimizer:?}: {}", one.cost);
            }
            assert!(one.cost <= one.initial_cost, "{optimizer:?}");
            assert!(one.evaluations <= 3000, "{}", one.evaluations);
            assert!((one.initial_cost - 1.44).abs() < 1e-12);
            let two = run(2);
            assert_eq!((one.x, one.cost), (two.x, two.cost), "{optimizer:?}");
        }
    }

    #[test]
    fn bad_settings_are_named() {
        let bounds = Bounds::new(&[(0.0, 1.0)]).unwrap();
        let s = |budget, threads| Settings {
            budget,
            threads,
            ..Settings::default()
        };
        let e = minimize(sphere, &bounds, &[0.5], &s(1, None), &mut |_| {}).unwrap_err();
        assert!(e.to_string().starts_with("budget: "), "{e}");
        let e = minimize(sphere, &bounds, &[0.5], &s(10, Some(0)), &mut |_| {}).unwrap_err();
        assert!(e.to_string().starts_with("threads: "), "{e}");
        let e = Bounds::new(&[(0.0, 1.0), (2.0, 1.0)]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "bound of #1: lower bound 2 is above upper bound 1"
        );
        let empty = Bounds::new(&[]).unwrap();
        let e = minimize(sphere, &empty, &[], &s(10, None), &mut |_| {}).unwrap_err();
        assert_eq!(e, TuneError::NothingToTune);
    }
}

#[cfg(test)]
mod parallel {
    use super::*;

    /// Costs are evaluated on several threads at once: a cost that sleeps 2 ms runs about
    /// twice as fast on 2 threads as on 1 (sleeping measures it even on a busy machine).
    #[test]
    fn costs_run_in_parallel() {
        let bounds = Bounds::new(&[(-1.0, 1.0); 3]).unwrap();
        let slow = |x: &[f64]| {
            std::thread::sleep(std::time::Duration::from_millis(2));
            x.iter().map(|v| v * v).sum()
        };
        for optimizer in [Optimizer::De, Optimizer::Cmaes] {
            let time = |threads| {
                let s = Settings {
                    optimizer,
                    budget: 200,
                    threads: Some(threads),
                    population: Some(20),
                    ..Settings::default()
                };
                minimize(slow, &bounds, &[0.5; 3], &s, &mut |_| {})
                    .unwrap()
                    .seconds
            };
            let (one, four) = (time(1), time(4));
            assert!(
                four < 0.6 * one,
                "{optimizer:?}: {one} s on 1 thread, {four} s on 4"
            );
        }
    }
}
