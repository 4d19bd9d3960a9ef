//! A larger piecewise-linear controller for the footprint of the math backend: a line follower
//! with three inputs (line offset with 5 terms, heading with 3, speed with 2), two outputs (left
//! and right duty with 3 terms each), 30 rules and the exact centroid, in `f32`.
//!
//! Every shape is piecewise linear, so the engine needs no math backend whichever `M` it is
//! given: `footprint_pwl` builds it with the default backend (`libm`), or with
//! [`NoMath`](fuzzydrive::fuzzy_core::NoMath) under the feature `nomath`;
//! `scripts/firmware_cost.sh` shows both flashes (equal) and `scripts/firmware.sh` checks that
//! the default build links no `libm` symbol.

use fuzzydrive::fuzzy_core::{
    Defuzz, Literal, Mamdani, Math, Mf, Ops, Options, Rule, Term, Variable,
};

/// The line follower's engine type with math backend `M`.
pub type LineFollower<M> = Mamdani<f32, 3, 2, 5, 30, Ops, M>;

/// Offset and heading: negative large … positive large.
const FIVE: [Term<f32>; 5] = [
    Term::new("NL", Mf::left_shoulder(-1.0, -0.5)),
    Term::new("NS", Mf::triangle(-1.0, -0.5, 0.0)),
    Term::new("Z", Mf::triangle(-0.5, 0.0, 0.5)),
    Term::new("PS", Mf::triangle(0.0, 0.5, 1.0)),
    Term::new("PL", Mf::right_shoulder(0.5, 1.0)),
];

/// A duty: back, stop, forward.
const DUTY: [Term<f32>; 3] = [
    Term::new("B", Mf::triangle(-1.0, -1.0, 0.0)),
    Term::new("S", Mf::triangle(-1.0, 0.0, 1.0)),
    Term::new("F", Mf::triangle(0.0, 1.0, 1.0)),
];

/// Every combination of offset `o`, heading `h` and speed `s`: steer against the offset and the
/// heading, harder when slow.
const fn rules() -> [Rule<f32, 3, 2>; 30] {
    let mut rules = [Rule::new([Literal::Any; 3], [Literal::Any; 2]); 30];
    let mut i = 0;
    while i < 30 {
        let (o, h, s) = (i / 6, (i / 2) % 3, i % 2);
        let turn = o + h; // 0 ..= 6: hard left … hard right
        let left = if turn > 3 + s {
            2
        } else if turn + s < 3 {
            0
        } else {
            1
        };
        let right = 2 - left;
        rules[i] = Rule::new(
            [
                Literal::Is(o as u8),
                Literal::Is(h as u8),
                Literal::Is(s as u8),
            ],
            [Literal::Is(left as u8), Literal::Is(right as u8)],
        );
        i += 1;
    }
    rules
}

/// The line follower with math backend `M` (checked when the crate compiles).
pub const fn line_follower<M: Math<f32>>() -> LineFollower<M> {
    LineFollower::<M>::new(
        [
            Variable::new("offset", -1.0, 1.0, FIVE),
            Variable::with_terms("heading", -1.0, 1.0, &[FIVE[0], FIVE[2], FIVE[4]]),
            Variable::with_terms(
                "speed",
                0.0,
                1.0,
                &[
                    Term::new("slow", Mf::left_shoulder(0.0, 1.0)),
                    Term::new("fast", Mf::right_shoulder(0.0, 1.0)),
                ],
            ),
        ],
        [
            Variable::with_terms("left", -1.0, 1.0, &DUTY),
            Variable::with_terms("right", -1.0, 1.0, &DUTY),
        ],
        rules(),
        Ops::MIN_MAX,
        Options::new(Defuzz::ExactCentroid),
    )
}
