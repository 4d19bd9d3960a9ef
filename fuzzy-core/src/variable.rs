//! Linguistic variables: a range and up to `NT` named terms.

use crate::mf::Mf;
use crate::name::Name;
use crate::num::{Math, Real};

/// A named membership function.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Term<T> {
    /// The term's name (`"N"`, `"Far"`, ...).
    pub name: Name,
    /// Its membership function.
    pub mf: Mf<T>,
}

impl<T> Term<T> {
    /// A term.
    ///
    /// # Panics
    /// If `name` is longer than [`crate::NAME_CAPACITY`] bytes (a compile error in a `const`).
    pub const fn new(name: &str, mf: Mf<T>) -> Self {
        Self {
            name: Name::new(name),
            mf,
        }
    }
}

/// A linguistic variable: a name, a range `[lo, hi]` and between 1 and `NT` terms.
///
/// For inputs, the range is used only by [`crate::InputPolicy::Clamp`] (MATLAB does not clip
/// inputs). For Mamdani outputs it is the universe the defuzzifier integrates or samples over.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Variable<T, const NT: usize> {
    pub(crate) name: Name,
    pub(crate) lo: T,
    pub(crate) hi: T,
    #[cfg_attr(feature = "serde", serde(with = "serde_big_array::BigArray"))]
    pub(crate) terms: [Term<T>; NT],
    pub(crate) n_terms: usize,
}

impl<T: Copy, const NT: usize> Variable<T, NT> {
    /// A variable with exactly `NT` terms.
    ///
    /// # Panics
    /// If `name` is too long (a compile error in a `const`).
    pub const fn new(name: &str, lo: T, hi: T, terms: [Term<T>; NT]) -> Self {
        Self {
            name: Name::new(name),
            lo,
            hi,
            terms,
            n_terms: NT,
        }
    }

    /// A variable with `terms.len()` terms, which may be fewer than the capacity `NT`. More
    /// than `NT` is reported when the engine is built ([`crate::ErrorKind::TooManyTerms`]).
    ///
    /// # Panics
    /// If `name` is too long (a compile error in a `const`).
    pub const fn with_terms(name: &str, lo: T, hi: T, terms: &[Term<T>]) -> Self {
        let filler = Term {
            name: Name::EMPTY,
            mf: Mf::Singleton { c: lo },
        };
        let mut arr = [filler; NT];
        let mut i = 0;
        while i < terms.len() && i < NT {
            arr[i] = terms[i];
            i += 1;
        }
        Self {
            name: Name::new(name),
            lo,
            hi,
            terms: arr,
            n_terms: terms.len(),
        }
    }

    /// The variable's name.
    pub const fn name(&self) -> &Name {
        &self.name
    }

    /// The range `(lo, hi)`.
    pub const fn range(&self) -> (T, T) {
        (self.lo, self.hi)
    }

    /// The terms in use.
    pub fn terms(&self) -> &[Term<T>] {
        let (used, _) = self.terms.split_at(self.n_terms.min(NT));
        used
    }
}

impl<T: Real, const NT: usize> Variable<T, NT> {
    /// The membership degree of `x` in each term (entries past the term count are 0).
    #[inline]
    pub fn fuzzify<M: Math<T>>(&self, x: T) -> [T; NT] {
        self.per_term(|mf| mf.eval::<M>(x))
    }

    /// As [`Variable::fuzzify`], for a variable that passed the configuration checks
    /// ([`Mf::degree`](crate::mf::Mf)).
    #[inline]
    pub(crate) fn degrees<M: Math<T>>(&self, x: T) -> [T; NT] {
        self.per_term(|mf| mf.degree::<M>(x))
    }

    /// `f` of each term's shape (entries past the term count are 0).
    #[inline]
    fn per_term(&self, f: impl Fn(&Mf<T>) -> T) -> [T; NT] {
        let mut mu = [T::ZERO; NT];
        for (m, term) in mu.iter_mut().zip(self.terms()) {
            *m = f(&term.mf);
        }
        mu
    }
}

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "these tests check exact values")]
mod tests {
    use super::*;
    use crate::num::DefaultMath;

    #[test]
    fn fuzzify_into_fixed_array() {
        let v: Variable<f64, 4> = Variable::with_terms(
            "d",
            0.0,
            10.0,
            &[
                Term::new("near", Mf::left_shoulder(0.0, 5.0)),
                Term::new("far", Mf::right_shoulder(0.0, 5.0)),
            ],
        );
        assert_eq!(v.terms().len(), 2);
        assert_eq!(v.fuzzify::<DefaultMath>(2.5), [0.5, 0.5, 0.0, 0.0]);
        assert_eq!(v.range(), (0.0, 10.0));
        assert_eq!(v.name().as_str(), "d");
    }
}
