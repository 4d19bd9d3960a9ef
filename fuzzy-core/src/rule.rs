//! Rules: per input a term, its negation or "don't care"; per output a term, its negation or
//! nothing; AND/OR connective; a weight.

use crate::num::Real;

/// One side of a rule for one variable.
///
/// Not exhaustive: the feature `hedges` adds [`Literal::Hedged`], and a `match` in another
/// crate must not break when some crate in the build turns it on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
#[non_exhaustive]
pub enum Literal {
    /// Don't care (antecedent) or no contribution (consequent). MATLAB's index 0.
    Any,
    /// "is term `i`" (0-based term index). MATLAB's index `i + 1`.
    Is(u8),
    /// "is not term `i`": 1 − μ. MATLAB's index `−(i + 1)`. In a Mamdani consequent, the
    /// complement of the term's set, as MATLAB implies it.
    Not(u8),
    /// "is h₁ h₂ … term `i`" (feature `hedges`): in an antecedent the chain applied to the
    /// term's degree; in a consequent, to the rule's strength for this output, as fuzzylite
    /// does (there `not` is refused: use [`Literal::Not`] for MATLAB's complement). See
    /// [`Hedges`](crate::Hedges); [`Literal::hedged`] makes one.
    #[cfg(feature = "hedges")]
    Hedged(u8, crate::hedge::Hedges),
}

#[cfg(feature = "hedges")]
impl Literal {
    /// Term `t` under `hedges`: [`Literal::Is`] if there are none, [`Literal::Not`] for `not`
    /// alone, else [`Literal::Hedged`] (an engine refuses a hedged literal with no hedge or
    /// `not` alone, so that each literal has one form).
    pub const fn hedged(t: u8, hedges: crate::hedge::Hedges) -> Self {
        if hedges.is_empty() {
            Self::Is(t)
        } else if hedges.is_not() {
            Self::Not(t)
        } else {
            Self::Hedged(t, hedges)
        }
    }
}

/// How a rule combines its antecedents.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Connective {
    /// The engine's t-norm; don't-care inputs count as 1.
    And,
    /// The engine's s-norm; don't-care inputs count as 0.
    Or,
}

/// `IF x₁ is A₁ AND/OR … THEN y₁ is B₁, …` with a weight in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Rule<T, const NI: usize, const NO: usize> {
    #[cfg_attr(feature = "serde", serde(with = "serde_big_array::BigArray"))]
    pub(crate) antecedent: [Literal; NI],
    #[cfg_attr(feature = "serde", serde(with = "serde_big_array::BigArray"))]
    pub(crate) consequent: [Literal; NO],
    pub(crate) connective: Connective,
    pub(crate) weight: T,
    /// Conditions on the outputs' terms as earlier rules have activated them (feature
    /// `chained`).
    #[cfg(feature = "chained")]
    #[cfg_attr(feature = "serde", serde(with = "serde_big_array::BigArray"))]
    pub(crate) links: [Literal; NO],
}

impl<T: Real, const NI: usize, const NO: usize> Rule<T, NI, NO> {
    /// An AND rule of weight 1.
    pub const fn new(antecedent: [Literal; NI], consequent: [Literal; NO]) -> Self {
        Self {
            antecedent,
            consequent,
            connective: Connective::And,
            weight: T::ONE,
            #[cfg(feature = "chained")]
            links: [Literal::Any; NO],
        }
    }

    /// The same rule with connective `c`.
    pub const fn with_connective(mut self, c: Connective) -> Self {
        self.connective = c;
        self
    }

    /// The same rule with weight `w` (checked to be in [0, 1] when the engine is built).
    pub const fn with_weight(mut self, w: T) -> Self {
        self.weight = w;
        self
    }

    /// The antecedent literals, one per input.
    pub const fn antecedent(&self) -> &[Literal; NI] {
        &self.antecedent
    }
    /// The consequent literals, one per output.
    pub const fn consequent(&self) -> &[Literal; NO] {
        &self.consequent
    }
    /// The connective.
    pub const fn connective(&self) -> Connective {
        self.connective
    }
    /// The weight.
    pub const fn weight(&self) -> T {
        self.weight
    }

    /// The same rule with conditions on the outputs' terms (feature `chained`, fuzzylite's
    /// chained systems: an output variable in an antecedent). `links[o]` is a literal on output
    /// `o`'s terms, joined with the input literals by the rule's connective: `Is(t)` is the
    /// degree to which the rules *before this one* have activated term `t` of output `o` (their
    /// strengths for `o`, consequent hedges applied, combined by the output's aggregation: a
    /// Mamdani engine's s-norm, a Sugeno engine's sum; a rule at or below the engine's firing
    /// floor adds nothing), `Not(t)` one minus it, a hedged literal the hedges applied to it.
    /// This is fuzzylite 6.0's `Aggregated::activationDegree`, with rules evaluated in order
    /// as its `General` activation does; a rule's own and later rules' conclusions do not
    /// count. Two differences: an activation above 1 (a Sugeno sum) counts as 1, so that
    /// strengths stay degrees; and a rule whose consequent complements a term (`Not`, MATLAB's
    /// complement of the set) does not activate the term, where fuzzylite reads `then y is not
    /// a` as the hedge `not` on the strength (term `a` at 1 − w).
    ///
    /// ```
    /// # #[cfg(feature = "chained")] {
    /// use fuzzy_core::{Literal, Rule};
    /// // if x is A then y is B; if y is B then z is C (fires as strongly as the first rule).
    /// let first: Rule<f64, 1, 2> = Rule::new([Literal::Is(0)], [Literal::Is(1), Literal::Any]);
    /// let second: Rule<f64, 1, 2> = Rule::new([Literal::Any], [Literal::Any, Literal::Is(2)])
    ///     .with_links([Literal::Is(1), Literal::Any]);
    /// assert_eq!(second.links()[0], Literal::Is(1));
    /// # let _ = first;
    /// # }
    /// ```
    #[cfg(feature = "chained")]
    pub const fn with_links(mut self, links: [Literal; NO]) -> Self {
        self.links = links;
        self
    }

    /// The conditions on the outputs' terms, one per output (feature `chained`; all
    /// [`Literal::Any`] unless set by [`Rule::with_links`]).
    #[cfg(feature = "chained")]
    pub const fn links(&self) -> &[Literal; NO] {
        &self.links
    }

    /// Whether any output condition is set.
    #[cfg(feature = "chained")]
    #[inline]
    pub(crate) fn has_links(&self) -> bool {
        self.links.iter().any(|l| !matches!(l, Literal::Any))
    }
}

/// Rules from two-input tables written like the paper's Tables II and III.
///
/// Rows are the terms `row_terms` of input `row_input`, columns the terms `col_terms` of input
/// `col_input` (in the order the table prints them); `tables[o][r][c]` is the term of output
/// `o` for that cell. Rule `r * C + c` is the cell in row `r`, column `c`; other inputs are
/// "don't care". `NR` must equal `R * C`.
///
/// # Panics
/// If `NR != R * C` or an input index is out of bounds (compile errors in a `const`).
pub const fn grid<
    T: Real,
    const NI: usize,
    const NO: usize,
    const R: usize,
    const C: usize,
    const NR: usize,
>(
    row_input: usize,
    row_terms: [u8; R],
    col_input: usize,
    col_terms: [u8; C],
    tables: [[[u8; C]; R]; NO],
) -> [Rule<T, NI, NO>; NR] {
    assert!(NR == R * C, "grid: NR must equal rows × columns");
    assert!(
        row_input < NI && col_input < NI && row_input != col_input,
        "grid: bad input index"
    );
    let mut rules = [Rule::new([Literal::Any; NI], [Literal::Any; NO]); NR];
    let mut r = 0;
    while r < R {
        let mut c = 0;
        while c < C {
            let rule = &mut rules[r * C + c];
            rule.antecedent[row_input] = Literal::Is(row_terms[r]);
            rule.antecedent[col_input] = Literal::Is(col_terms[c]);
            let mut o = 0;
            while o < NO {
                rule.consequent[o] = Literal::Is(tables[o][r][c]);
                o += 1;
            }
            c += 1;
        }
        r += 1;
    }
    rules
}

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "these tests check exact values")]
mod tests {
    use super::*;

    #[test]
    fn grid_layout() {
        // 2 rows (input 0 terms 0, 1) × 3 columns (input 1 terms 2, 1, 0), one output.
        let rules: [Rule<f64, 2, 1>; 6] = grid(0, [0, 1], 1, [2, 1, 0], [[[5, 6, 7], [8, 9, 10]]]);
        assert_eq!(rules[0].antecedent(), &[Literal::Is(0), Literal::Is(2)]);
        assert_eq!(rules[2].antecedent(), &[Literal::Is(0), Literal::Is(0)]);
        assert_eq!(rules[4].antecedent(), &[Literal::Is(1), Literal::Is(1)]);
        assert_eq!(rules[4].consequent(), &[Literal::Is(9)]);
        assert_eq!(rules[5].weight(), 1.0);
        assert_eq!(rules[5].connective(), Connective::And);
        let r = rules[0].with_weight(0.5).with_connective(Connective::Or);
        assert_eq!((r.weight(), r.connective()), (0.5, Connective::Or));
    }
}
