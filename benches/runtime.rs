//! A model read at run time against the same model as types, in interleaved rounds.
//!
//! For each model, four engines of it over the same 1024 inputs: its typed engine
//! (capacities and operators in the types, as `fuzzydrive codegen` writes it; for the seed
//! controller a `const` item, whose configuration the optimiser folds into the code that calls
//! it, as in a firmware; the grids, built by a function, are held in a variable), the same
//! typed engine through a reference the optimiser cannot see through (its configuration read
//! as data), and the [`Fis`](fuzzy_core::fis::Fis) that `fuzzydrive` builds from its `.fis` text (operators chosen at run time) in
//! the tool's standard tier ([`StandardFis`]; models of at most 256 rules) and its large
//! tier ([`LargeFis`]). The rounds go engine by engine in turn, so that the machine's drift
//! (2–4× over hours here) falls on all of them alike; the ratio is the median of the
//! per-round ratios.
//!
//! The models: the controller of `conformance/exact/seed.fis` (`controllers::SEED`, 2 inputs
//! of 3 terms, 2 outputs, 9 rules) and a ladder of full rule grids (triangular partitions,
//! one output, min/max, exact centroid) with 9, 49, 125, 343 and 625 rules.
//!
//! ```text
//! cargo bench --bench runtime                         # the Markdown table
//! cargo bench --bench runtime -- --rounds 1 --json    # one round, one JSON line per engine
//! cargo bench --bench runtime -- --write-models DIR   # each model as DIR/NAME.fis, with its
//!                                                     # inputs as DIR/NAME.inputs (for
//!                                                     # benches/peers/run.sh)
//! ```
#![allow(missing_docs, reason = "a benchmark binary")]

use std::hint::black_box;
use std::time::Instant;

use fuzzy_core::fis::{LargeFis, StandardFis, write_mamdani};
use fuzzy_core::{
    Defuzz, Engine, Literal, Mamdani, Max, Mf, Min, Name, NoMath, Ops, Options, Rule, Term,
    Variable,
};
use fuzzydrive::controllers::{PaperController, SEED};

/// The number of distinct input vectors, cycled through.
const INPUTS: usize = 1024;

/// `count` points of the R_d sequence (Roberts 2018) over `ranges`: point `i` has coordinate
/// `k` at `frac(0.5 + i / g^(k+1))` of range `k`, `g` the positive root of `x^(d+1) = x + 1`.
/// Low-discrepancy: it covers the input space evenly without clustering.
fn inputs<const NI: usize>(ranges: &[(f64, f64)]) -> Vec<[f64; NI]> {
    let d = ranges.len() as i32;
    let mut g = 2.0_f64;
    for _ in 0..50 {
        g -= (g.powi(d + 1) - g - 1.0) / (f64::from(d + 1) * g.powi(d) - 1.0);
    }
    (0..INPUTS)
        .map(|i| {
            let mut x = [0.0; NI];
            for (k, (xk, &(lo, hi))) in x.iter_mut().zip(ranges).enumerate() {
                let u = (0.5 + i as f64 / g.powi(k as i32 + 1)).fract();
                *xk = lo + (hi - lo) * u;
            }
            x
        })
        .collect()
}

/// The seed controller as `const` items, one per defuzzifier of the table.
const SEED_EXACT: PaperController<f64> = seed(Defuzz::ExactCentroid);
const SEED_101: PaperController<f64> = seed(Defuzz::Centroid { points: 101 });
const SEED_1000: PaperController<f64> = seed(Defuzz::Centroid { points: 1000 });

const fn seed(defuzz: Defuzz) -> PaperController<f64> {
    SEED.with_options(Options {
        defuzz,
        ..SEED.options()
    })
}

/// Nanoseconds per inference of one pass of `reps` × the inputs, `eval` an engine's `eval`.
fn time<F: Fn(&[f64; NI]) -> [f64; NO], const NI: usize, const NO: usize>(
    eval: &F,
    xs: &[[f64; NI]],
    reps: usize,
) -> f64 {
    let start = Instant::now();
    for _ in 0..reps {
        for x in xs {
            black_box(eval(black_box(x)));
        }
    }
    start.elapsed().as_secs_f64() * 1e9 / (reps * xs.len()) as f64
}

/// A row of results: per engine, the ns per inference of every round.
struct Row {
    model: String,
    rules: usize,
    defuzz: &'static str,
    engines: Vec<(&'static str, Vec<f64>)>,
}

/// Times `typed` (its `eval` as `typed_eval`: a `const` item's, called by name, folds) against
/// the same model read from `text` in both tiers (the standard tier only if the model fits
/// it), `rounds` interleaved rounds.
fn compare<E, F, const NI: usize, const NO: usize>(
    model: &str,
    defuzz: &'static str,
    (typed, typed_eval): (&E, F),
    text: &str,
    rounds: usize,
) -> Row
where
    E: Engine<NI, NO, Num = f64>,
    F: Fn(&[f64; NI]) -> [f64; NO],
{
    let d = match defuzz {
        "exact" => Defuzz::ExactCentroid,
        "101" => Defuzz::Centroid { points: 101 },
        _ => Defuzz::Centroid { points: 1000 },
    };
    // Beyond the standard tier's capacities: no standard-tier engine (any other error fails).
    let standard = match <StandardFis>::parse(text) {
        Ok(f) => Some(Box::new(f.with_defuzz(d).expect("defuzzifier"))),
        Err(e) if matches!(e.kind, fuzzy_core::fis::FisErrorKind::TooMany { .. }) => None,
        Err(e) => panic!("{model}: {e}"),
    };
    let large = Box::new(
        <LargeFis>::parse(text)
            .expect("the model reads in the large tier")
            .with_defuzz(d)
            .expect("defuzzifier"),
    );
    let ranges: Vec<(f64, f64)> = (0..typed.input_count())
        .map(|i| typed.input_range(i).expect("range"))
        .collect();
    let xs: Vec<[f64; NI]> = inputs(&ranges);
    let widen =
        |x: &[f64; NI]| core::array::from_fn::<f64, 16, _>(|k| x.get(k).map_or(0.0, |v| *v));
    let xs_large: Vec<[f64; 16]> = xs.iter().map(widen).collect();
    let xs_standard: Vec<[f64; 8]> = xs
        .iter()
        .map(|x| core::array::from_fn(|k| x.get(k).map_or(0.0, |v| *v)))
        .collect();
    // The engines agree: the same model, the same numbers (the typed engine to the rounding
    // of the `.fis` text's numbers; the two tiers bit for bit).
    for ((x, xl), x8) in xs.iter().zip(&xs_large).zip(&xs_standard) {
        let (a, b) = (typed_eval(x), large.eval(xl));
        let c = standard.as_ref().map(|s| s.eval(x8));
        for o in 0..NO {
            assert!(
                (a[o] - b[o]).abs() <= 1e-9 * (1.0 + a[o].abs()),
                "{model}: {a:?} vs {b:?}"
            );
            if let Some(c) = c {
                assert_eq!(b[o].to_bits(), c[o].to_bits(), "{model}: both tiers");
            }
        }
    }
    // About 5 ms per engine and round.
    let probe = time(&typed_eval, &xs, 1).max(1.0);
    let reps = ((5e6 / (probe * INPUTS as f64)) as usize).clamp(1, 200);
    // The typed engine through a reference the optimiser cannot see through: a `const`
    // item's configuration read as data, as from an engine held in a variable.
    let held = black_box(typed);
    let mut engines = vec![
        ("typed", Vec::new()),
        ("held", Vec::new()),
        ("standard", Vec::new()),
        ("large", Vec::new()),
    ];
    for _ in 0..rounds {
        engines[0].1.push(time(&typed_eval, &xs, reps));
        engines[1].1.push(time(&|x| held.eval(x), &xs, reps));
        if let Some(s) = &standard {
            engines[2].1.push(time(&|x| s.eval(x), &xs_standard, reps));
        }
        engines[3].1.push(time(&|x| large.eval(x), &xs_large, reps));
    }
    Row {
        model: model.to_owned(),
        rules: typed.rule_count(),
        defuzz,
        engines,
    }
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

/// A full rule grid over `NI` inputs of `NT` evenly spaced triangles on [0, 1] each, one
/// output of `NT` triangles on [0, 10], consequent the rounded mean of the antecedent terms.
fn ladder<const NI: usize, const NT: usize, const NR: usize>()
-> Mamdani<f64, NI, 1, NT, NR, Ops<Min, Max, Min, Max>, NoMath> {
    let var = |name: &str, lo: f64, hi: f64| {
        let step = (hi - lo) / (NT - 1) as f64;
        Variable::<f64, NT>::new(
            name,
            lo,
            hi,
            core::array::from_fn::<_, NT, _>(|k| {
                let p = lo + step * k as f64;
                Term::new("t", Mf::triangle(p - step, p, p + step))
            }),
        )
    };
    let rules: [Rule<f64, NI, 1>; NR] = core::array::from_fn(|r| {
        let mut rest = r;
        let mut sum = 0;
        let antecedent = core::array::from_fn(|_| {
            let t = rest % NT;
            rest /= NT;
            sum += t;
            Literal::Is(t as u8)
        });
        let out = (sum + NI / 2) / NI;
        Rule::new(antecedent, [Literal::Is(out as u8)])
    });
    let names = ["a", "b", "c", "d", "e", "f", "g", "h"];
    Mamdani::<f64, NI, 1, NT, NR, _, NoMath>::try_new(
        core::array::from_fn(|i| var(names[i], 0.0, 1.0)),
        [var("z", 0.0, 10.0)],
        rules,
        Ops::MIN_MAX,
        Options::exact(),
    )
    .expect("a valid ladder model")
}

fn text_of<const NI: usize, const NO: usize, const NT: usize, const NR: usize, A, O, I, G, M>(
    name: &str,
    e: &Mamdani<f64, NI, NO, NT, NR, Ops<A, O, I, G>, M>,
) -> String
where
    A: fuzzy_core::fis::OperatorName,
    O: fuzzy_core::fis::OperatorName,
    I: fuzzy_core::fis::OperatorName,
    G: fuzzy_core::fis::OperatorName,
{
    let mut text = String::new();
    write_mamdani(&Name::new(name), e, &mut text).expect("writes");
    text
}

fn main() {
    // A large-tier system is about 1 MB and its parser holds several copies.
    std::thread::Builder::new()
        .stack_size(256 << 20)
        .spawn(run)
        .expect("a thread")
        .join()
        .expect("the benchmark");
}

fn run() {
    let mut rounds = 15;
    let mut json = false;
    let mut write_to = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--rounds" => {
                rounds = args
                    .next()
                    .and_then(|v| v.parse().ok())
                    .expect("--rounds N")
            }
            "--json" => json = true,
            "--write-models" => write_to = Some(args.next().expect("--write-models DIR")),
            // `cargo bench` passes `--bench`.
            _ => {}
        }
    }

    let seed_text = text_of("seed", &SEED);
    let l9 = ladder::<2, 3, 9>();
    let l49 = ladder::<2, 7, 49>();
    let l125 = ladder::<3, 5, 125>();
    let l343 = ladder::<3, 7, 343>();
    let l625 = ladder::<4, 5, 625>();
    let ladders = [
        ("grid_9", text_of("grid_9", &l9)),
        ("grid_49", text_of("grid_49", &l49)),
        ("grid_125", text_of("grid_125", &l125)),
        ("grid_343", text_of("grid_343", &l343)),
        ("grid_625", text_of("grid_625", &l625)),
    ];

    if let Some(dir) = write_to {
        std::fs::create_dir_all(&dir).expect("create the folder");
        let write = |name: &str, text: &str, ranges: &[(f64, f64)]| {
            std::fs::write(format!("{dir}/{name}.fis"), text).expect("write");
            let rows: Vec<String> = inputs::<16>(ranges)
                .iter()
                .map(|x| {
                    let v: Vec<String> =
                        x[..ranges.len()].iter().map(|v| format!("{v:?}")).collect();
                    v.join(" ")
                })
                .collect();
            std::fs::write(format!("{dir}/{name}.inputs"), rows.join("\n") + "\n").expect("write");
        };
        write(
            "seed",
            &seed_text,
            &[SEED.input_range(0).unwrap(), SEED.input_range(1).unwrap()],
        );
        for (k, (name, text)) in ladders.iter().enumerate() {
            let n = [2, 2, 3, 3, 4][k];
            write(name, text, &vec![(0.0, 1.0); n]);
        }
        return;
    }

    // The seed controller's `const` items, each called by name.
    let mut rows = vec![
        compare(
            "seed",
            "exact",
            (&SEED_EXACT, |x| SEED_EXACT.eval(x)),
            &seed_text,
            rounds,
        ),
        compare(
            "seed",
            "101",
            (&SEED_101, |x| SEED_101.eval(x)),
            &seed_text,
            rounds,
        ),
        compare(
            "seed",
            "1000",
            (&SEED_1000, |x| SEED_1000.eval(x)),
            &seed_text,
            rounds,
        ),
    ];
    // The grids' engines, built by `ladder`, held in variables.
    macro_rules! grid {
        ($name:literal, $engine:ident, $k:literal) => {
            rows.push(compare(
                $name,
                "exact",
                (&$engine, |x| $engine.eval(x)),
                &ladders[$k].1,
                rounds,
            ))
        };
    }
    grid!("grid_9", l9, 0);
    grid!("grid_49", l49, 1);
    grid!("grid_125", l125, 2);
    grid!("grid_343", l343, 3);
    grid!("grid_625", l625, 4);

    if json {
        for r in &mut rows {
            for (engine, ns) in &mut r.engines {
                if !ns.is_empty() {
                    println!(
                        "{{\"model\":\"{}\",\"defuzz\":\"{}\",\"rules\":{},\"engine\":\"{engine}\",\"ns\":{:.2}}}",
                        r.model,
                        r.defuzz,
                        r.rules,
                        median(ns)
                    );
                }
            }
        }
        return;
    }
    println!(
        "| model | rules | defuzzifier | typed (seed: `const` item) | typed, held in a variable | run time, standard tier | run time, large tier |"
    );
    println!("|---|---|---|---|---|---|---|");
    for r in &mut rows {
        let typed = r.engines[0].1.clone();
        let held = r.engines[1].1.clone();
        // ns per inference, and the median per-round ratios to each of `against`.
        let cell = |ns: &[f64], against: &[&[f64]]| {
            if ns.is_empty() {
                return "— (over 256 rules)".to_owned();
            }
            let ratios: Vec<String> = against
                .iter()
                .map(|base| {
                    let mut r: Vec<f64> = ns.iter().zip(*base).map(|(a, b)| a / b).collect();
                    format!("{:.2}×", median(&mut r))
                })
                .collect();
            let mut ns = ns.to_vec();
            format!("{:.0} ns ({})", median(&mut ns), ratios.join(" / "))
        };
        let mut t = typed.clone();
        println!(
            "| {} | {} | {} | {:.0} ns | {} | {} | {} |",
            r.model,
            r.rules,
            match r.defuzz {
                "exact" => "exact centroid",
                "101" => "centroid, 101 points",
                _ => "centroid, 1000 points",
            },
            median(&mut t),
            cell(&held, &[&typed]),
            cell(&r.engines[2].1, &[&typed, &held]),
            cell(&r.engines[3].1, &[&typed, &held])
        );
    }
}
