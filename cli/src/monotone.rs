//! A first, rule-table-only monotonicity check (to be replaced by the full analysis of the
//! monotonicity issue; [`rule_table`] is the only entry point).
//!
//! Input terms are ordered by position (the centroid of μ over the input range) and output
//! terms by value (Mamdani: centroid over the output range; Sugeno: the constant, or a
//! linear function's value at the midpoint of every input range). For each pair of AND rules
//! whose antecedents agree on every input except one, and which name a term (not NOT, not
//! "don't care") for that input and for the output, the step from one rule to the other
//! says whether the output goes up or down as the input goes up. Rules with OR, NOT or "don't
//! care" on the varying input are not used. This says nothing about the behaviour between
//! rule centres; it only finds rule tables that contradict monotonicity.

use fuzzy_core::fis::{Fis, FisEngine};
use fuzzy_core::{Connective, Crisp, Literal, Mf};

/// What the rule table says about one output along one input.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Trend {
    /// Never goes down as the input's term goes up.
    NonDecreasing,
    /// Never goes up.
    NonIncreasing,
    /// Every comparable pair of rules has the same output term value.
    Constant,
    /// Goes up between rules `up` (1-based, from, to) and down between rules `down`.
    NotMonotone {
        /// A pair of rules along which the output rises.
        up: (usize, usize),
        /// A pair along which it falls.
        down: (usize, usize),
    },
    /// No two rules differ in this input alone.
    Undetermined,
}

impl std::fmt::Display for Trend {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NonDecreasing => f.write_str("non-decreasing"),
            Self::NonIncreasing => f.write_str("non-increasing"),
            Self::Constant => f.write_str("constant"),
            Self::NotMonotone { up, down } => write!(
                f,
                "NOT monotone (rises from rule {} to {}, falls from rule {} to {})",
                up.0, up.1, down.0, down.1
            ),
            Self::Undetermined => f.write_str("undetermined (no rules differ in this input alone)"),
        }
    }
}

/// The centroid of `mf` over `[lo, hi]` (1001 samples); where μ is 0 on the whole range, the
/// middle of the range.
fn position(mf: &Mf<f64>, lo: f64, hi: f64) -> f64 {
    let n = 1001;
    let (mut area, mut moment) = (0.0, 0.0);
    for i in 0..n {
        let x = lo + (hi - lo) * (i as f64 / (n - 1) as f64);
        let mu = mf.eval::<fuzzy_core::DefaultMath>(x);
        area += mu;
        moment += mu * x;
    }
    if area > 0.0 {
        moment / area
    } else {
        (lo + hi) / 2.0
    }
}

/// `trend[o][i]`: the trend of output `o` along input `i` by the rule table.
pub fn rule_table<const NI: usize, const NO: usize, const NT: usize, const NR: usize>(
    model: &Fis<f64, NI, NO, NT, NR>,
) -> Vec<Vec<Trend>> {
    let inputs = model.inputs();
    let in_pos: Vec<Vec<f64>> = inputs
        .iter()
        .map(|v| {
            let (lo, hi) = v.range();
            v.terms().iter().map(|t| position(&t.mf, lo, hi)).collect()
        })
        .collect();
    let mid: Vec<f64> = inputs
        .iter()
        .map(|v| (v.range().0 + v.range().1) / 2.0)
        .collect();
    let mamdani_out = |v: &fuzzy_core::Variable<f64, NT>| -> Vec<f64> {
        let (lo, hi) = v.range();
        v.terms().iter().map(|t| position(&t.mf, lo, hi)).collect()
    };
    let outputs_mid: Vec<f64> = match &model.engine {
        FisEngine::Sugeno(s) => s
            .outputs()
            .iter()
            .map(|v| (v.range().0 + v.range().1) / 2.0)
            .collect(),
        FisEngine::Hybrid(h) => h
            .sugeno()
            .outputs()
            .iter()
            .map(|v| (v.range().0 + v.range().1) / 2.0)
            .collect(),
        _ => Vec::new(),
    };
    let sugeno_out = |v: &fuzzy_core::SugenoOutput<f64, NI, NT>| -> Vec<f64> {
        v.terms()
            .iter()
            .map(|t| match t.f {
                Crisp::Constant(c) => c,
                Crisp::Linear { coeffs, offset } => {
                    offset + coeffs.iter().zip(&mid).map(|(c, x)| c * x).sum::<f64>()
                }
                // Where the shape reaches 1: the term's place among the others.
                Crisp::Tsukamoto(m) => {
                    let (lo, hi) = v.range();
                    m.tsukamoto::<fuzzy_core::NoMath>(1.0, lo, hi)
                }
                // At the middle of the input ranges, earlier outputs at the middle of theirs.
                Crisp::Function(f) => {
                    let z = f.eval(&mid, &outputs_mid, 1.0);
                    if z.is_finite() { z } else { 0.0 }
                }
                // (A term of a later fuzzy-core: no rank.)
                _ => 0.0,
            })
            .collect()
    };
    let out_val: Vec<Vec<f64>> = match &model.engine {
        FisEngine::Mamdani(m) => m.outputs().iter().map(mamdani_out).collect(),
        FisEngine::Sugeno(s) => s.outputs().iter().map(sugeno_out).collect(),
        FisEngine::Hybrid(h) => (0..h.mamdani().outputs().len())
            .map(|o| {
                if h.weighted()[o] {
                    sugeno_out(&h.sugeno().outputs()[o])
                } else {
                    mamdani_out(&h.mamdani().outputs()[o])
                }
            })
            .collect(),
        // (A kind of system this tool does not know: the table says nothing of it.)
        _ => return vec![vec![Trend::Undetermined; inputs.len()]; model.n_outputs()],
    };
    let rules: Vec<_> = model.rules().to_vec();
    let term = |lit: Literal| match lit {
        Literal::Is(t) => Some(usize::from(t)),
        _ => None,
    };
    (0..model.n_outputs())
        .map(|o| {
            (0..inputs.len())
                .map(|i| {
                    let (mut up, mut down, mut flat) = (None, None, false);
                    for (a, ra) in rules.iter().enumerate() {
                        for (b, rb) in rules.iter().enumerate().skip(a + 1) {
                            if ra.connective() != Connective::And
                                || rb.connective() != Connective::And
                            {
                                continue;
                            }
                            // (Links are conditions too: they must agree as well.)
                            let same_elsewhere = (0..inputs.len())
                                .all(|j| j == i || ra.antecedent()[j] == rb.antecedent()[j])
                                && ra.links() == rb.links();
                            let (Some(ta), Some(tb), Some(ca), Some(cb)) = (
                                term(ra.antecedent()[i]),
                                term(rb.antecedent()[i]),
                                term(ra.consequent()[o]),
                                term(rb.consequent()[o]),
                            ) else {
                                continue;
                            };
                            if !same_elsewhere {
                                continue;
                            }
                            let din = in_pos[i][tb] - in_pos[i][ta];
                            let dout = out_val[o][cb] - out_val[o][ca];
                            if din == 0.0 {
                                continue;
                            }
                            // Rules ordered so that the input rises from the first to the second.
                            let pair = if din > 0.0 {
                                (a + 1, b + 1)
                            } else {
                                (b + 1, a + 1)
                            };
                            let s = din.signum() * dout;
                            if s > 0.0 {
                                up.get_or_insert(pair);
                            } else if s < 0.0 {
                                down.get_or_insert(pair);
                            } else {
                                flat = true;
                            }
                        }
                    }
                    match (up, down) {
                        (Some(up), Some(down)) => Trend::NotMonotone { up, down },
                        (Some(_), None) => Trend::NonDecreasing,
                        (None, Some(_)) => Trend::NonIncreasing,
                        (None, None) if flat => Trend::Constant,
                        (None, None) => Trend::Undetermined,
                    }
                })
                .collect()
        })
        .collect()
}
