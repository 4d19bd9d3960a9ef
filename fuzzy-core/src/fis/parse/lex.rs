//! The words of a `.fis` line: comments, quoted names, `[ … ]` brackets, numbers and
//! integers, and the parts of an `MFk` value.

use super::{Res, fail};
use crate::fis::{FisError, FisErrorKind, FisReal};
use crate::mf::MfKind;
use crate::name::{NAME_CAPACITY, Name};

/// `a` equals `b` ignoring ASCII case.
pub(super) fn is(a: &str, b: &str) -> bool {
    a.eq_ignore_ascii_case(b)
}

/// `s` up to a `%` or `#` comment.
pub(super) fn strip_comment(s: &str) -> &str {
    s.split(['%', '#']).next().unwrap_or("")
}

/// Nothing but blanks or a comment may follow a value.
pub(super) fn end(rest: &str, line: usize) -> Res<()> {
    let rest = rest.trim_start();
    if rest.is_empty() || rest.starts_with('%') || rest.starts_with('#') {
        Ok(())
    } else {
        fail(
            line,
            FisErrorKind::Syntax("the end of the line after the value"),
        )
    }
}

/// A quoted name at the start of `s` (`'…'` with `''` for a quote, or `"…"`), and the rest.
fn quoted(s: &str, line: usize) -> Res<(Name, &str)> {
    let s = s.trim_start();
    let bytes = s.as_bytes();
    let Some(&q) = bytes.first().filter(|&&b| b == b'\'' || b == b'"') else {
        return fail(line, FisErrorKind::Syntax("a quoted name"));
    };
    let mut buf = [0u8; NAME_CAPACITY];
    let mut len = 0;
    let mut i = 1;
    loop {
        let Some(&b) = bytes.get(i) else {
            return fail(line, FisErrorKind::Syntax("a closing quote"));
        };
        i += 1;
        if b == q {
            if q == b'\'' && bytes.get(i) == Some(&b'\'') {
                i += 1;
            } else {
                break;
            }
        }
        if b.is_ascii_control() {
            return fail(
                line,
                FisErrorKind::Syntax("a name without control characters"),
            );
        }
        let Some(slot) = buf.get_mut(len) else {
            return fail(line, FisErrorKind::NameTooLong);
        };
        *slot = b;
        len += 1;
    }
    // Only ASCII quote bytes were removed, so the bytes are still UTF-8.
    let name = buf
        .get(..len)
        .and_then(|b| core::str::from_utf8(b).ok())
        .and_then(Name::try_new)
        .ok_or(FisError {
            line,
            kind: FisErrorKind::NameTooLong,
        })?;
    let rest = s.get(i..).unwrap_or("");
    Ok((name, rest))
}

/// A quoted name and nothing after it.
pub(super) fn quoted_only(s: &str, line: usize) -> Res<Name> {
    let (name, rest) = quoted(s, line)?;
    end(rest, line)?;
    Ok(name)
}

/// `[ … ]` at the start of `s`: the text inside and the rest.
pub(super) fn bracket(s: &str, line: usize) -> Res<(&str, &str)> {
    let Some(inner) = s.trim_start().strip_prefix('[') else {
        return fail(line, FisErrorKind::Syntax("'[' before the parameters"));
    };
    let Some((inside, rest)) = inner.split_once(']') else {
        return fail(line, FisErrorKind::Syntax("']' after the parameters"));
    };
    Ok((inside, rest))
}

/// The numbers of a parameter list, separated by blanks and/or commas.
pub(super) fn tokens(inside: &str) -> impl Iterator<Item = &str> + Clone {
    inside
        .split(|c: char| c.is_whitespace() || c == ',')
        .filter(|t| !t.is_empty())
}

pub(super) fn number<T: FisReal>(s: &str, line: usize) -> Res<T> {
    T::parse_decimal(s).ok_or(FisError {
        line,
        kind: FisErrorKind::BadNumber,
    })
}

/// The first four numbers of a parameter list (the rest are checked to be numbers) and how
/// many there are.
pub(super) fn params<T: FisReal>(
    inside: &str,
    line: usize,
) -> Res<([T; MfKind::MAX_ARITY], usize)> {
    let mut p = [T::ZERO; MfKind::MAX_ARITY];
    let mut n = 0usize;
    for tok in tokens(inside) {
        let x = number::<T>(tok, line)?;
        if let Some(slot) = p.get_mut(n) {
            *slot = x;
        }
        n = n.saturating_add(1);
    }
    Ok((p, n))
}

pub(super) fn integer(s: &str, line: usize) -> Res<usize> {
    strip_comment(s)
        .trim()
        .parse::<usize>()
        .map_err(|_| FisError {
            line,
            kind: FisErrorKind::BadInteger,
        })
}

/// The parts of an `MFk` value: name, type and the text inside the brackets.
pub(super) fn mf_parts(value: &str, line: usize) -> Res<(Name, Name, &str)> {
    let (name, rest) = quoted(value, line)?;
    let Some(rest) = rest.trim_start().strip_prefix(':') else {
        return fail(
            line,
            FisErrorKind::Syntax("':' after the membership function's name"),
        );
    };
    let (ty, rest) = quoted(rest, line)?;
    let rest = rest.trim_start();
    let rest = rest.strip_prefix(',').unwrap_or(rest);
    let (inside, rest) = bracket(rest, line)?;
    end(rest, line)?;
    Ok((name, ty, inside))
}
