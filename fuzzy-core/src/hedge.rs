//! fuzzylite's hedges (feature `hedges`): `very`, `somewhat`, `extremely`, `seldom` and `not`,
//! in chains such as `not very`.
//!
//! In an antecedent a chain changes the term's membership degree μ; in a consequent it changes
//! the rule's strength for that output (as fuzzylite's `Consequent::modify` does). The formulas
//! are fuzzylite 6.0's (`src/hedge/*.cpp`):
//!
//! | hedge | h(μ) |
//! |---|---|
//! | `not` | 1 − μ |
//! | `very` | μ² |
//! | `somewhat` | √μ |
//! | `extremely` | 2μ² for μ ≤ ½, else 1 − 2(1 − μ)² |
//! | `seldom` | √(μ/2) for μ ≤ ½, else 1 − √((1 − μ)/2) |
//!
//! A chain applies right to left, as it reads: `not very A` is 1 − μ_A². `somewhat` and
//! `seldom` take a square root from the engine's math backend ([`Math::sqrt`]); an engine
//! whose backend is [`NoMath`](crate::NoMath) refuses them when it is checked. (fuzzylite's
//! `any` is `Literal::Any`.) Without the feature, [`Literal`](crate::Literal) has no hedged
//! variant and an engine pays nothing for hedges.

use crate::num::{Math, Real};

/// One hedge.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Hedge {
    /// 1 − μ.
    Not,
    /// μ².
    Very,
    /// √μ.
    Somewhat,
    /// 2μ² for μ ≤ ½, else 1 − 2(1 − μ)² (contrast intensification).
    Extremely,
    /// √(μ/2) for μ ≤ ½, else 1 − √((1 − μ)/2).
    Seldom,
}

impl Hedge {
    /// Every hedge, in the order of their codes.
    pub const ALL: [Self; 5] = [
        Self::Not,
        Self::Very,
        Self::Somewhat,
        Self::Extremely,
        Self::Seldom,
    ];

    /// fuzzylite's name (`very`, …).
    pub const fn name(self) -> &'static str {
        match self {
            Self::Not => "not",
            Self::Very => "very",
            Self::Somewhat => "somewhat",
            Self::Extremely => "extremely",
            Self::Seldom => "seldom",
        }
    }

    /// The hedge named `name` (fuzzylite's spelling), if any.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|h| h.name() == name)
    }

    /// Whether it takes a square root (needs a math backend).
    pub const fn needs_math(self) -> bool {
        matches!(self, Self::Somewhat | Self::Seldom)
    }

    const fn code(self) -> u16 {
        match self {
            Self::Not => 1,
            Self::Very => 2,
            Self::Somewhat => 3,
            Self::Extremely => 4,
            Self::Seldom => 5,
        }
    }

    const fn from_code(code: u16) -> Option<Self> {
        match code {
            1 => Some(Self::Not),
            2 => Some(Self::Very),
            3 => Some(Self::Somewhat),
            4 => Some(Self::Extremely),
            5 => Some(Self::Seldom),
            _ => None,
        }
    }

    /// h(μ) for μ in [0, 1] (clamped to it first, NaN to 0, so a square root never sees a
    /// negative number and the result stays in [0, 1]).
    #[inline]
    pub fn apply<T: Real, M: Math<T>>(self, mu: T) -> T {
        // NaN (never a degree the engine makes) reads as 0.
        let mu = if mu > T::ZERO {
            mu.min(T::ONE)
        } else {
            T::ZERO
        };
        let half = T::ONE.half();
        let two = T::ONE + T::ONE;
        match self {
            Self::Not => T::ONE - mu,
            Self::Very => mu * mu,
            Self::Somewhat => M::sqrt(mu),
            Self::Extremely => {
                if mu <= half {
                    two * mu * mu
                } else {
                    let c = T::ONE - mu;
                    T::ONE - two * c * c
                }
            }
            Self::Seldom => {
                if mu <= half {
                    M::sqrt(mu.half())
                } else {
                    T::ONE - M::sqrt((T::ONE - mu).half())
                }
            }
        }
    }
}

/// A chain of up to [`Hedges::CAPACITY`] hedges, as written: `not very` is
/// `Hedges::new(&[Hedge::Not, Hedge::Very])`, 1 − μ².
///
/// Packed in a `u16` (three bits per hedge, the innermost lowest), so a hedged
/// [`Literal`](crate::Literal) is four bytes.
#[derive(Clone, Copy, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Hedges(u16);

impl Hedges {
    /// The most hedges a chain holds.
    pub const CAPACITY: usize = 5;
    /// No hedge.
    pub const NONE: Self = Self(0);

    /// The chain `hedges`, outermost first (as written).
    ///
    /// # Panics
    /// If there are more than [`Self::CAPACITY`] (a compile error in a `const`).
    pub const fn new(hedges: &[Hedge]) -> Self {
        match Self::try_new(hedges) {
            Some(h) => h,
            None => panic!("Hedges::new: more than 5 hedges"),
        }
    }

    /// The chain `hedges`, outermost first, or `None` if there are more than
    /// [`Self::CAPACITY`].
    pub const fn try_new(hedges: &[Hedge]) -> Option<Self> {
        if hedges.len() > Self::CAPACITY {
            return None;
        }
        let mut bits = 0u16;
        let mut i = 0;
        while i < hedges.len() {
            // The last written is the innermost: lowest bits.
            bits |= hedges[i].code() << (3 * (hedges.len() - 1 - i));
            i += 1;
        }
        Some(Self(bits))
    }

    /// How many hedges.
    pub const fn len(self) -> usize {
        let mut n = 0;
        let mut bits = self.0;
        while bits != 0 {
            n += 1;
            bits >>= 3;
        }
        n
    }

    /// Whether there is none.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// Whether the bits are a chain [`Hedges::new`] makes: every group of three a hedge's
    /// code up to the outermost, none after it (a deserialized value may be anything).
    pub const fn is_valid(self) -> bool {
        let mut bits = self.0;
        while bits != 0 {
            if Hedge::from_code(bits & 7).is_none() {
                return false;
            }
            bits >>= 3;
        }
        true
    }

    /// Whether it is `not` alone.
    pub const fn is_not(self) -> bool {
        self.0 == Hedge::Not.code()
    }

    /// The hedge at `i`, outermost first.
    pub const fn get(self, i: usize) -> Option<Hedge> {
        let n = self.len();
        if i >= n {
            return None;
        }
        Hedge::from_code((self.0 >> (3 * (n - 1 - i))) & 7)
    }

    /// The hedges, outermost first (as written).
    pub fn iter(self) -> impl Iterator<Item = Hedge> + Clone {
        (0..self.len()).filter_map(move |i| self.get(i))
    }

    /// Whether some hedge takes a square root.
    pub const fn needs_math(self) -> bool {
        let mut bits = self.0;
        while bits != 0 {
            if matches!(Hedge::from_code(bits & 7), Some(h) if h.needs_math()) {
                return true;
            }
            bits >>= 3;
        }
        false
    }

    /// Whether `not` is among them.
    pub const fn has_not(self) -> bool {
        let mut bits = self.0;
        while bits != 0 {
            if bits & 7 == Hedge::Not.code() {
                return true;
            }
            bits >>= 3;
        }
        false
    }

    /// `outer` applied after `self` (`outer` written first), or `None` if more than
    /// [`Self::CAPACITY`] in all.
    pub const fn then(self, outer: Self) -> Option<Self> {
        if self.len() + outer.len() > Self::CAPACITY {
            return None;
        }
        Some(Self(self.0 | outer.0 << (3 * self.len())))
    }

    /// The hedges of `self` applied after `inner` (so `inner.then(rest) == self`), or `None`
    /// if `self` does not start (innermost) with `inner`.
    pub const fn after(self, inner: Self) -> Option<Self> {
        let n = 3 * inner.len();
        if n > 15 {
            return None;
        }
        let mask = (1u16 << n) - 1;
        if self.0 & mask == inner.0 {
            Some(Self(self.0 >> n))
        } else {
            None
        }
    }

    /// The chain applied to μ, innermost first.
    #[inline]
    pub fn apply<T: Real, M: Math<T>>(self, mut mu: T) -> T {
        let mut bits = self.0;
        while let Some(h) = Hedge::from_code(bits & 7) {
            mu = h.apply::<T, M>(mu);
            bits >>= 3;
        }
        mu
    }
}

/// fuzzylite's `.fis` code of a hedge chain: the fraction of a rule index (`.01` seldom, `.05`
/// somewhat, `.2` very, `.3` extremely, `.4` very very; a negative index adds `not` outside).
/// `None` for a chain those codes cannot write.
pub(crate) fn fis_code(h: Hedges) -> Option<(bool, &'static str)> {
    use Hedge::{Extremely, Not, Seldom, Somewhat, Very};
    let (negated, rest) = match h.get(0) {
        Some(Not) => (true, h.after_outer()),
        _ => (false, h),
    };
    let code = match (rest.len(), rest.get(0), rest.get(1)) {
        (1, Some(Seldom), _) => "01",
        (1, Some(Somewhat), _) => "05",
        (1, Some(Very), _) => "2",
        (1, Some(Extremely), _) => "3",
        (2, Some(Very), Some(Very)) => "4",
        _ => return None,
    };
    Some((negated, code))
}

/// The hedges of fuzzylite's `.fis` fraction `frac` (the fractional part of |index|; within
/// 10⁻⁶, as fuzzylite compares), or `None` for a fraction that is no code. (`.99`, fuzzylite's
/// `any`, is not read.)
pub(crate) fn from_fis_fraction(frac: f64) -> Option<Hedges> {
    use Hedge::{Extremely, Seldom, Somewhat, Very};
    let codes: [(f64, &[Hedge]); 5] = [
        (0.01, &[Seldom]),
        (0.05, &[Somewhat]),
        (0.2, &[Very]),
        (0.3, &[Extremely]),
        (0.4, &[Very, Very]),
    ];
    codes
        .iter()
        .find(|(c, _)| (frac - c).abs() < 1e-6)
        .map(|(_, h)| Hedges::new(h))
}

impl Hedges {
    /// The chain without its outermost hedge.
    const fn after_outer(self) -> Self {
        let n = self.len();
        if n == 0 {
            return self;
        }
        Self(self.0 & ((1u16 << (3 * (n - 1))) - 1))
    }
}

impl core::fmt::Debug for Hedges {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

#[cfg(test)]
#[expect(clippy::float_cmp, reason = "these tests check exact values")]
mod tests {
    extern crate std;
    use super::*;
    use crate::num::NoMath;
    use std::vec::Vec;

    #[test]
    fn fuzzylites_formulas() {
        type M = crate::DefaultMath;
        for &(mu, very, extremely) in &[
            (0.0, 0.0, 0.0),
            (0.25, 0.0625, 0.125),
            (0.5, 0.25, 0.5),
            (0.75, 0.5625, 0.875),
            (1.0, 1.0, 1.0),
        ] {
            assert_eq!(Hedge::Very.apply::<f64, NoMath>(mu), very);
            assert_eq!(Hedge::Extremely.apply::<f64, NoMath>(mu), extremely);
            assert_eq!(Hedge::Not.apply::<f64, NoMath>(mu), 1.0 - mu);
            if <M as Math<f64>>::AVAILABLE {
                assert!((Hedge::Somewhat.apply::<f64, M>(mu) - mu.sqrt()).abs() < 1e-15);
                let seldom = if mu <= 0.5 {
                    (0.5 * mu).sqrt()
                } else {
                    1.0 - (0.5 * (1.0 - mu)).sqrt()
                };
                assert!((Hedge::Seldom.apply::<f64, M>(mu) - seldom).abs() < 1e-15);
            }
        }
        // Outside [0, 1] (never a membership degree): clamped, no NaN from a square root.
        assert_eq!(Hedge::Very.apply::<f64, NoMath>(-2.0), 0.0);
        assert_eq!(Hedge::Extremely.apply::<f64, NoMath>(3.0), 1.0);
        assert_eq!(Hedge::Not.apply::<f64, NoMath>(f64::NAN), 1.0);
        assert_eq!(Hedge::Somewhat.apply::<f64, M>(-1.0), 0.0);
    }

    #[test]
    fn chains_apply_right_to_left() {
        let not_very = Hedges::new(&[Hedge::Not, Hedge::Very]);
        assert_eq!(not_very.apply::<f64, NoMath>(0.5), 0.75);
        let very_not = Hedges::new(&[Hedge::Very, Hedge::Not]);
        assert_eq!(very_not.apply::<f64, NoMath>(0.25), 0.5625);
        assert_eq!(Hedges::NONE.apply::<f64, NoMath>(0.3), 0.3);
        assert_eq!(not_very.len(), 2);
        assert_eq!(
            not_very.iter().collect::<Vec<_>>(),
            [Hedge::Not, Hedge::Very]
        );
        assert_eq!(not_very.get(0), Some(Hedge::Not));
        assert_eq!(not_very.get(2), None);
        assert!(not_very.has_not() && !very_not.needs_math());
        assert!(!Hedges::new(&[Hedge::Very]).has_not());
        assert!(Hedges::new(&[Hedge::Very, Hedge::Seldom]).needs_math());
        assert_eq!(std::format!("{not_very:?}"), "[Not, Very]");
    }

    #[test]
    fn capacity_composition_and_names() {
        let five = [Hedge::Very; 5];
        assert_eq!(Hedges::new(&five).len(), 5);
        assert_eq!(Hedges::try_new(&[Hedge::Very; 6]), None);
        let very = Hedges::new(&[Hedge::Very]);
        let ext = Hedges::new(&[Hedge::Extremely]);
        // extremely, then very: "very extremely".
        let both = ext.then(very).unwrap();
        assert_eq!(both, Hedges::new(&[Hedge::Very, Hedge::Extremely]));
        assert_eq!(both.after(ext), Some(very));
        assert_eq!(both.after(very), None);
        assert_eq!(both.after(Hedges::NONE), Some(both));
        assert_eq!(Hedges::new(&five).then(very), None);
        assert_eq!(
            Hedges::new(&five).after(Hedges::new(&five)),
            Some(Hedges::NONE)
        );
        for h in Hedge::ALL {
            assert_eq!(Hedge::from_name(h.name()), Some(h));
        }
        assert_eq!(Hedge::from_name("any"), None);
    }

    #[test]
    fn fis_codes_round_trip() {
        use Hedge::{Extremely, Not, Seldom, Somewhat, Very};
        for (frac, chain, code) in [
            (0.01, &[Seldom][..], "01"),
            (0.05, &[Somewhat], "05"),
            (0.2, &[Very], "2"),
            (0.3, &[Extremely], "3"),
            (0.4, &[Very, Very], "4"),
        ] {
            let h = Hedges::new(chain);
            assert_eq!(from_fis_fraction(frac), Some(h));
            // As a decimal reads back: 2.3 − 2 is 0.2999….
            assert_eq!(from_fis_fraction((2.0 + frac) - 2.0), Some(h));
            assert_eq!(fis_code(h), Some((false, code)));
            let mut not = [Not; 3];
            not[1..=chain.len()].copy_from_slice(chain);
            let negated = Hedges::new(&not[..=chain.len()]);
            assert_eq!(fis_code(negated), Some((true, code)));
        }
        assert_eq!(from_fis_fraction(0.5), None);
        assert_eq!(from_fis_fraction(0.99), None);
        for chain in [
            &[Not][..],
            &[Very, Not],
            &[Very, Somewhat],
            &[Very, Very, Very],
            &[Not, Not, Very],
        ] {
            assert_eq!(fis_code(Hedges::new(chain)), None, "{chain:?}");
        }
        assert_eq!(Hedges::NONE.after_outer(), Hedges::NONE);
    }

    #[cfg(feature = "fixed")]
    #[test]
    fn q16_agrees_with_f64() {
        use crate::Q16;
        type M = crate::DefaultMath;
        for h in Hedge::ALL {
            if h.needs_math() && !<M as Math<Q16>>::AVAILABLE {
                continue;
            }
            for k in 0..=64 {
                let mu = f64::from(k) / 64.0;
                let q = h.apply::<Q16, M>(Q16::from_f64(mu)).to_f64();
                let f = h.apply::<f64, M>(mu);
                assert!((q - f).abs() < 4e-5, "{h:?}({mu}) = {q} in Q16, {f} in f64");
            }
        }
    }
}
