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

/// A number: a decimal, or a constant expression as MATLAB's own example files write them
/// (`pi`, `-pi/4`, `2*pi`, `1/3`: an optional sign, then numbers and `pi` joined by `*` and
/// `/`, evaluated left to right in `f64`). A decimal is read exactly as [`FisReal`] reads it.
pub(super) fn number<T: FisReal>(s: &str, line: usize) -> Res<T> {
    T::parse_decimal(s)
        .or_else(|| expression(s).map(T::from_f64))
        .ok_or(FisError {
            line,
            kind: FisErrorKind::BadNumber,
        })
}

/// The value of a constant expression (see [`number`]); `None` if `s` is not one or its
/// value is not finite.
fn expression(s: &str) -> Option<f64> {
    let (negative, body) = match s.as_bytes().first() {
        Some(b'-') => (true, s.get(1..)?),
        Some(b'+') => (false, s.get(1..)?),
        _ => (false, s),
    };
    let factor = |f: &str| -> Option<f64> {
        if is(f, "pi") {
            Some(core::f64::consts::PI)
        } else {
            // A factor is an unsigned decimal (`2*-pi` is no expression MATLAB's files use;
            // `inf` and `nan` are no constants).
            let first = f.bytes().next()?;
            (first.is_ascii_digit() || first == b'.')
                .then(|| f.parse::<f64>().ok())
                .flatten()
        }
    };
    let mut value = 1.0;
    let mut op = b'*';
    let mut rest = body;
    loop {
        let at = rest.find(['*', '/']).unwrap_or(rest.len());
        let x = factor(rest.get(..at)?)?;
        value = if op == b'*' { value * x } else { value / x };
        let Some(&next) = rest.as_bytes().get(at) else {
            break;
        };
        op = next;
        rest = rest.get(at + 1..)?;
    }
    let value = if negative { -value } else { value };
    value.is_finite().then_some(value)
}

/// A whole number written as MATLAB's reader takes one: `3`, `-2` (any `i64`), or a decimal
/// with a zero fraction such as `3.000` or `2e1` (fuzzylite writes rule indices so) within
/// ±2⁵³. `None` otherwise.
/// 2⁵³: beyond it every `f64` is whole, so a decimal's fraction cannot be seen.
pub(super) const WHOLE_LIMIT: f64 = 9_007_199_254_740_992.0;

pub(super) fn whole(s: &str) -> Option<i64> {
    if let Ok(k) = s.parse::<i64>() {
        return Some(k);
    }
    let x = s.parse::<f64>().ok()?;
    if !(-WHOLE_LIMIT..=WHOLE_LIMIT).contains(&x) {
        return None;
    }
    #[expect(clippy::cast_possible_truncation, reason = "in range: checked above")]
    let k = x as i64;
    #[expect(clippy::cast_precision_loss, reason = "|k| <= 2^53 is exact in f64")]
    #[expect(clippy::float_cmp, reason = "whether x is exactly whole")]
    let exact = k as f64 == x;
    exact.then_some(k)
}

/// The first numbers of a parameter list (as many as a term can have; the rest are checked to
/// be numbers) and how many there are.
pub(super) fn params<T: FisReal>(
    inside: &str,
    line: usize,
) -> Res<([T; MfKind::PARAM_ROOM], usize)> {
    let mut p = [T::ZERO; MfKind::PARAM_ROOM];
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

/// A count: a whole number ≥ 0 (see [`whole`]).
pub(super) fn integer(s: &str, line: usize) -> Res<usize> {
    whole(strip_comment(s).trim())
        .and_then(|k| usize::try_from(k).ok())
        .ok_or(FisError {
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
