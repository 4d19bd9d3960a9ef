//! Fixed-capacity names for variables and terms (no heap, `const`-constructible).

use core::fmt;

/// The longest name, in bytes, that a [`Name`] holds.
pub const NAME_CAPACITY: usize = 32;

/// A short UTF-8 name (at most [`NAME_CAPACITY`] bytes) stored inline.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct Name {
    bytes: [u8; NAME_CAPACITY],
    len: u8,
}

impl Name {
    /// The empty name.
    pub const EMPTY: Self = Self {
        bytes: [0; NAME_CAPACITY],
        len: 0,
    };

    /// A name from `s`; `None` if it is longer than [`NAME_CAPACITY`] bytes.
    pub const fn try_new(s: &str) -> Option<Self> {
        let src = s.as_bytes();
        if src.len() > NAME_CAPACITY {
            return None;
        }
        let mut bytes = [0u8; NAME_CAPACITY];
        let mut i = 0;
        while i < src.len() {
            bytes[i] = src[i];
            i += 1;
        }
        Some(Self {
            bytes,
            len: src.len() as u8,
        })
    }

    /// A name from `s`.
    ///
    /// # Panics
    /// If `s` is longer than [`NAME_CAPACITY`] bytes; in a `const` this is a compile error.
    pub const fn new(s: &str) -> Self {
        match Self::try_new(s) {
            Some(n) => n,
            None => panic!("name longer than NAME_CAPACITY (32 bytes)"),
        }
    }

    /// Whether the name is empty.
    pub const fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The name as a string slice.
    pub const fn as_str(&self) -> &str {
        let len = self.len as usize;
        let (used, _) = self.bytes.split_at(if len < NAME_CAPACITY {
            len
        } else {
            NAME_CAPACITY
        });
        match core::str::from_utf8(used) {
            Ok(s) => s,
            Err(_) => "",
        }
    }
}

impl AsRef<str> for Name {
    fn as_ref(&self) -> &str {
        self.as_str()
    }
}

impl Default for Name {
    fn default() -> Self {
        Self::EMPTY
    }
}

impl fmt::Debug for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self.as_str(), f)
    }
}

impl fmt::Display for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

#[cfg(feature = "defmt")]
impl defmt::Format for Name {
    fn format(&self, f: defmt::Formatter<'_>) {
        defmt::write!(f, "{=str}", self.as_str());
    }
}

/// A name is written as a string.
#[cfg(feature = "serde")]
impl serde::Serialize for Name {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.as_str())
    }
}

/// A name is read from a string of at most [`NAME_CAPACITY`] bytes; a longer one is an
/// `invalid_length` error (no heap: the string is copied into the name).
#[cfg(feature = "serde")]
impl<'de> serde::Deserialize<'de> for Name {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct NameVisitor;
        impl serde::de::Visitor<'_> for NameVisitor {
            type Value = Name;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, "a string of at most {NAME_CAPACITY} bytes")
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<Name, E> {
                Name::try_new(s).ok_or_else(|| E::invalid_length(s.len(), &self))
            }
        }
        deserializer.deserialize_str(NameVisitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_capacity() {
        assert_eq!(Name::new("angle_error").as_str(), "angle_error");
        assert_eq!(Name::EMPTY.as_str(), "");
        assert!(Name::try_new(&"x".repeat(NAME_CAPACITY)).is_some());
        assert!(Name::try_new(&"x".repeat(NAME_CAPACITY + 1)).is_none());
        assert_eq!(Name::new("ä").as_str(), "ä");
    }

    #[cfg(feature = "serde")]
    #[test]
    fn serde_as_a_string_of_at_most_the_capacity() {
        extern crate std;
        use std::string::ToString;
        let name = Name::new("angle_error");
        let json = serde_json::to_string(&name).unwrap();
        assert_eq!(json, r#""angle_error""#);
        assert_eq!(serde_json::from_str::<Name>(&json).unwrap(), name);
        let long = std::format!("\"{}\"", "x".repeat(NAME_CAPACITY + 1));
        let err = serde_json::from_str::<Name>(&long).unwrap_err();
        assert!(err.to_string().contains("at most 32 bytes"), "{err}");
    }
}
