//! Monotonicity analysis: is an output non-decreasing or non-increasing along an input?
//!
//! Two checks, both `no_std` and allocation-free (and [`grid_direction`], a `const fn` for
//! tables written like the paper's, usable in a compile-time assertion):
//!
//! * [`check_rule_table`] — the **static** check of a rule base. Input terms are ordered by
//!   position ([`position`]: the middle of the plateau or the centre), output terms by centroid.
//!   Every pair of rules whose antecedents are equal except for input `i` (where both name a
//!   term) is compared: does a later input term lead to a later or an earlier output term?
//!   A monotone table has pairs of one direction only; the others are reported as violations.
//! * [`check_surface`] — the **surface** check: the defuzzified output sampled along input `i`
//!   on a grid over all inputs, reporting the largest step against the expected direction,
//!   where it occurs and by how much.
//!
//! A monotone table is necessary, not sufficient: min–max inference with the centroid can break
//! monotonicity between rules (Van Broekhoven & De Baets 2009). Conditions that guarantee it are
//! in the workspace README's "Monotonicity" section.

use crate::defuzz::{Aggregate, Defuzz, Implied};
use crate::engine::Engine;
use crate::mamdani::Mamdani;
use crate::mf::Mf;
use crate::num::{Math, Real};
use crate::ops::{Max, Min};
use crate::rule::{Literal, Rule};
use crate::sugeno::{Crisp, Sugeno};
use crate::variable::Variable;

/// A direction of change.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// Never decreases.
    NonDecreasing,
    /// Never increases.
    NonIncreasing,
    /// Never changes (no evidence either way).
    Constant,
    /// Changes both ways.
    Mixed,
}

/// Which way a table is read by [`grid_direction`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// Down the rows (the row input varies), in every column.
    Rows,
    /// Along the columns (the column input varies), in every row.
    Columns,
}

/// The direction of a two-input rule table written like the paper's Tables II and III
/// (`cells[row][column]` = output term index), **at compile time**: rows and columns are taken
/// in the order given and output terms in index order, so list them in order of position.
///
/// ```
/// use fuzzy_core::monotone::{grid_direction, Axis, Direction};
/// // Rows N, Z, P; columns F, M, Z (as printed in the paper); cells S = 0, M = 1, F = 2.
/// const RIGHT: [[u8; 3]; 3] = [[1, 1, 0], [2, 1, 0], [2, 2, 2]];
/// const _: () = assert!(matches!(grid_direction(&RIGHT, Axis::Rows), Direction::NonDecreasing));
/// // Columns run from far to near: the right wheel slows down as the goal comes nearer.
/// const _: () = assert!(matches!(grid_direction(&RIGHT, Axis::Columns), Direction::NonIncreasing));
/// ```
pub const fn grid_direction<const R: usize, const C: usize>(
    cells: &[[u8; C]; R],
    axis: Axis,
) -> Direction {
    let (mut up, mut down) = (false, false);
    let (outer, inner) = match axis {
        Axis::Rows => (C, R),
        Axis::Columns => (R, C),
    };
    let mut o = 0;
    while o < outer {
        let mut i = 1;
        while i < inner {
            let (a, b) = match axis {
                Axis::Rows => (cells[i - 1][o], cells[i][o]),
                Axis::Columns => (cells[o][i - 1], cells[o][i]),
            };
            up = up || b > a;
            down = down || b < a;
            i += 1;
        }
        o += 1;
    }
    match (up, down) {
        (false, false) => Direction::Constant,
        (true, false) => Direction::NonDecreasing,
        (false, true) => Direction::NonIncreasing,
        (true, true) => Direction::Mixed,
    }
}

/// Where a term sits on its variable's axis: the middle of its plateau (piecewise-linear and
/// `pimf`), its centre (`gaussmf`, `gbellmf`, ...), the crossover point (`sigmf`), the end of the
/// plateau for shoulders and splines. Used to order input terms.
pub fn position<T: Real>(mf: &Mf<T>) -> T {
    if let Mf::Discrete(points) = mf {
        // The middle of where it is highest (its first to its last point at that degree).
        let (mut top, mut first, mut last) = (T::ZERO, T::ZERO, T::ZERO);
        for (i, (x, y)) in (0..points.len()).filter_map(|i| points.get(i)).enumerate() {
            if i == 0 || y > top {
                (top, first, last) = (y, x, x);
            } else if y == top {
                last = x;
            }
        }
        return first + (last - first).half();
    }
    let p = mf.params();
    match mf.kind().position() {
        (i, j) if i == j => p[i],
        (i, j) => p[i] + (p[j] - p[i]).half(),
    }
}

/// The outcome of [`check_rule_table`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TableReport {
    /// The direction the table follows: the majority of the informative pairs, or the
    /// expected direction if one was given.
    pub direction: Direction,
    /// Pairs of rules that differ only in the input's term and both have a consequent.
    pub pairs: usize,
    /// Of those, pairs that go the other way.
    pub violations: usize,
    /// The first violating pair (rule indices, 0-based).
    pub first_violation: Option<(usize, usize)>,
}

impl TableReport {
    /// Whether the table is monotone in the reported direction.
    pub fn is_monotone(&self) -> bool {
        self.violations == 0
    }
}

/// Checks a rule table: is output `output`'s consequent, with output terms ranked by `rank`
/// (smaller = earlier), monotone along input `input`'s terms ranked by [`position`]?
///
/// `expected` fixes the direction; `None` takes the majority of the informative pairs. Every
/// violating pair of rule indices is passed to `on_violation` (in the order found).
fn check_table<T, const NI: usize, const NO: usize, const NT: usize>(
    inputs: &[Variable<T, NT>],
    rules: &[Rule<T, NI, NO>],
    output_rank: &[T],
    output: usize,
    input: usize,
    expected: Option<Direction>,
    mut on_violation: impl FnMut(usize, usize),
) -> TableReport
where
    T: Real,
{
    let Some(var) = inputs.get(input) else {
        return TableReport {
            direction: Direction::Constant,
            pairs: 0,
            violations: 0,
            first_violation: None,
        };
    };
    let terms = var.terms();
    let key = |t: u8| terms.get(usize::from(t)).map(|t| position(&t.mf));
    let out_key = |lit: Literal| match lit {
        Literal::Is(t) => output_rank.get(usize::from(t)).copied(),
        _ => None,
    };
    // Each informative pair: +1 if it rises, −1 if it falls (0 if the consequents are equal).
    let sign = |r: &Rule<T, NI, NO>, s: &Rule<T, NI, NO>| -> Option<i8> {
        let (Literal::Is(tr), Literal::Is(ts)) = (r.antecedent[input], s.antecedent[input]) else {
            return None;
        };
        if tr == ts || r.connective != s.connective {
            return None;
        }
        let same_elsewhere = r
            .antecedent
            .iter()
            .zip(&s.antecedent)
            .enumerate()
            .all(|(i, (a, b))| i == input || a == b);
        // (Links, feature `chained`, are conditions too: they must agree as well.)
        #[cfg(feature = "chained")]
        let same_elsewhere = same_elsewhere && r.links == s.links;
        if !same_elsewhere {
            return None;
        }
        let (cr, cs) = (
            out_key(r.consequent[output])?,
            out_key(s.consequent[output])?,
        );
        let (pr, ps) = (key(tr)?, key(ts)?);
        let dx = if ps > pr {
            1
        } else if ps < pr {
            -1
        } else {
            0
        };
        let dy = if cs > cr {
            1
        } else if cs < cr {
            -1
        } else {
            0
        };
        Some(dx * dy)
    };
    let (mut pairs, mut up, mut down) = (0, 0, 0);
    for (i, r) in rules.iter().enumerate() {
        for s in &rules[i + 1..] {
            match sign(r, s) {
                Some(1) => up += 1,
                Some(-1) => down += 1,
                Some(_) => {}
                None => continue,
            }
            pairs += 1;
        }
    }
    let direction = expected.unwrap_or(match (up, down) {
        (0, 0) => Direction::Constant,
        (_, 0) => Direction::NonDecreasing,
        (0, _) => Direction::NonIncreasing,
        _ => Direction::Mixed,
    });
    // A mixed table is judged against its majority direction.
    let judge = match direction {
        Direction::Mixed if up >= down => Direction::NonDecreasing,
        Direction::Mixed => Direction::NonIncreasing,
        d => d,
    };
    let mut violations = 0;
    let mut first_violation = None;
    for (i, r) in rules.iter().enumerate() {
        for (j, s) in rules.iter().enumerate().skip(i + 1) {
            let Some(sg) = sign(r, s) else { continue };
            let bad = match judge {
                Direction::NonDecreasing => sg < 0,
                Direction::NonIncreasing => sg > 0,
                Direction::Constant => sg != 0,
                Direction::Mixed => false,
            };
            if bad {
                violations += 1;
                first_violation.get_or_insert((i, j));
                on_violation(i, j);
            }
        }
    }
    TableReport {
        direction,
        pairs,
        violations,
        first_violation,
    }
}

/// The static check of a Mamdani rule base for output `output` along input `input`
/// (see the [module docs](self)). Output terms are ranked by their own centroid (exact for
/// piecewise-linear terms, 1001 samples otherwise) over the output range.
pub fn check_rule_table<
    T,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    P,
    M,
>(
    engine: &Mamdani<T, NI, NO, NT, NR, P, M>,
    output: usize,
    input: usize,
    expected: Option<Direction>,
    on_violation: impl FnMut(usize, usize),
) -> TableReport
where
    T: Real,
    M: Math<T>,
{
    let mut rank = [T::ZERO; NT];
    if let Some(var) = engine.outputs().get(output) {
        for (t, r) in rank.iter_mut().enumerate().take(var.terms().len()) {
            let set = heapless::Vec::<_, 1>::from_array([Implied {
                term: t,
                negated: false,
                w: T::ONE,
            }]);
            let pl = var.terms()[t].mf.is_piecewise_linear();
            let aggregate = Aggregate {
                var,
                imp: &Min,
                agg: &Max,
            };
            let c = if pl {
                aggregate.exact_centroid(&set)
            } else {
                aggregate.sampled::<M, 1>(Defuzz::Centroid { points: 1001 }, &set)
            };
            *r = c.unwrap_or_else(|| position(&var.terms()[t].mf));
        }
    }
    let (inputs, rules) = (engine.inputs(), engine.rules());
    check_table(inputs, rules, &rank, output, input, expected, on_violation)
}

/// The static check of a Sugeno rule base: output terms ranked by their constant (linear
/// terms are ranked by their offset, which is only meaningful if their coefficients agree;
/// a formula, feature `function`, by its value at the middle of the input ranges, earlier
/// outputs at the middle of theirs and `x` = 1).
pub fn check_sugeno_rule_table<
    T,
    const NI: usize,
    const NO: usize,
    const NT: usize,
    const NR: usize,
    P,
    M,
>(
    engine: &Sugeno<T, NI, NO, NT, NR, P, M>,
    output: usize,
    input: usize,
    expected: Option<Direction>,
    on_violation: impl FnMut(usize, usize),
) -> TableReport
where
    T: Real,
    P: Copy,
{
    let mut rank = [T::ZERO; NT];
    if let Some(var) = engine.outputs().get(output) {
        let (lo, hi) = var.range();
        for (r, term) in rank.iter_mut().zip(var.terms()) {
            *r = match term.f {
                Crisp::Constant(c) => c,
                Crisp::Linear { offset, .. } => offset,
                // Where the shape reaches 1 (needs no math backend).
                Crisp::Tsukamoto(mf) => mf.tsukamoto::<crate::num::NoMath>(T::ONE, lo, hi),
                #[cfg(feature = "function")]
                Crisp::Function(f) => {
                    let mut mid = [T::ZERO; NI];
                    for (m, v) in mid.iter_mut().zip(engine.inputs()) {
                        *m = (v.lo + v.hi).half();
                    }
                    let mut outs = [T::ZERO; NO];
                    for (m, v) in outs.iter_mut().zip(engine.outputs()) {
                        let (lo, hi) = v.range();
                        *m = (lo + hi).half();
                    }
                    let z = f.eval(&mid, &outs, T::ONE);
                    if z.is_finite() {
                        T::from_f64(z)
                    } else {
                        T::ZERO
                    }
                }
            };
        }
    }
    let (inputs, rules) = (engine.inputs(), engine.rules());
    check_table(inputs, rules, &rank, output, input, expected, on_violation)
}

/// The outcome of [`check_surface`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceReport<T, const NI: usize> {
    /// The largest step against the expected direction (0 if none).
    pub worst: T,
    /// The input point before that step.
    pub at: [T; NI],
    /// The value of the varied input after that step.
    pub to: T,
    /// How many steps were compared.
    pub steps: usize,
}

impl<T: Real, const NI: usize> SurfaceReport<T, NI> {
    /// Whether no step went against the expected direction by more than `tolerance`.
    pub fn is_monotone(&self, tolerance: T) -> bool {
        self.worst <= tolerance
    }
}

/// The surface check: `points` samples per input over every input's range (a full grid), and
/// along input `input` the change of output `output` between neighbouring samples; the largest
/// change against `direction` (which must be `NonDecreasing` or `NonIncreasing`; anything else
/// compares nothing) is reported.
///
/// The grid has `points^n` samples for `n` inputs: keep `points` modest for many inputs.
pub fn check_surface<T: Real, const NI: usize, const NO: usize>(
    system: &impl Engine<NI, NO, Num = T>,
    output: usize,
    input: usize,
    direction: Direction,
    points: u32,
) -> SurfaceReport<T, NI> {
    let mut report = SurfaceReport {
        worst: T::ZERO,
        at: [T::ZERO; NI],
        to: T::ZERO,
        steps: 0,
    };
    let n = system.input_count().min(NI);
    let sign = match direction {
        Direction::NonDecreasing => T::ONE,
        Direction::NonIncreasing => -T::ONE,
        Direction::Constant | Direction::Mixed => return report,
    };
    if input >= n || output >= NO || points < 2 {
        return report;
    }
    let mut ranges = [(T::ZERO, T::ZERO); NI];
    for (i, r) in ranges.iter_mut().enumerate().take(n) {
        *r = system.input_range(i).unwrap_or((T::ZERO, T::ONE));
    }
    let at = |i: usize, k: u32| {
        let (lo, hi) = ranges[i];
        lo + (hi - lo) * (T::from_u32(k) / T::from_u32(points - 1))
    };
    // Odometer over the other inputs; the varied input is walked inside.
    let mut counter = [0u32; NI];
    loop {
        let mut x = [T::ZERO; NI];
        for i in 0..n {
            x[i] = at(i, counter[i]);
        }
        x[input] = at(input, 0);
        let mut prev = system.eval(&x)[output];
        for k in 1..points {
            let mut next_x = x;
            next_x[input] = at(input, k);
            let y = system.eval(&next_x)[output];
            let against = (prev - y) * sign;
            report.steps += 1;
            if against > report.worst {
                report.worst = against;
                report.at = x;
                report.to = next_x[input];
            }
            prev = y;
            x = next_x;
        }
        // Advance the odometer (skipping the varied input).
        let mut i = 0;
        loop {
            if i == n {
                return report;
            }
            if i != input {
                counter[i] += 1;
                if counter[i] < points {
                    break;
                }
                counter[i] = 0;
            }
            i += 1;
        }
    }
}
