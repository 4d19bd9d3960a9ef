//! [`Bounded`]: up to `N` items in a fixed array, built in `const` code.
//!
//! `heapless::Vec` holds the implied sets that inference builds at run time. The parts of an
//! engine (a variable's terms, the inputs, outputs and rules) are built by `const fn`
//! constructors instead, where `heapless::Vec::push` cannot run and where a constructor cannot
//! fail: it records how many items it was given, and the engine's configuration check reports a
//! count over the capacity as an error that names the variable ([`crate::ErrorKind::TooManyTerms`]).
//! Every reader sees only the items in use.

use core::ops::Deref;

/// Up to `N` items of type `T`: the first [`len`](Bounded::len) slots of an array.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Bounded<T, const N: usize> {
    items: [T; N],
    /// How many items the builder was given; more than `N` only before the configuration
    /// check rejects it.
    given: usize,
}

impl<T: Copy, const N: usize> Bounded<T, N> {
    /// All `N` slots in use.
    pub(crate) const fn full(items: [T; N]) -> Self {
        Self { items, given: N }
    }

    /// The first `given` of `items` in use (the rest are ignored).
    pub(crate) const fn first(items: [T; N], given: usize) -> Self {
        Self { items, given }
    }

    /// The items of `slice`, the unused slots set to `filler`. More than `N` items keeps the
    /// first `N` and records the count for the configuration check.
    pub(crate) const fn from_slice(slice: &[T], filler: T) -> Self {
        let mut items = [filler; N];
        let mut i = 0;
        while i < slice.len() && i < N {
            items[i] = slice[i];
            i += 1;
        }
        Self {
            items,
            given: slice.len(),
        }
    }

    /// Every slot, for a builder that fills them in place; [`Bounded::set_len`] says how many.
    pub(crate) fn slots_mut(&mut self) -> &mut [T; N] {
        &mut self.items
    }

    /// Sets how many slots are in use.
    pub(crate) fn set_len(&mut self, len: usize) {
        self.given = len;
    }
}

impl<T, const N: usize> Bounded<T, N> {
    /// The items the builder was given, counted (may exceed `N`).
    pub(crate) const fn given(&self) -> usize {
        self.given
    }

    /// The items in use, in order: the array's iterator, cut at the count. (Not the slice's:
    /// over the whole array, whose length is a constant, the optimiser unrolls and folds loops
    /// as it did for the `(array, count)` pairs this type replaces.)
    #[inline]
    pub(crate) fn iter(&self) -> core::iter::Take<core::slice::Iter<'_, T>> {
        self.items.iter().take(self.given)
    }

    /// The items in use.
    pub(crate) const fn as_slice(&self) -> &[T] {
        let len = if self.given < N { self.given } else { N };
        self.items.split_at(len).0
    }

    /// Every slot, used or not (for `const` code that copies every slot: quantisation).
    #[cfg(feature = "fixed")]
    pub(crate) const fn slots(&self) -> &[T; N] {
        &self.items
    }
}

impl<T, const N: usize> Deref for Bounded<T, N> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        self.as_slice()
    }
}

impl<'a, T, const N: usize> IntoIterator for &'a Bounded<T, N> {
    type Item = &'a T;
    type IntoIter = core::iter::Take<core::slice::Iter<'a, T>>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

/// Equal when the items in use are: what unused slots hold does not matter.
impl<T: PartialEq, const N: usize> PartialEq for Bounded<T, N> {
    fn eq(&self, other: &Self) -> bool {
        self.given == other.given && **self == **other
    }
}

#[cfg(feature = "defmt")]
impl<T: defmt::Format, const N: usize> defmt::Format for Bounded<T, N> {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(f, "{=[?]}", &**self);
    }
}

/// A list of the items in use.
#[cfg(feature = "serde")]
impl<T: serde::Serialize, const N: usize> serde::Serialize for Bounded<T, N> {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.iter())
    }
}

/// A list of at most `N` items; the unused slots hold `T::default()`.
#[cfg(feature = "serde")]
impl<'de, T, const N: usize> serde::Deserialize<'de> for Bounded<T, N>
where
    T: serde::Deserialize<'de> + Copy + Default,
{
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Visitor<T, const N: usize>(core::marker::PhantomData<T>);
        impl<'de, T, const N: usize> serde::de::Visitor<'de> for Visitor<T, N>
        where
            T: serde::Deserialize<'de> + Copy + Default,
        {
            type Value = Bounded<T, N>;
            fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                write!(f, "a list of at most {N} items")
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> Result<Self::Value, A::Error> {
                let mut out = Bounded::from_slice(&[], T::default());
                while let Some(item) = seq.next_element()? {
                    let Some(slot) = out.items.get_mut(out.given) else {
                        return Err(serde::de::Error::invalid_length(N + 1, &self));
                    };
                    *slot = item;
                    out.given += 1;
                }
                Ok(out)
            }
        }
        deserializer.deserialize_seq(Visitor::<T, N>(core::marker::PhantomData))
    }
}

#[cfg(test)]
mod tests {
    use super::Bounded;

    #[test]
    fn only_the_items_in_use_are_seen() {
        let b = Bounded::<u8, 3>::from_slice(&[7, 8], 0);
        assert_eq!((&*b, b.given()), (&[7, 8][..], 2));
        assert_eq!(b.as_slice(), &[7, 8]);
        // Unused slots do not take part in equality.
        assert_eq!(b, Bounded::first([7, 8, 9], 2));
        assert_ne!(b, Bounded::full([7, 8, 0]));
        // Too many: the first N are kept, the count is recorded for the configuration check.
        let over = Bounded::<u8, 2>::from_slice(&[1, 2, 3], 0);
        assert_eq!((&*over, over.given()), (&[1, 2][..], 3));
    }
}
