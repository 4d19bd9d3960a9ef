//! `fuzzydrive bench`: how long one inference of a model takes on this machine.

use std::hint::black_box;
use std::time::Instant;

use fuzzy_core::{Engine, Real};
use rand_core::{Rng as _, SeedableRng as _};
use rand_xoshiro::Xoshiro256PlusPlus;

/// The seed of the benchmark's inputs: every run, on every machine, times the same inputs.
pub const SEED: u64 = 0x5EED_F022_D21E;

/// Timing of one model.
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    /// Distinct input vectors, cycled through.
    pub inputs: usize,
    /// Inferences per round.
    pub iterations: u64,
    /// Nanoseconds per inference in each round, sorted.
    pub rounds_ns: Vec<f64>,
}

impl Report {
    /// The median over the rounds.
    pub fn median_ns(&self) -> f64 {
        let n = self.rounds_ns.len();
        if n == 0 {
            return f64::NAN;
        }
        if n % 2 == 1 {
            self.rounds_ns[n / 2]
        } else {
            (self.rounds_ns[n / 2 - 1] + self.rounds_ns[n / 2]) / 2.0
        }
    }
}

/// `count` input vectors drawn uniformly from each input's range with the fixed [`SEED`]
/// (entries past the engine's inputs are 0).
pub fn inputs<T: Real, E, const NI: usize, const NO: usize>(
    engine: &E,
    count: usize,
) -> Vec<[T; NI]>
where
    E: Engine<NI, NO, Num = T>,
{
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(SEED);
    (0..count)
        .map(|_| {
            let mut x = [T::ZERO; NI];
            for (i, xi) in x.iter_mut().enumerate().take(engine.input_count()) {
                // 53 random bits → [0, 1).
                let u = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
                let (lo, hi) = engine.input_range(i).unwrap_or((T::ZERO, T::ZERO));
                *xi = T::from_f64(lo.to_f64() + (hi.to_f64() - lo.to_f64()) * u);
            }
            x
        })
        .collect()
}

/// Times `iterations` inferences of `engine` over [`inputs`]`(engine, n_inputs)`, `rounds`
/// times after one warm-up round. Every output is fed to [`black_box`], so nothing is
/// optimised away.
pub fn run<T: Real, E, const NI: usize, const NO: usize>(
    engine: &E,
    n_inputs: usize,
    iterations: u64,
    rounds: usize,
) -> Report
where
    E: Engine<NI, NO, Num = T>,
{
    let xs = inputs(engine, n_inputs.max(1));
    let round = || {
        let start = Instant::now();
        let mut left = iterations;
        while left > 0 {
            for x in xs.iter().take(usize::try_from(left).unwrap_or(usize::MAX)) {
                black_box(engine.eval(black_box(x)));
            }
            left = left.saturating_sub(xs.len() as u64);
        }
        start.elapsed().as_secs_f64() * 1e9 / iterations.max(1) as f64
    };
    round();
    let mut rounds_ns: Vec<f64> = (0..rounds.max(1)).map(|_| round()).collect();
    rounds_ns.sort_by(f64::total_cmp);
    Report {
        inputs: xs.len(),
        iterations,
        rounds_ns,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::parse_text;

    const TWO_IN: &str = "[System]\nName='t'\nType='mamdani'\nVersion=2.0\nNumInputs=2\n\
        NumOutputs=1\nNumRules=1\nAndMethod='min'\nOrMethod='max'\nImpMethod='min'\n\
        AggMethod='max'\nDefuzzMethod='centroid'\n\n[Input1]\nName='a'\nRange=[-2 3]\n\
        NumMFs=1\nMF1='x':'trimf',[-2 0 3]\n\n[Input2]\nName='b'\nRange=[10 20]\nNumMFs=1\n\
        MF1='y':'trimf',[10 15 20]\n\n[Output1]\nName='z'\nRange=[0 1]\nNumMFs=1\n\
        MF1='s':'trimf',[0 0.5 1]\n\n[Rules]\n1 1, 1 (1) : 1\n";

    #[test]
    fn inputs_are_fixed_and_in_range() {
        let m = parse_text::<f64>(TWO_IN, "test").unwrap();
        let a = inputs(&*m, 500);
        assert_eq!(a, inputs(&*m, 500), "same seed, same inputs");
        for x in &a {
            assert!(
                (-2.0..3.0).contains(&x[0]) && (10.0..20.0).contains(&x[1]),
                "{x:?}"
            );
            assert!(x[2..].iter().all(|&v| v == 0.0));
        }
        // Spread over the ranges, not stuck at one end.
        let mean = a.iter().map(|x| x[1]).sum::<f64>() / 500.0;
        assert!((mean - 15.0).abs() < 0.5, "{mean}");
    }

    #[test]
    fn report_counts_and_median() {
        let m = parse_text::<f64>(TWO_IN, "test").unwrap();
        let r = run(&*m, 7, 20, 3);
        assert_eq!((r.inputs, r.iterations, r.rounds_ns.len()), (7, 20, 3));
        assert!(r.rounds_ns.windows(2).all(|w| w[0] <= w[1]));
        assert!(r.median_ns() > 0.0 && r.median_ns().is_finite());
        assert_eq!(r.median_ns().to_bits(), r.rounds_ns[1].to_bits());
    }
}
