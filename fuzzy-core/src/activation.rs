//! fuzzylite's activation methods (feature `activation`): which rules fire, and how strongly,
//! once every rule's strength is known ([`Activation`]).

use crate::num::Real;

/// fuzzylite's tolerance of comparisons (`fuzzylite::macheps`).
const MACHEPS: f64 = 1e-6;

/// How a comparison of [`Activation::Threshold`] compares a rule's strength with its value
/// (fuzzylite's `Threshold::Comparison`, to within 10⁻⁶ as fuzzylite compares).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Comparison {
    /// `<`.
    Less,
    /// `<=`.
    LessOrEqual,
    /// `==`.
    Equal,
    /// `!=`.
    NotEqual,
    /// `>=`.
    GreaterOrEqual,
    /// `>`.
    Greater,
}

impl Comparison {
    /// Every comparison, in fuzzylite's order.
    pub const ALL: [Self; 6] = [
        Self::Less,
        Self::LessOrEqual,
        Self::Equal,
        Self::NotEqual,
        Self::GreaterOrEqual,
        Self::Greater,
    ];

    /// fuzzylite's operator (`<`, `<=`, `==`, `!=`, `>=`, `>`).
    #[must_use]
    pub const fn symbol(self) -> &'static str {
        match self {
            Self::Less => "<",
            Self::LessOrEqual => "<=",
            Self::Equal => "==",
            Self::NotEqual => "!=",
            Self::GreaterOrEqual => ">=",
            Self::Greater => ">",
        }
    }

    /// Whether `a` compares so with `b` (equal to within 10⁻⁶).
    #[must_use]
    pub fn holds<T: Real>(self, a: T, b: T) -> bool {
        let eq = close(a, b);
        match self {
            Self::Less => !eq && a < b,
            Self::LessOrEqual => eq || a < b,
            Self::Equal => eq,
            Self::NotEqual => !eq,
            Self::GreaterOrEqual => eq || a > b,
            Self::Greater => !eq && a > b,
        }
    }
}

/// fuzzylite's `Op::isEq`: equal, or within its tolerance.
fn close<T: Real>(a: T, b: T) -> bool {
    let d = if a > b { a - b } else { b - a };
    !(a < b || b < a) || d < T::from_f64(MACHEPS)
}

/// Which rules fire once every rule's strength (weight and firing floor applied) is known:
/// fuzzylite's activation methods (`activation:` in a rule block, `src/activation/*.cpp`).
/// A rule that does not fire has strength 0; the strengths that [`Inference`](crate::Inference)
/// reports are those after the activation.
///
/// fuzzylite fires a rule only if its strength is above 0 (to within 10⁻⁶; the FLL reader
/// sets that as the engine's firing floor) and compares thresholds to within 10⁻⁶, as here.
/// Where fuzzylite's `Highest` and `Lowest` meet equal strengths, the order among them is its
/// priority queue's; here the earlier rule comes first.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Activation<T> {
    /// Every rule fires (MATLAB's only method; fuzzylite's `General`).
    #[default]
    General,
    /// The first `rules` rules, in order, whose strength is above 0 and at least `threshold`.
    First {
        /// How many.
        rules: u16,
        /// The least strength.
        threshold: T,
    },
    /// The last `rules` rules, as [`Activation::First`] from the end.
    Last {
        /// How many.
        rules: u16,
        /// The least strength.
        threshold: T,
    },
    /// The `rules` strongest rules above 0.
    Highest {
        /// How many.
        rules: u16,
    },
    /// The `rules` weakest rules above 0.
    Lowest {
        /// How many.
        rules: u16,
    },
    /// Every rule, its strength divided by the sum of all (0 if the sum is 0).
    Proportional,
    /// The rules whose strength compares so with `value`.
    Threshold {
        /// The comparison.
        comparison: Comparison,
        /// The value compared with.
        value: T,
    },
}

impl<T: Real> Activation<T> {
    /// fuzzylite's name of the method (`General`, `First`, …).
    #[must_use]
    pub const fn fll_name(&self) -> &'static str {
        match self {
            Self::General => "General",
            Self::First { .. } => "First",
            Self::Last { .. } => "Last",
            Self::Highest { .. } => "Highest",
            Self::Lowest { .. } => "Lowest",
            Self::Proportional => "Proportional",
            Self::Threshold { .. } => "Threshold",
        }
    }

    /// Applies the method to the strengths `w`, in rule order.
    pub(crate) fn apply(&self, w: &mut [T]) {
        let fires = |x: T| x > T::ZERO;
        match *self {
            Self::General => {}
            Self::First { rules, threshold } => {
                let mut left = rules;
                for x in w.iter_mut() {
                    if left > 0 && fires(*x) && Comparison::GreaterOrEqual.holds(*x, threshold) {
                        left -= 1;
                    } else {
                        *x = T::ZERO;
                    }
                }
            }
            Self::Last { rules, threshold } => {
                let mut left = rules;
                for x in w.iter_mut().rev() {
                    if left > 0 && fires(*x) && Comparison::GreaterOrEqual.holds(*x, threshold) {
                        left -= 1;
                    } else {
                        *x = T::ZERO;
                    }
                }
            }
            Self::Highest { rules } => keep_extremes(w, rules, |a, b| a > b),
            Self::Lowest { rules } => keep_extremes(w, rules, |a, b| a < b),
            Self::Proportional => {
                let sum = w.iter().fold(T::ZERO, |s, &x| s + x);
                for x in w.iter_mut() {
                    *x = if sum > T::ZERO { *x / sum } else { T::ZERO };
                }
            }
            Self::Threshold { comparison, value } => {
                for x in w.iter_mut() {
                    if !comparison.holds(*x, value) {
                        *x = T::ZERO;
                    }
                }
            }
        }
    }
}

/// Keeps the `n` strengths above 0 that come first by `better` (the earlier one of equals),
/// zeroes the others: `n` passes over `w`, each taking the best strength not yet taken. A
/// taken strength is marked by negating it (strengths are never negative), then restored.
fn keep_extremes<T: Real>(w: &mut [T], n: u16, better: impl Fn(T, T) -> bool) {
    for _ in 0..n {
        let mut best: Option<usize> = None;
        for (i, &x) in w.iter().enumerate() {
            if x > T::ZERO && best.is_none_or(|b| better(x, w.get(b).copied().unwrap_or(x))) {
                best = Some(i);
            }
        }
        match best.and_then(|b| w.get_mut(b)) {
            Some(x) => *x = -*x,
            None => break,
        }
    }
    for x in w.iter_mut() {
        *x = if *x < T::ZERO { -*x } else { T::ZERO };
    }
}

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "these tests check exact values")]
mod tests {
    use super::*;

    fn applied(a: Activation<f64>, w: &[f64]) -> [f64; 6] {
        let mut out = [0.0; 6];
        out[..w.len()].copy_from_slice(w);
        a.apply(&mut out[..w.len()]);
        out
    }

    const W: [f64; 6] = [0.2, 0.0, 0.7, 0.5, 0.7, 0.1];

    #[test]
    fn each_method() {
        use Activation::*;
        assert_eq!(applied(General, &W), W);
        assert_eq!(
            applied(
                First {
                    rules: 2,
                    threshold: 0.3
                },
                &W
            ),
            [0.0, 0.0, 0.7, 0.5, 0.0, 0.0]
        );
        assert_eq!(
            applied(
                First {
                    rules: 1,
                    threshold: 0.0
                },
                &W
            ),
            [0.2, 0.0, 0.0, 0.0, 0.0, 0.0]
        );
        assert_eq!(
            applied(
                Last {
                    rules: 2,
                    threshold: 0.0
                },
                &W
            ),
            [0.0, 0.0, 0.0, 0.0, 0.7, 0.1]
        );
        assert_eq!(
            applied(
                Last {
                    rules: 9,
                    threshold: 0.5
                },
                &W
            ),
            [0.0, 0.0, 0.7, 0.5, 0.7, 0.0]
        );
        // Equal strengths: the earlier rule first.
        assert_eq!(
            applied(Highest { rules: 1 }, &W),
            [0.0, 0.0, 0.7, 0.0, 0.0, 0.0]
        );
        assert_eq!(
            applied(Highest { rules: 3 }, &W),
            [0.0, 0.0, 0.7, 0.5, 0.7, 0.0]
        );
        assert_eq!(applied(Highest { rules: 0 }, &W), [0.0; 6]);
        // A rule at 0 is never among the lowest.
        assert_eq!(
            applied(Lowest { rules: 2 }, &W),
            [0.2, 0.0, 0.0, 0.0, 0.0, 0.1]
        );
        assert_eq!(applied(Lowest { rules: 99 }, &W), W);
        let p = applied(Proportional, &W);
        assert!((p.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        assert_eq!(p[2], 0.7 / W.iter().sum::<f64>());
        assert_eq!(applied(Proportional, &[0.0, 0.0]), [0.0; 6]);
        let t = |comparison, value| applied(Threshold { comparison, value }, &W);
        assert_eq!(t(Comparison::Greater, 0.5), [0.0, 0.0, 0.7, 0.0, 0.7, 0.0]);
        assert_eq!(
            t(Comparison::GreaterOrEqual, 0.5),
            [0.0, 0.0, 0.7, 0.5, 0.7, 0.0]
        );
        assert_eq!(t(Comparison::Less, 0.5), [0.2, 0.0, 0.0, 0.0, 0.0, 0.1]);
        assert_eq!(
            t(Comparison::LessOrEqual, 0.5),
            [0.2, 0.0, 0.0, 0.5, 0.0, 0.1]
        );
        assert_eq!(t(Comparison::Equal, 0.7), [0.0, 0.0, 0.7, 0.0, 0.7, 0.0]);
        assert_eq!(t(Comparison::NotEqual, 0.7), [0.2, 0.0, 0.0, 0.5, 0.0, 0.1]);
    }

    #[test]
    fn comparisons_within_fuzzylites_tolerance() {
        assert!(Comparison::Equal.holds(0.5, 0.5 + 5e-7));
        assert!(!Comparison::Greater.holds(0.5 + 5e-7, 0.5));
        assert!(Comparison::GreaterOrEqual.holds(0.5 - 5e-7, 0.5));
        assert!(!Comparison::Less.holds(0.5 - 5e-7, 0.5));
        assert!(Comparison::LessOrEqual.holds(0.5 + 5e-7, 0.5));
        assert!(Comparison::NotEqual.holds(0.5, 0.5 + 2e-6));
        // Within, not at: a difference of exactly the tolerance is a difference.
        assert!(!Comparison::Equal.holds(0.0, 1e-6));
        assert_eq!(
            Comparison::ALL.map(Comparison::symbol),
            ["<", "<=", "==", "!=", ">=", ">"]
        );
    }
}
