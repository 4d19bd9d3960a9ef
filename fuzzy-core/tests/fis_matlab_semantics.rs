//! What the MATLAB conformance data do not exercise, checked against MATLAB's definitions.
//!
//! The conformance README lists NOT, weights ≠ 1, probabilistic OR and aggregation,
//! bisector/mom/som/lom, `wtsum` and gauss2mf/sigmf/dsigmf/psigmf as untested by its data.
//! Here a small, independent evaluator written straight from the MATLAB documentation
//! (`trimf.m`, `gauss2mf.m`, `sigmf.m`, `dsigmf.m`, `psigmf.m`, `defuzz.m`, `evalfis`'s
//! 101-point discretisation; `std` maths, no fuzzy-core code) evaluates the same systems that
//! the `.fis` parser reads, for every combination of methods, on a grid of inputs.
#![allow(
    clippy::float_cmp,
    reason = "laws and MATLAB definitions are checked for exact values"
)]
#![cfg(feature = "libm")]

use std::fmt::Write as _;

use fuzzy_core::Defuzz;
use fuzzy_core::fis::{self, Fis};

type F = Fis<f64, 4, 2, 8, 16>;

#[derive(Clone, Copy)]
enum Shape {
    Tri(f64, f64, f64),
    Gauss2(f64, f64, f64, f64),
    Sig(f64, f64),
    DSig(f64, f64, f64, f64),
    PSig(f64, f64, f64, f64),
}

impl Shape {
    /// MATLAB's definitions.
    fn mu(self, x: f64) -> f64 {
        let sig = |a: f64, c: f64| 1.0 / (1.0 + (-a * (x - c)).exp());
        let g = |s: f64, c: f64| (-(x - c).powi(2) / (2.0 * s * s)).exp();
        match self {
            Shape::Tri(a, b, c) => {
                if x == b {
                    1.0
                } else if x <= a || x >= c {
                    0.0
                } else if x < b {
                    (x - a) / (b - a)
                } else {
                    (c - x) / (c - b)
                }
            }
            Shape::Gauss2(s1, c1, s2, c2) => {
                let l = if x <= c1 { g(s1, c1) } else { 1.0 };
                let r = if x >= c2 { g(s2, c2) } else { 1.0 };
                l * r
            }
            Shape::Sig(a, c) => sig(a, c),
            Shape::DSig(a1, c1, a2, c2) => (sig(a1, c1) - sig(a2, c2)).abs(),
            Shape::PSig(a1, c1, a2, c2) => sig(a1, c1) * sig(a2, c2),
        }
    }

    fn fis(self) -> String {
        match self {
            Shape::Tri(a, b, c) => format!("'trimf',[{a} {b} {c}]"),
            Shape::Gauss2(a, b, c, d) => format!("'gauss2mf',[{a} {b} {c} {d}]"),
            Shape::Sig(a, c) => format!("'sigmf',[{a} {c}]"),
            Shape::DSig(a, b, c, d) => format!("'dsigmf',[{a} {b} {c} {d}]"),
            Shape::PSig(a, b, c, d) => format!("'psigmf',[{a} {b} {c} {d}]"),
        }
    }
}

#[derive(Clone, Copy)]
enum Out {
    Shape(Shape),
    Constant(f64),
    Linear(f64, f64, f64),
}

struct Var {
    lo: f64,
    hi: f64,
    terms: Vec<Out>,
}

/// A system: type, methods and variables; rules as MATLAB index rows.
struct System {
    sugeno: bool,
    and: &'static str,
    or: &'static str,
    imp: &'static str,
    agg: &'static str,
    defuzz: &'static str,
    inputs: Vec<Var>,
    outputs: Vec<Var>,
    /// (antecedent indices, consequent indices, weight, connection)
    rules: Vec<(Vec<i32>, Vec<i32>, f64, u8)>,
}

impl System {
    fn text(&self) -> String {
        let mut s = String::new();
        let ty = if self.sugeno { "sugeno" } else { "mamdani" };
        let _ = write!(
            s,
            "[System]\nName='t'\nType='{ty}'\nNumInputs={}\nNumOutputs={}\nNumRules={}\nAndMethod='{}'\nOrMethod='{}'\nImpMethod='{}'\nAggMethod='{}'\nDefuzzMethod='{}'\n",
            self.inputs.len(),
            self.outputs.len(),
            self.rules.len(),
            self.and,
            self.or,
            self.imp,
            self.agg,
            self.defuzz
        );
        for (what, vars) in [("Input", &self.inputs), ("Output", &self.outputs)] {
            for (i, v) in vars.iter().enumerate() {
                let _ = write!(
                    s,
                    "\n[{what}{}]\nName='v{i}'\nRange=[{} {}]\nNumMFs={}\n",
                    i + 1,
                    v.lo,
                    v.hi,
                    v.terms.len()
                );
                for (k, t) in v.terms.iter().enumerate() {
                    let body = match t {
                        Out::Shape(sh) => sh.fis(),
                        Out::Constant(c) => format!("'constant',[{c}]"),
                        Out::Linear(a, b, c) => format!("'linear',[{a} {b} {c}]"),
                    };
                    let _ = writeln!(s, "MF{}='m{k}':{body}", k + 1);
                }
            }
        }
        s.push_str("\n[Rules]\n");
        for (a, c, w, k) in &self.rules {
            let a: Vec<String> = a.iter().map(i32::to_string).collect();
            let c: Vec<String> = c.iter().map(i32::to_string).collect();
            let _ = writeln!(s, "{}, {} ({w}) : {k}", a.join(" "), c.join(" "));
        }
        s
    }

    fn and(&self, a: f64, b: f64) -> f64 {
        if self.and == "min" { a.min(b) } else { a * b }
    }

    fn or(&self, a: f64, b: f64) -> f64 {
        match self.or {
            "max" => a.max(b),
            "probor" => a + b - a * b,
            // MATLAB's `sum` of the operands; only used here where it stays ≤ 1.
            _ => a + b,
        }
    }

    fn mu(t: Out, x: f64) -> f64 {
        match t {
            Out::Shape(s) => s.mu(x),
            _ => unreachable!(),
        }
    }

    /// MATLAB `evalfis` with its default 101 points.
    fn eval(&self, x: &[f64]) -> Vec<f64> {
        let w: Vec<f64> = self
            .rules
            .iter()
            .map(|(ante, _, weight, conn)| {
                let and = *conn == 1;
                let mut acc = if and { 1.0 } else { 0.0 };
                for (i, &k) in ante.iter().enumerate() {
                    let d = match k {
                        0 => continue,
                        k if k > 0 => Self::mu(self.inputs[i].terms[k as usize - 1], x[i]),
                        k => 1.0 - Self::mu(self.inputs[i].terms[(-k) as usize - 1], x[i]),
                    };
                    acc = if and {
                        self.and(acc, d)
                    } else {
                        self.or(acc, d)
                    };
                }
                acc * weight
            })
            .collect();
        self.outputs
            .iter()
            .enumerate()
            .map(|(o, var)| {
                let mid = (var.lo + var.hi) / 2.0;
                if self.sugeno {
                    let (mut num, mut den) = (0.0, 0.0);
                    for ((_, cons, _, _), &wr) in self.rules.iter().zip(&w) {
                        if cons[o] <= 0 {
                            continue;
                        }
                        let z = match var.terms[cons[o] as usize - 1] {
                            Out::Constant(c) => c,
                            Out::Linear(a, b, c) => a * x[0] + b * x[1] + c,
                            Out::Shape(_) => unreachable!(),
                        };
                        num += wr * z;
                        den += wr;
                    }
                    return if den == 0.0 {
                        mid
                    } else if self.defuzz == "wtsum" {
                        num
                    } else {
                        num / den
                    };
                }
                // fis.c's sample points: lo + i·step with step = (hi − lo)/(n − 1). (`linspace`
                // rounds as lo + i·(hi − lo)/(n − 1); the two differ by an ulp, which decides
                // som/lom between the symmetric points ±x of a symmetric range.)
                let step = (var.hi - var.lo) / 100.0;
                let xs: Vec<f64> = (0..101).map(|i| var.lo + step * i as f64).collect();
                let mf: Vec<f64> = xs
                    .iter()
                    .map(|&xv| {
                        let mut agg = 0.0;
                        for ((_, cons, _, _), &wr) in self.rules.iter().zip(&w) {
                            let c = cons[o];
                            if c == 0 {
                                continue;
                            }
                            let m = Self::mu(var.terms[c.unsigned_abs() as usize - 1], xv);
                            let m = if c < 0 { 1.0 - m } else { m };
                            let imp = if self.imp == "min" { wr.min(m) } else { wr * m };
                            agg = match self.agg {
                                "max" => f64::max(agg, imp),
                                "sum" => agg + imp,
                                _ => agg + imp - agg * imp,
                            };
                        }
                        agg
                    })
                    .collect();
                let total: f64 = mf.iter().sum();
                if total == 0.0 {
                    return mid;
                }
                let peak = mf.iter().copied().fold(0.0, f64::max);
                let at_peak: Vec<f64> = xs
                    .iter()
                    .zip(&mf)
                    .filter(|(_, m)| **m == peak)
                    .map(|(x, _)| *x)
                    .collect();
                match self.defuzz {
                    "centroid" => xs.iter().zip(&mf).map(|(x, m)| x * m).sum::<f64>() / total,
                    "bisector" => {
                        let mut run = 0.0;
                        for (x, m) in xs.iter().zip(&mf) {
                            run += m;
                            if run >= total / 2.0 {
                                return *x;
                            }
                        }
                        var.hi
                    }
                    "mom" => at_peak.iter().sum::<f64>() / at_peak.len() as f64,
                    // defuzz.m of 2014-2017: [~, k] = min(abs(x_max)) / max(abs(x_max)), first k.
                    "som" => at_peak
                        .iter()
                        .copied()
                        .fold(at_peak[0], |b, x| if x.abs() < b.abs() { x } else { b }),
                    _ => at_peak
                        .iter()
                        .copied()
                        .fold(at_peak[0], |b, x| if x.abs() > b.abs() { x } else { b }),
                }
            })
            .collect()
    }
}

fn inputs() -> Vec<Var> {
    vec![
        Var {
            lo: 0.0,
            hi: 10.0,
            terms: vec![
                Out::Shape(Shape::Gauss2(1.5, 2.0, 2.0, 3.5)),
                Out::Shape(Shape::DSig(2.0, 3.0, 1.5, 7.0)),
                Out::Shape(Shape::Sig(1.2, 7.5)),
            ],
        },
        Var {
            lo: -1.0,
            hi: 1.0,
            terms: vec![
                Out::Shape(Shape::PSig(8.0, -0.9, -6.0, 0.1)),
                Out::Shape(Shape::Tri(-0.3, 0.4, 1.0)),
            ],
        },
    ]
}

/// Rules with NOT antecedents and consequents, weights ≠ 1, AND and OR, don't care.
fn rules(sugeno: bool) -> Vec<(Vec<i32>, Vec<i32>, f64, u8)> {
    let neg = if sugeno { 1 } else { -1 };
    vec![
        (vec![1, 1], vec![1, 2], 1.0, 1),
        (vec![2, -1], vec![2, 1], 0.6, 1),
        (vec![-3, 2], vec![3, neg * 3], 0.35, 2),
        (vec![3, 0], vec![neg, 0], 0.8, 1),
        (vec![-2, -2], vec![0, 2], 0.5, 2),
    ]
}

fn grid() -> Vec<[f64; 2]> {
    let mut g = Vec::new();
    for i in 0..9 {
        for j in 0..9 {
            g.push([-0.5 + 11.0 * i as f64 / 8.0, -1.2 + 2.4 * j as f64 / 8.0]);
        }
    }
    g
}

fn compare(sys: &System, what: &str) -> f64 {
    let text = sys.text();
    let f: F = fis::parse(&text).unwrap_or_else(|e| panic!("{what}: {e}\n{text}"));
    let mut worst = 0.0f64;
    for x in grid() {
        let want = sys.eval(&x);
        let got = f.eval(&[x[0], x[1], 0.0, 0.0]);
        for (o, w) in want.iter().enumerate() {
            // Relative to the range; absolute for an empty one (a Sugeno output's `[c c]`).
            let range = sys.outputs[o].hi - sys.outputs[o].lo;
            let e = (got[o] - w).abs() / if range > 0.0 { range } else { 1.0 };
            assert!(
                e <= 1e-12,
                "{what} at {x:?}, output {o}: got {} want {w}\n{text}",
                got[o]
            );
            worst = worst.max(e);
        }
    }
    worst
}

#[test]
fn mamdani_every_method_combination_matches_matlab_definitions() {
    let outputs = || {
        vec![
            Var {
                lo: 0.0,
                hi: 1.0,
                terms: vec![
                    Out::Shape(Shape::Gauss2(0.1, 0.1, 0.05, 0.2)),
                    Out::Shape(Shape::PSig(30.0, 0.3, -30.0, 0.7)),
                    Out::Shape(Shape::Sig(25.0, 0.8)),
                ],
            },
            Var {
                lo: -2.0,
                hi: 2.0,
                terms: vec![
                    Out::Shape(Shape::Tri(-2.0, -2.0, 0.0)),
                    Out::Shape(Shape::DSig(6.0, -0.5, 6.0, 0.5)),
                    Out::Shape(Shape::Tri(0.0, 2.0, 2.0)),
                ],
            },
        ]
    };
    let mut count = 0;
    let mut worst = 0.0f64;
    for and in ["min", "prod"] {
        for or in ["max", "probor"] {
            for imp in ["min", "prod"] {
                for agg in ["max", "sum", "probor"] {
                    for defuzz in ["centroid", "bisector", "mom", "som", "lom"] {
                        let sys = System {
                            sugeno: false,
                            and,
                            or,
                            imp,
                            agg,
                            defuzz,
                            inputs: inputs(),
                            outputs: outputs(),
                            rules: rules(false),
                        };
                        worst =
                            worst.max(compare(&sys, &format!("{and}/{or}/{imp}/{agg}/{defuzz}")));
                        count += 1;
                    }
                }
            }
        }
    }
    println!("{count} Mamdani method combinations, worst error {worst:.1e} of range");
}

#[test]
fn sugeno_wtaver_and_wtsum_match_matlab_definitions() {
    let outputs = || {
        vec![
            Var {
                lo: -5.0,
                hi: 5.0,
                terms: vec![
                    Out::Constant(-2.0),
                    Out::Linear(0.5, -1.5, 0.25),
                    Out::Constant(3.0),
                ],
            },
            Var {
                lo: 0.0,
                hi: 0.0,
                terms: vec![
                    Out::Linear(-0.1, 2.0, 1.0),
                    Out::Constant(0.75),
                    Out::Constant(1.0),
                ],
            },
        ]
    };
    for and in ["min", "prod"] {
        for or in ["max", "probor"] {
            for defuzz in ["wtaver", "wtsum"] {
                let sys = System {
                    sugeno: true,
                    and,
                    or,
                    imp: "prod",
                    agg: "sum",
                    defuzz,
                    inputs: inputs(),
                    outputs: outputs(),
                    rules: rules(true),
                };
                // Output 2 has the empty range [0 0] (allowed for Sugeno outputs, as in
                // MATLAB's `juggler`): `compare` takes its error absolutely.
                let f: F = fis::parse(&sys.text()).unwrap();
                assert_eq!(f.output(1).map(|(_, r)| r), Some((0.0, 0.0)));
                let worst = compare(&sys, &format!("sugeno {and}/{or}/{defuzz}"));
                assert!(worst <= 1e-12);
            }
        }
    }
    // The only use of an empty range `[c c]`: the no-fire value c (the midpoint), where no
    // rule fires (x = 9 is outside the input's only term).
    let text = "[System]\nName='e'\nType='sugeno'\nNumInputs=1\nNumOutputs=1\nNumRules=1\n\
        AndMethod='prod'\nOrMethod='probor'\nImpMethod='prod'\nAggMethod='sum'\n\
        DefuzzMethod='wtaver'\n[Input1]\nName='x'\nRange=[0 10]\nNumMFs=1\n\
        MF1='a':'trimf',[0 2 4]\n[Output1]\nName='y'\nRange=[2.5 2.5]\nNumMFs=1\n\
        MF1='k':'linear',[1 0]\n[Rules]\n1, 1 (1) : 1\n";
    let f: F = fis::parse(text).unwrap();
    assert_eq!(f.eval(&[9.0, 0.0, 0.0, 0.0])[0], 2.5);
    assert_eq!(f.eval(&[2.0, 0.0, 0.0, 0.0])[0], 2.0);
    // A reversed range is refused.
    let reversed = text.replace("Range=[2.5 2.5]", "Range=[2.5 2]");
    let e = fis::parse::<f64, 4, 2, 8, 16>(&reversed).unwrap_err();
    assert!(e.to_string().contains("empty or reversed"), "{e}");
}

/// `OrMethod='sum'` (written by fuzzylite's exporter where no rule uses OR): the value never
/// matters there, and such a file evaluates exactly like the same file with `max`.
#[test]
fn or_method_sum_without_or_rules_is_harmless() {
    let mk = |or: &'static str| System {
        sugeno: false,
        and: "prod",
        or,
        imp: "prod",
        agg: "max",
        defuzz: "centroid",
        inputs: inputs(),
        outputs: vec![Var {
            lo: 0.0,
            hi: 1.0,
            terms: vec![
                Out::Shape(Shape::Tri(0.0, 0.2, 0.6)),
                Out::Shape(Shape::Tri(0.4, 0.8, 1.0)),
            ],
        }],
        rules: vec![
            (vec![1, 0], vec![1], 1.0, 1),
            (vec![2, 2], vec![2], 1.0, 1),
            (vec![-3, 1], vec![2], 0.5, 1),
        ],
    };
    let a: F = fis::parse(&mk("sum").text()).unwrap();
    let b: F = fis::parse(&mk("max").text()).unwrap();
    for x in grid() {
        let x = [x[0], x[1], 0.0, 0.0];
        assert_eq!(a.eval(&x), b.eval(&x));
    }
    compare(&mk("sum"), "OrMethod sum");
}

/// `OrMethod='sum'` in an OR rule: MATLAB's `a + b` while that is a degree (≤ 1), 1 above
/// (read as a bounded sum; MATLAB's unbounded sum would give a "degree" above 1).
#[test]
fn or_method_sum_is_a_bounded_sum() {
    let text = "[System]\nName='s'\nType='sugeno'\nNumInputs=2\nNumOutputs=1\nNumRules=1\nAndMethod='prod'\nOrMethod='sum'\nImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtsum'\n\
        [Input1]\nName='a'\nRange=[0 1]\nNumMFs=1\nMF1='up':'trimf',[0 1 1]\n\
        [Input2]\nName='b'\nRange=[0 1]\nNumMFs=1\nMF1='up':'trimf',[0 1 1]\n\
        [Output1]\nName='y'\nRange=[0 10]\nNumMFs=1\nMF1='one':'constant',[1]\n\
        [Rules]\n1 1, 1 (1) : 2\n";
    let f: Fis<f64, 2, 1, 1, 2> = fis::parse(text).unwrap();
    // wtsum of one rule with z = 1 is the rule's strength.
    assert!((f.eval(&[0.25, 0.5])[0] - 0.75).abs() < 1e-15);
    assert_eq!(f.eval(&[0.75, 0.5])[0], 1.0);
}

/// MATLAB Answers #368956: `defuzz(-1:0.5:1, [.1 .8 .8 .8 .1], m)` gives 0 for 'som' and
/// −0.5 for 'lom' (2014–2017 `defuzz.m`); 'mom', 'bisector' and 'centroid' give 0.
#[test]
fn som_and_lom_follow_matlab_answers_368956() {
    // Output trapmf whose value at ±1 is 0.1, clipped at 0.8 by the rule weight: sampled at
    // -1, -0.5, 0, 0.5, 1 this is [.1 .8 .8 .8 .1].
    let a = -1.0 - 1.0 / 18.0;
    let text = format!(
        "[System]\nName='answers'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\nNumRules=1\nAndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='som'\n\
         [Input1]\nName='x'\nRange=[0 1]\nNumMFs=1\nMF1='all':'trapmf',[-1 -1 2 2]\n\
         [Output1]\nName='y'\nRange=[-1 1]\nNumMFs=1\nMF1='plateau':'trapmf',[{a} -0.5 0.5 {}]\n\
         [Rules]\n1, 1 (0.8) : 1\n",
        -a
    );
    let f: Fis<f64, 1, 1, 1, 1> = fis::parse(&text).unwrap();
    let run = |d: Defuzz| f.with_defuzz(d).unwrap().eval(&[0.5])[0];
    assert_eq!(run(Defuzz::SmallestOfMaximum { points: 5 }), 0.0);
    assert_eq!(run(Defuzz::LargestOfMaximum { points: 5 }), -0.5);
    assert!(run(Defuzz::MeanOfMaximum { points: 5 }).abs() < 1e-15);
    assert_eq!(run(Defuzz::Bisector { points: 5 }), 0.0);
    assert!(run(Defuzz::Centroid { points: 5 }).abs() < 1e-15);
}
