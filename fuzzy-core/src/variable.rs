//! Linguistic variables: a range and up to `NT` named terms.

use crate::bounded::Bounded;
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

/// An unnamed singleton at 0: what a deserialised variable's unused slots hold.
impl<T: Default> Default for Term<T> {
    fn default() -> Self {
        Self {
            name: Name::EMPTY,
            mf: Mf::Singleton { c: T::default() },
        }
    }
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
// The unused slots of a deserialised `terms` hold `Default` terms.
#[cfg_attr(
    feature = "serde",
    serde(bound(deserialize = "T: serde::Deserialize<'de> + Copy + Default"))
)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Variable<T, const NT: usize> {
    pub(crate) name: Name,
    pub(crate) lo: T,
    pub(crate) hi: T,
    pub(crate) terms: Bounded<Term<T>, NT>,
}

impl<T, const NT: usize> Variable<T, NT> {
    /// Whether a term's shape is smooth (needs a math backend).
    pub(crate) const fn is_smooth(&self) -> bool {
        let terms = self.terms.as_slice();
        let mut i = 0;
        while i < terms.len() {
            if !terms[i].mf.is_piecewise_linear() {
                return true;
            }
            i += 1;
        }
        false
    }
}

/// Whether any of `vars` has a smooth term.
pub(crate) const fn any_smooth<T, const NT: usize>(vars: &[Variable<T, NT>]) -> bool {
    let mut i = 0;
    while i < vars.len() {
        if vars[i].is_smooth() {
            return true;
        }
        i += 1;
    }
    false
}

impl<T: Copy, const NT: usize> Variable<T, NT> {
    /// A variable with the `K` terms `terms`: `K` may be fewer than the capacity `NT` (the
    /// largest term count of the engine's variables).
    ///
    /// # Panics
    /// If `name` is too long or `K > NT` (compile errors in a `const`, the second naming the
    /// variable: `variable 'offset': 6 terms, more than the engine's term capacity 5`).
    pub const fn new<const K: usize>(name: &str, lo: T, hi: T, terms: [Term<T>; K]) -> Self {
        if K > NT {
            let m = crate::error::Message::new()
                .push("variable '")
                .push(name)
                .push("': ")
                .push_count(K)
                .push(" terms, more than the engine's term capacity ")
                .push_count(NT);
            panic!("{}", m.as_str())
        }
        Self::with_terms(name, lo, hi, &terms)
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
        Self {
            name: Name::new(name),
            lo,
            hi,
            terms: Bounded::from_slice(terms, filler),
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
    pub const fn terms(&self) -> &[Term<T>] {
        self.terms.as_slice()
    }

    /// Replaces each term's shape by `f(term index, shape)`, unchecked: the engine that owns
    /// the variable checks it again.
    pub(crate) fn map_mfs(&mut self, mut f: impl FnMut(usize, Mf<T>) -> Mf<T>) {
        let len = self.terms.as_slice().len();
        for (t, term) in self.terms.slots_mut().iter_mut().take(len).enumerate() {
            term.mf = f(t, term.mf);
        }
    }
}

impl<T: Real, const NT: usize> Variable<T, NT> {
    /// The membership degree of `x` in each term (entries past the term count are 0).
    #[inline]
    pub fn fuzzify<M: Math<T>>(&self, x: T) -> [T; NT] {
        self.per_term(|mf| mf.eval::<M>(x))
    }

    /// The membership degree of `x` in each term, into `mu` (emptied first; one entry per
    /// term), for a variable that passed the configuration checks ([`Mf::degree`](crate::mf::Mf)).
    #[cfg_attr(target_pointer_width = "64", inline(always))]
    #[cfg_attr(not(target_pointer_width = "64"), inline)]
    pub(crate) fn degrees_into<M: Math<T>>(&self, x: T, mu: &mut heapless::Vec<T, NT>) {
        mu.clear();
        for term in self.terms() {
            // At most `NT` terms: never full.
            let _ = mu.push(term.mf.degree::<M>(x));
        }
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
