//! Ready-made controllers: the paper's, the one of `conformance/exact/seed.fis`, and
//! [`AGILE`], the go-to-goal controller this library recommends.
//!
//! # The paper's controller
//!
//! Inputs: angle error (rad, wrapped to (−π, π]) with terms N/Z/P, distance to the goal (m)
//! with Z/M/F. Outputs: right and left wheel angular speed (rad/s) with S/M/F. Rules: exactly
//! the 9 + 9 of the paper's Tables II and III (rows = angle error N, Z, P; columns = distance
//! F, M, Z, as printed):
//!
//! | right wheel | F | M | Z |     | left wheel | F | M | Z |
//! |---|---|---|---|---|---|---|---|---|
//! | **N** | M | M | S | | **N** | F | F | M |
//! | **Z** | F | M | S | | **Z** | F | M | S |
//! | **P** | F | F | F | | **P** | M | M | S |
//!
//! The paper gives no numbers for the sets; ours, and why:
//!
//! * **Angle error** on [−π, π]: N = `trimf(−π, −π, 0)`, Z = `trimf(−0.2, 0, 0.2)`,
//!   P = `trimf(0, π, π)`. Triangles, as the paper says. N and P span the whole half-range so
//!   that some rule fires for every heading (a robot facing away from the goal still turns);
//!   Z is narrow so that a heading error of a few hundredths of a radian already steers.
//!   *Why 0.2:* in closed loop (`sim`, 1000 seeds of the noisy case B) a wide Z
//!   dilutes the steering of the N/P rules near the goal, where the Z-angle rules ask for
//!   equal wheels: a robot arriving with a small lateral offset cannot turn fast enough, the
//!   goal drifts abeam, and there the tightest turn the tables allow (a pivot about one
//!   wheel, radius = half the track) circles it for good. Measured success rates (case B,
//!   300 or 1000 seeds): Z half-width 0.8 → 94.2 %, 0.6 → 94 %, 0.4 → 99.7 %, 0.3 and
//!   0.2 → 100 %; at three times the default noise 0.8 → 53 %, 0.2 → 99.6 %. Case A's path
//!   gets straighter too. The rules are untouched.
//! * **Distance** on [0, 30] m: Z = `trimf(0, 0, 1)`, M = `trimf(0, 2, 8)`, F an open right
//!   shoulder from 2 m to 8 m (1 beyond, so the goal may be any distance away; a triangle would
//!   fall to 0 and nothing would fire far from the goal). At the goal only Z is 1.
//! * **Wheel speeds** on [−2.5, 10] rad/s: S = `trimf(−2.5, 0, 2.5)`, M = `trimf(2.5, 5, 7.5)`,
//!   F = `trimf(6, 10, 10)`. S is symmetric about 0, so when only S fires the centroid is
//!   exactly 0: **the commanded wheel speeds go to zero at the goal** (the paper's Fig. 17).
//!   The range reaches below 0 only to hold that half of S; the outputs are never negative
//!   (every set other than S lies right of 0). F alone gives 8.67 rad/s, below a 10 rad/s
//!   wheel limit.
//! * Operators: min AND, max OR, min implication, max aggregation (MATLAB's defaults, as the
//!   paper used MATLAB), **exact centroid**.
//! * Inputs are **clamped** to their ranges ([`InputPolicy::Clamp`]; MATLAB evaluates them as
//!   they are): an angle error of 4 rad is read as π, so the robot keeps turning towards the
//!   goal instead of stopping; a negative distance is read as 0 (at the goal), ±∞ as the range
//!   ends. Inside the ranges nothing changes, and a distance beyond 30 m has the same
//!   memberships as 30 m (only F, which is 1 from 8 m on), so every closed-loop result is
//!   bit-identical to the unclamped controller's ([`goal_errors`](diffdrive::goal_errors)
//!   wraps the angle error to (−π, π] and gives distances ≥ 0). When no rule fires both
//!   wheels get 0: stop. With clamped inputs that happens only for a NaN input.
//!
//! # AGILE: reaches any goal, at the wheel limit
//!
//! [`AGILE`] has the paper's inputs (angle error, distance) and outputs (right, left wheel
//! speed) with terms and rules of its own; the paper's tables never turn a wheel backwards, so
//! [`PAPER`] circles a goal close abeam (README, "Limits"). AGILE **pivots in place** when
//! the goal is abeam or behind, drives at the **wheel limit** (10 rad/s, 1 m/s for
//! [`ROBOT`](crate::scenario::ROBOT)) when the goal is ahead, and **brakes into the goal**
//! along a profile the motors can follow, without overshoot. Rules and output sets are a hand
//! design; the input sets were tuned in closed loop (README, "Tuning: closed loop"). Rows = angle error NB, NS, Z, PS, PB; columns = distance F, M, N, Z
//! (as the paper prints its tables); cells are wheel speeds in rad/s (the output terms, below):
//!
//! | right wheel | F | M | N | Z |     | left wheel | F | M | N | Z |
//! |---|---|---|---|---|---|---|---|---|---|---|
//! | **NB** | RF | RF | RF | RF | | **NB** | F | F | F | F |
//! | **NS** | S | S | Z | RS | | **NS** | F | F | M | S |
//! | **Z** | F | H | S | Z | | **Z** | F | H | S | Z |
//! | **PS** | F | F | M | S | | **PS** | S | S | Z | RS |
//! | **PB** | F | F | F | F | | **PB** | RF | RF | RF | RF |
//!
//! The left table is the right one upside down (left mirrors right about angle error 0; both
//! checked when this crate compiles, as is their monotonicity: the right wheel speeds up and
//! the left one slows down as the angle error grows, both slow down as the goal comes nearer).
//!
//! * **Angle error** on [−π, π], mirrored about 0: NB = left shoulder from −1.718 to
//!   −0.3347 rad, NS = `trimf(−1.7464, −0.5349, −0.0437)`, Z = `trimf(−0.4761, 0, 0.4761)`,
//!   PS = `trimf(0.0437, 0.5349, 1.7464)`, PB = right shoulder from 0.3347 to 1.718 rad.
//!   Beyond 1.7464 rad (100°) only PB fires: a pivot at the wheel limit, 4 rad/s for our
//!   robot.
//! * **Distance** on [0, 30] m: Z = `trimf(0, 0, 0.0543)`, N = `trimf(0, 0.1947, 0.6064)`,
//!   M = `trimf(0.0678, 0.214, 0.9637)`, F = right shoulder from 0.0408 to 2.3338 m. On
//!   course the speed is 10 rad/s from 2.3 m on and falls to 0 at the goal; the robot stops
//!   inside the navigator's 0.05 m latch.
//! * The input sets were tuned from a hand design with strong partitions (angle peaks −1.2,
//!   −0.5, 0, 0.5, 1.2 rad; distance 0, 0.12, 0.35, 0.7 m), rules, output sets, mirror
//!   symmetry and monotone directions kept: as fast, 24% smoother and at 3 × noise 12%
//!   cheaper on the README's evaluation battery.
//! * **Wheel speeds** on [−12.5, 12.5] rad/s: seven triangles of half-width 2.5, symmetric
//!   about their peaks, so that every set has the same area: RF (reverse fast) −10,
//!   RS (reverse slow) −2.5, Z 0, S 2.5, M 5, H (high) 7.5, F 10. A set alone defuzzifies to
//!   its peak: F alone is exactly the wheel limit, Z alone exactly 0 (stop at the goal).
//! * Operators: **product** AND and implication, **sum** aggregation, exact centroid. With
//!   equal-area output sets the centroid is Σ wᵣ cᵣ / Σ wᵣ: the average of the tables'
//!   speeds weighted by the rules' strengths. So the tables read as a map of the command:
//!   the mirrored tables give a mirrored controller, and the tuner kept the surface
//!   monotone in the tables' directions.
//! * Inputs are clamped ([`InputPolicy::Clamp`]), as [`PAPER`]'s; no rule fires only for a
//!   NaN input, and then both wheels get 0.

use diffdrive::{Float, Geometry, GoalErrors, Pose, TrackingErrors, Twist, WheelSpeeds};
use fuzzy_core::{
    Defuzz, Engine, InputPolicy, Literal, Mamdani, Max, Mf, NoFire, NoMath, Ops, Options, Product,
    Real, Rule, Sum, Term, Variable, grid,
};

use crate::navigator::Controller;

/// Term indices of the paper's angle-error input.
pub mod angle {
    /// Negative.
    pub const N: u8 = 0;
    /// Zero.
    pub const Z: u8 = 1;
    /// Positive.
    pub const P: u8 = 2;
}
/// Term indices of the paper's distance input.
pub mod distance {
    /// Zero.
    pub const Z: u8 = 0;
    /// Middle.
    pub const M: u8 = 1;
    /// Far.
    pub const F: u8 = 2;
}
/// Term indices of the paper's wheel-speed outputs.
pub mod speed {
    /// Slow.
    pub const S: u8 = 0;
    /// Medium.
    pub const M: u8 = 1;
    /// Fast.
    pub const F: u8 = 2;
}

/// The shape of the paper's controller: 2 inputs, 2 outputs, 3 terms each, 9 rules; min/max
/// operators; no math backend ([`NoMath`]): its shapes are piecewise linear, so no `exp` or
/// `pow` can be linked into a program that uses it.
pub type PaperController<T> = Mamdani<T, 2, 2, 3, 9, Ops, NoMath>;

/// Input 0 of [`PaperController`]: angle error (rad).
pub const ANGLE_ERROR: usize = 0;
/// Input 1 of [`PaperController`]: distance to the goal (m).
pub const DISTANCE: usize = 1;
/// Output 0 of [`PaperController`]: right wheel angular speed (rad/s).
pub const RIGHT: usize = 0;
/// Output 1 of [`PaperController`]: left wheel angular speed (rad/s).
pub const LEFT: usize = 1;

/// Tables II (right wheel) and III (left wheel): rows N, Z, P; columns F, M, Z.
pub const TABLES: [[[u8; 3]; 3]; 2] = {
    use speed::{F, M, S};
    [
        [[M, M, S], [F, M, S], [F, F, F]],
        [[F, F, M], [F, M, S], [M, M, S]],
    ]
};

// Tables II and III are monotone: checked when this crate compiles. Rows are angle error N→P,
// columns distance F→Z as printed.
const _: () = {
    use fuzzy_core::monotone::{Axis, Direction, grid_direction};
    assert!(matches!(
        grid_direction(&TABLES[RIGHT], Axis::Rows),
        Direction::NonDecreasing
    ));
    assert!(matches!(
        grid_direction(&TABLES[LEFT], Axis::Rows),
        Direction::NonIncreasing
    ));
    assert!(matches!(
        grid_direction(&TABLES[RIGHT], Axis::Columns),
        Direction::NonIncreasing
    ));
    assert!(matches!(
        grid_direction(&TABLES[LEFT], Axis::Columns),
        Direction::NonIncreasing
    ));
};

macro_rules! paper_controller {
    ($t:ty, $pi:expr) => {{
        const PI: $t = $pi;
        macro_rules! wheel {
            ($name:literal) => {
                Variable::new(
                    $name,
                    -2.5,
                    10.0,
                    [
                        Term::new("S", Mf::triangle(-2.5, 0.0, 2.5)),
                        Term::new("M", Mf::triangle(2.5, 5.0, 7.5)),
                        Term::new("F", Mf::triangle(6.0, 10.0, 10.0)),
                    ],
                )
            };
        }
        PaperController::<$t>::new(
            [
                Variable::new(
                    "angle_error",
                    -PI,
                    PI,
                    [
                        Term::new("N", Mf::triangle(-PI, -PI, 0.0)),
                        Term::new("Z", Mf::triangle(-0.2, 0.0, 0.2)),
                        Term::new("P", Mf::triangle(0.0, PI, PI)),
                    ],
                ),
                Variable::new(
                    "distance",
                    0.0,
                    30.0,
                    [
                        Term::new("Z", Mf::triangle(0.0, 0.0, 1.0)),
                        Term::new("M", Mf::triangle(0.0, 2.0, 8.0)),
                        Term::new("F", Mf::right_shoulder(2.0, 8.0)),
                    ],
                ),
            ],
            [wheel!("right_speed"), wheel!("left_speed")],
            grid(
                ANGLE_ERROR,
                [angle::N, angle::Z, angle::P],
                DISTANCE,
                [distance::F, distance::M, distance::Z],
                TABLES,
            ),
            Ops::MIN_MAX,
            Options::new(Defuzz::ExactCentroid)
                .with_inputs(InputPolicy::Clamp)
                .with_no_fire_all(NoFire::Value(0.0)),
        )
    }};
}

/// The paper's controller in `f64` (see the [module docs](self) for the sets).
pub const PAPER: PaperController<f64> = paper_controller!(f64, core::f64::consts::PI);

/// The paper's controller in `f32`.
pub const PAPER_F32: PaperController<f32> = paper_controller!(f32, core::f32::consts::PI);

/// The controller of `conformance/exact/seed.fis`: the paper's structure with that file's
/// numbers (π rounded to 3.1416 as in the file), min/max operators, exact centroid, MATLAB's
/// midpoint when no rule fires. Its rule list is the file's, in the file's order.
macro_rules! seed_controller {
    ($t:ty) => {{
        #[expect(clippy::approx_constant, reason = "seed.fis rounds π to 3.1416")]
        const PI_4: $t = 3.1416;
        macro_rules! wheel {
            ($name:literal) => {
                Variable::new(
                    $name,
                    0.0,
                    10.0,
                    [
                        Term::new("S", Mf::triangle(0.0, 0.0, 3.0)),
                        Term::new("M", Mf::triangle(2.0, 5.0, 8.0)),
                        Term::new("F", Mf::triangle(6.0, 10.0, 10.0)),
                    ],
                )
            };
        }
        const fn rule(a: u8, d: u8, r: u8, l: u8) -> Rule<$t, 2, 2> {
            Rule::new(
                [Literal::Is(a - 1), Literal::Is(d - 1)],
                [Literal::Is(r - 1), Literal::Is(l - 1)],
            )
        }
        PaperController::<$t>::new(
            [
                Variable::new(
                    "angle_error",
                    -PI_4,
                    PI_4,
                    [
                        Term::new("N", Mf::triangle(-PI_4, -PI_4, 0.0)),
                        Term::new("Z", Mf::triangle(-1.0, 0.0, 1.0)),
                        Term::new("P", Mf::triangle(0.0, PI_4, PI_4)),
                    ],
                ),
                Variable::new(
                    "distance",
                    0.0,
                    25.0,
                    [
                        Term::new("Z", Mf::triangle(0.0, 0.0, 1.5)),
                        Term::new("M", Mf::triangle(0.5, 3.0, 6.0)),
                        Term::new("F", Mf::trapezoid(3.0, 8.0, 25.0, 25.0)),
                    ],
                ),
            ],
            [wheel!("right_speed"), wheel!("left_speed")],
            // `seed.fis` [Rules], verbatim (1-based indices).
            [
                rule(1, 3, 2, 3),
                rule(1, 2, 2, 3),
                rule(1, 1, 1, 2),
                rule(2, 3, 3, 3),
                rule(2, 2, 2, 2),
                rule(2, 1, 1, 1),
                rule(3, 3, 3, 2),
                rule(3, 2, 3, 2),
                rule(3, 1, 3, 1),
            ],
            Ops::MIN_MAX,
            Options::exact(),
        )
    }};
}

/// The `seed.fis` controller in `f64`.
pub const SEED: PaperController<f64> = seed_controller!(f64);

/// The `seed.fis` controller in `f32`.
pub const SEED_F32: PaperController<f32> = seed_controller!(f32);

/// The paper's rules with a configuration that is **guaranteed monotone**: strong (Ruspini)
/// triangular partitions on both inputs (memberships sum to 1), product AND, product
/// implication, sum aggregation, exact centroid, and output sets of equal area (S, M, F centred
/// on 0, 5 and 10 rad/s).
///
/// With those choices the centroid is Σ wᵣ cᵣ / Σ wᵣ with Σ wᵣ = 1, i.e. the bilinear
/// interpolation of the rule table's centroids between neighbouring terms, which is monotone
/// along every input along which the table is (see the README's "Monotonicity" section).
/// F reaches 10 rad/s, the wheel limit of the simulated robot. Inputs are clamped to their
/// ranges, as [`PAPER`]'s (a clamp is monotone too).
pub type MonotoneController<T> = Mamdani<T, 2, 2, 3, 9, Ops<Product, Max, Product, Sum>>;

/// See [`MonotoneController`].
pub const PAPER_MONOTONE: MonotoneController<f64> = {
    use core::f64::consts::PI;
    macro_rules! wheel {
        ($name:literal) => {
            Variable::new(
                $name,
                -2.5,
                12.5,
                [
                    Term::new("S", Mf::triangle(-2.5, 0.0, 2.5)),
                    Term::new("M", Mf::triangle(2.5, 5.0, 7.5)),
                    Term::new("F", Mf::triangle(7.5, 10.0, 12.5)),
                ],
            )
        };
    }
    MonotoneController::<f64>::new(
        [
            Variable::new(
                "angle_error",
                -PI,
                PI,
                [
                    Term::new("N", Mf::triangle(-PI, -PI, 0.0)),
                    Term::new("Z", Mf::triangle(-PI, 0.0, PI)),
                    Term::new("P", Mf::triangle(0.0, PI, PI)),
                ],
            ),
            Variable::new(
                "distance",
                0.0,
                30.0,
                [
                    Term::new("Z", Mf::triangle(0.0, 0.0, 2.0)),
                    Term::new("M", Mf::triangle(0.0, 2.0, 8.0)),
                    Term::new("F", Mf::right_shoulder(2.0, 8.0)),
                ],
            ),
        ],
        [wheel!("right_speed"), wheel!("left_speed")],
        grid(
            ANGLE_ERROR,
            [angle::N, angle::Z, angle::P],
            DISTANCE,
            [distance::F, distance::M, distance::Z],
            TABLES,
        ),
        Ops {
            and: Product,
            or: Max,
            imp: Product,
            agg: Sum,
        },
        Options::new(Defuzz::ExactCentroid)
            .with_inputs(InputPolicy::Clamp)
            .with_no_fire_all(NoFire::Value(0.0)),
    )
};

/// Term indices and rule tables of [`AGILE`] (see the [module docs](self#agile-reaches-any-goal-at-the-wheel-limit)).
pub mod agile {
    /// Term indices of AGILE's angle-error input.
    pub mod angle {
        /// Negative big: the goal well to the right (beyond −1.7464 rad only this one).
        pub const NB: u8 = 0;
        /// Negative small.
        pub const NS: u8 = 1;
        /// Zero.
        pub const Z: u8 = 2;
        /// Positive small.
        pub const PS: u8 = 3;
        /// Positive big: the goal well to the left.
        pub const PB: u8 = 4;
    }
    /// Term indices of AGILE's distance input.
    pub mod distance {
        /// Zero: at the goal.
        pub const Z: u8 = 0;
        /// Near (0.12 m).
        pub const N: u8 = 1;
        /// Middle (0.35 m).
        pub const M: u8 = 2;
        /// Far (0.7 m and beyond).
        pub const F: u8 = 3;
    }
    /// Term indices of AGILE's wheel-speed outputs (in order of position).
    pub mod speed {
        /// Reverse fast, −10 rad/s.
        pub const RF: u8 = 0;
        /// Reverse slow, −2.5 rad/s.
        pub const RS: u8 = 1;
        /// Zero.
        pub const Z: u8 = 2;
        /// Slow, 2.5 rad/s.
        pub const S: u8 = 3;
        /// Medium, 5 rad/s.
        pub const M: u8 = 4;
        /// High, 7.5 rad/s.
        pub const H: u8 = 5;
        /// Fast, 10 rad/s: the wheel limit.
        pub const F: u8 = 6;
    }

    /// Right and left wheel tables: rows NB, NS, Z, PS, PB; columns F, M, N, Z.
    pub const TABLES: [[[u8; 4]; 5]; 2] = {
        use speed::{F, H, M, RF, RS, S, Z};
        [
            [
                [RF, RF, RF, RF],
                [S, S, Z, RS],
                [F, H, S, Z],
                [F, F, M, S],
                [F, F, F, F],
            ],
            [
                [F, F, F, F],
                [F, F, M, S],
                [F, H, S, Z],
                [S, S, Z, RS],
                [RF, RF, RF, RF],
            ],
        ]
    };

    /// Whether `left` is `right` upside down: the left wheel at angle error α does what the
    /// right one does at −α (the angle terms are mirrored, NB ↔ PB, NS ↔ PS).
    pub const fn mirrored<const R: usize, const C: usize>(
        right: &[[u8; C]; R],
        left: &[[u8; C]; R],
    ) -> bool {
        let mut r = 0;
        while r < R {
            let mut c = 0;
            while c < C {
                if left[r][c] != right[R - 1 - r][c] {
                    return false;
                }
                c += 1;
            }
            r += 1;
        }
        true
    }
}

// AGILE's tables: monotone (right wheel up and left wheel down with the angle error, both
// down as the goal comes nearer) and mirrored. Checked when this crate compiles.
const _: () = {
    use fuzzy_core::monotone::{Axis, Direction, grid_direction};
    let t = &agile::TABLES;
    assert!(matches!(
        grid_direction(&t[RIGHT], Axis::Rows),
        Direction::NonDecreasing
    ));
    assert!(matches!(
        grid_direction(&t[LEFT], Axis::Rows),
        Direction::NonIncreasing
    ));
    assert!(matches!(
        grid_direction(&t[RIGHT], Axis::Columns),
        Direction::NonIncreasing
    ));
    assert!(matches!(
        grid_direction(&t[LEFT], Axis::Columns),
        Direction::NonIncreasing
    ));
    assert!(
        agile::mirrored(&t[RIGHT], &t[LEFT]),
        "AGILE: the left table must mirror the right one"
    );
};

/// The shape of [`AGILE`]: 2 inputs, 2 outputs, up to 7 terms (5 angle, 4 distance, 7 speed),
/// 20 rules; product AND and implication, sum aggregation; no math backend.
pub type AgileController<T> = Mamdani<T, 2, 2, 7, 20, Ops<Product, Max, Product, Sum>, NoMath>;

macro_rules! agile_controller {
    ($t:ty, $pi:expr) => {{
        const PI: $t = $pi;
        macro_rules! wheel {
            ($name:literal) => {
                Variable::new(
                    $name,
                    -12.5,
                    12.5,
                    [
                        Term::new("RF", Mf::triangle(-12.5, -10.0, -7.5)),
                        Term::new("RS", Mf::triangle(-5.0, -2.5, 0.0)),
                        Term::new("Z", Mf::triangle(-2.5, 0.0, 2.5)),
                        Term::new("S", Mf::triangle(0.0, 2.5, 5.0)),
                        Term::new("M", Mf::triangle(2.5, 5.0, 7.5)),
                        Term::new("H", Mf::triangle(5.0, 7.5, 10.0)),
                        Term::new("F", Mf::triangle(7.5, 10.0, 12.5)),
                    ],
                )
            };
        }
        use agile::{angle, distance};
        AgileController::<$t>::new(
            [
                Variable::with_terms(
                    "angle_error",
                    -PI,
                    PI,
                    &[
                        Term::new("NB", Mf::left_shoulder(-1.718, -0.3347)),
                        Term::new("NS", Mf::triangle(-1.7464, -0.5349, -0.0437)),
                        Term::new("Z", Mf::triangle(-0.4761, 0.0, 0.4761)),
                        Term::new("PS", Mf::triangle(0.0437, 0.5349, 1.7464)),
                        Term::new("PB", Mf::right_shoulder(0.3347, 1.718)),
                    ],
                ),
                Variable::with_terms(
                    "distance",
                    0.0,
                    30.0,
                    &[
                        Term::new("Z", Mf::triangle(0.0, 0.0, 0.0543)),
                        Term::new("N", Mf::triangle(0.0, 0.1947, 0.6064)),
                        Term::new("M", Mf::triangle(0.0678, 0.214, 0.9637)),
                        Term::new("F", Mf::right_shoulder(0.0408, 2.3338)),
                    ],
                ),
            ],
            [wheel!("right_speed"), wheel!("left_speed")],
            grid(
                ANGLE_ERROR,
                [angle::NB, angle::NS, angle::Z, angle::PS, angle::PB],
                DISTANCE,
                [distance::F, distance::M, distance::N, distance::Z],
                agile::TABLES,
            ),
            Ops {
                and: Product,
                or: Max,
                imp: Product,
                agg: Sum,
            },
            Options::new(Defuzz::ExactCentroid)
                .with_inputs(InputPolicy::Clamp)
                .with_no_fire_all(NoFire::Value(0.0)),
        )
    }};
}

/// AGILE in `f64`: pivots when the goal is abeam or behind, drives at the wheel limit, brakes
/// into the goal (see the [module docs](self#agile-reaches-any-goal-at-the-wheel-limit)).
///
/// ```
/// use fuzzydrive::controllers::{AGILE, Fuzzy};
/// use fuzzydrive::diffdrive::Pose;
/// use fuzzydrive::navigator::NavigatorConfig;
/// use fuzzydrive::scenario::{ROBOT, Scenario};
/// use fuzzydrive::sim::Simulation;
/// // A goal one metre to the left, which the paper's controller circles for good.
/// let mut scenario = Scenario::paper_case_a();
/// (scenario.goal_x_m, scenario.goal_y_m) = (0.0, 1.0);
/// let summary = Simulation::try_new(ROBOT, scenario, NavigatorConfig::default(), Fuzzy::new(&AGILE))
///     .unwrap()
///     .run(|_record| {});
/// assert!(summary.reached && summary.time_to_goal_s.unwrap() < 2.5);
/// ```
pub const AGILE: AgileController<f64> = agile_controller!(f64, core::f64::consts::PI);

/// [`AGILE`] in `f32`.
pub const AGILE_F32: AgileController<f32> = agile_controller!(f32, core::f32::consts::PI);

/// The fuzzy tracker's rule table: rows are the lateral error e_y (NB, NS, Z, PS, PB: the
/// reference far right … far left), columns the heading error e_θ (the same terms), cells
/// the turn correction u (9 terms, N4 … Z … P4, in order): the cell of row r and column c is
/// term r + c, the sum of the two errors' steps, so that u rises with each (checked monotone
/// when this crate compiles).
///
/// | e_y \ e_θ | NB | NS | Z | PS | PB |
/// |---|---|---|---|---|---|
/// | **NB** | N4 | N3 | N2 | N1 | Z |
/// | **NS** | N3 | N2 | N1 | Z | P1 |
/// | **Z** | N2 | N1 | Z | P1 | P2 |
/// | **PS** | N1 | Z | P1 | P2 | P3 |
/// | **PB** | Z | P1 | P2 | P3 | P4 |
pub const TRACKER_TABLE: [[u8; 5]; 5] = {
    let mut t = [[0u8; 5]; 5];
    let mut r = 0;
    while r < 5 {
        let mut c = 0;
        while c < 5 {
            t[r][c] = (r + c) as u8;
            c += 1;
        }
        r += 1;
    }
    t
};

const _: () = {
    use fuzzy_core::monotone::{Axis, Direction, grid_direction};
    assert!(matches!(
        grid_direction(&TRACKER_TABLE, Axis::Rows),
        Direction::NonDecreasing
    ));
    assert!(matches!(
        grid_direction(&TRACKER_TABLE, Axis::Columns),
        Direction::NonDecreasing
    ));
};

/// The shape of [`TRACKER`]: 2 inputs (e_y and e_θ, 5 terms each), 1 output (the turn
/// correction u, 9 terms), 25 rules; product AND and implication, sum aggregation, exact
/// centroid; no math backend.
pub type TrackerEngine<T> = Mamdani<T, 2, 1, 9, 25, Ops<Product, Max, Product, Sum>, NoMath>;

macro_rules! tracker_engine {
    ($t:ty) => {{
        // The sets are strong partitions mirrored about 0 (each foot on its neighbour's
        // peak), so only the positive peaks are numbers: tuned in closed loop from the hand
        // design of docs/figures/tuning/tracker_start.fis (peaks 0.15, 0.3 m; 0.1, 0.2 rad;
        // u in steps of 0.8 /m) by tune_track (DE, 1000 evaluations, seed 1), rounded to 4
        // decimals.
        macro_rules! five {
            ($name:literal, $range:expr, $near:expr, $far:expr) => {
                Variable::new(
                    $name,
                    -$range,
                    $range,
                    [
                        Term::new("NB", Mf::left_shoulder(-$far, -$near)),
                        Term::new("NS", Mf::triangle(-$far, -$near, 0.0)),
                        Term::new("Z", Mf::triangle(-$near, 0.0, $near)),
                        Term::new("PS", Mf::triangle(0.0, $near, $far)),
                        Term::new("PB", Mf::right_shoulder($near, $far)),
                    ],
                )
            };
        }
        // u's peaks from N4 to P4, between the range ends ±4 /m.
        const C: [$t; 11] = [
            -4.0, -3.9939, -3.9649, -2.9162, -2.9162, 0.0, 2.9162, 2.9162, 3.9649, 3.9939, 4.0,
        ];
        macro_rules! step {
            ($name:literal, $k:expr) => {
                Term::new($name, Mf::triangle(C[$k], C[$k + 1], C[$k + 2]))
            };
        }
        TrackerEngine::<$t>::new(
            [
                five!("e_y", 2.0, 0.2483, 0.2483),
                five!("e_theta", 3.2, 0.2003, 1.7681),
            ],
            [Variable::new(
                "u",
                C[0],
                C[10],
                [
                    step!("N4", 0),
                    step!("N3", 1),
                    step!("N2", 2),
                    step!("N1", 3),
                    step!("Z", 4),
                    step!("P1", 5),
                    step!("P2", 6),
                    step!("P3", 7),
                    step!("P4", 8),
                ],
            )],
            grid(0, [0, 1, 2, 3, 4], 1, [0, 1, 2, 3, 4], [TRACKER_TABLE]),
            Ops {
                and: Product,
                or: Max,
                imp: Product,
                agg: Sum,
            },
            Options::new(Defuzz::ExactCentroid)
                .with_inputs(InputPolicy::Clamp)
                .with_no_fire_all(NoFire::Value(0.0)),
        )
    }};
}

/// The fuzzy tracker's engine in `f64`: its sets tuned in closed loop on the tracking cost
/// (`fuzzydrive_tune::track::Track::TUNING`; see [`Tracker`] and the README's "Trajectory
/// tracking"). With the rule table [`TRACKER_TABLE`] it gives a surface soft near the
/// reference and stiffer away from it:
///
/// | e_y (e_θ = 0) | 0.01 m | 0.1 m | 0.2 m | 0.24 m | ≥ 0.25 m |
/// |---|---|---|---|---|---|
/// | u, 1/m | 0.040 | 0.49 | 1.31 | 1.82 | 3.27 |
///
/// | e_θ (e_y = 0) | 0.01 rad | 0.1 rad | 0.2 rad | 0.5 rad | 1 rad | ≥ 1.77 rad |
/// |---|---|---|---|---|---|---|
/// | u, 1/m | 0.050 | 0.65 | 1.94 | 2.05 | 2.30 | 3.27 |
///
/// (Over the first 0.01 m and 0.01 rad, u rises 4.0 e_y and 5.0 e_θ, where the tuned
/// Kanayama law has K_y = 5.49, K_θ = 3.42.) The tuner merged e_y's NS and NB peaks at
/// 0.2483 m, so the surface steps there, from 1.94 to 3.27 /m (at that very point both sets
/// are 1: 2.29): a robot that far off the reference turns towards it as hard as the table
/// allows. Every output set lies inside ±4 /m, so |u| < 4.
///
/// ```
/// use fuzzy_core::Engine;
/// use fuzzydrive::controllers::TRACKER;
/// let u = |e_y: f64, e_theta: f64| TRACKER.eval(&[e_y, e_theta])[0];
/// assert!((u(0.1, 0.0) - 0.49).abs() < 0.01 && (u(0.0, 0.2) - 1.94).abs() < 0.01);
/// assert!(u(0.24, 0.0) < 1.9 && u(0.25, 0.0) > 3.2);
/// assert_eq!(u(-0.1, -0.2), -u(0.1, 0.2)); // mirrored
/// ```
pub const TRACKER: TrackerEngine<f64> = tracker_engine!(f64);

/// [`TRACKER`] in `f32`.
pub const TRACKER_F32: TrackerEngine<f32> = tracker_engine!(f32);

/// A fuzzy trajectory tracker: an engine with inputs (e_y, e_θ) and output u, 1/m (as
/// [`TRACKER`]), correcting the reference's feed-forward twist (v_r, ω_r) as Kanayama's law
/// does, with the fuzzy surface u in place of K_y e_y + K_θ sin e_θ:
///
/// v = v_r cos e_θ + k_x e_x,  ω = ω_r + v_r u(e_y, e_θ).
///
/// [`TRACKER`]'s surface is soft near the reference, stiffer away from it and bounded
/// (|u| < 4 /m), so that a large offset asks for a turn the wheels can give (the classical
/// laws with their published gains ask for far more, and the saturated command can lose the
/// reference).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tracker<E, T> {
    /// The engine.
    pub engine: E,
    geometry: Geometry<T>,
    k_x: T,
}

impl<E, T: Float> Tracker<E, T> {
    /// `engine` for a robot of `geometry`, with k_x = 1 /s.
    pub fn new(engine: E, geometry: Geometry<T>) -> Self {
        Self {
            engine,
            geometry,
            k_x: T::ONE,
        }
    }
}

impl<T, E> Controller<T, TrackingErrors<T>> for Tracker<E, T>
where
    T: Float,
    E: Engine<2, 1>,
    E::Num: EngineNum<T>,
{
    #[inline]
    fn command(&mut self, e: &TrackingErrors<T>, _: &Pose<T>) -> WheelSpeeds<T> {
        let x = [
            EngineNum::from_plant(e.e_y_m),
            EngineNum::from_plant(e.e_theta_rad),
        ];
        let [u] = self.engine.eval(&x);
        let r = e.reference.twist;
        let twist = Twist::new(
            r.v_mps * e.e_theta_rad.cos() + self.k_x * e.e_x_m,
            r.omega_radps + r.v_mps * u.to_plant(),
        );
        self.geometry.wheel_speeds(twist)
    }
}

/// A fuzzy engine as a go-to-goal [`Controller`]: `[angle_error_rad, distance_m]` in
/// ([`ANGLE_ERROR`], [`DISTANCE`]), `[right, left]` wheel speeds out ([`RIGHT`], [`LEFT`]).
///
/// Any two-input, two-output [`Engine`] shaped like [`PaperController`] serves, in the plant's
/// number type or another one ([`EngineNum`]: a [`Q16`](fuzzy_core::Q16) engine on an `f32`
/// plant); `Fuzzy<&E>` uses a `static` engine in flash without a copy.
///
/// ```
/// use fuzzydrive::controllers::{Fuzzy, PAPER};
/// use fuzzydrive::navigator::NavigatorConfig;
/// use fuzzydrive::scenario::{ROBOT, Scenario};
/// use fuzzydrive::sim::Simulation;
/// let summary = Simulation::try_new(
///     ROBOT,
///     Scenario::paper_case_a(),
///     NavigatorConfig::default(),
///     Fuzzy::new(&PAPER),
/// )
/// .unwrap()
/// .run(|_record| {});
/// assert!(summary.reached && summary.final_error_m < 0.1);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fuzzy<E> {
    /// The engine.
    pub engine: E,
}

impl<E> Fuzzy<E> {
    /// Wraps `engine`.
    pub const fn new(engine: E) -> Self {
        Self { engine }
    }
}

impl<E: Engine<2, 2>> Fuzzy<E> {
    /// The wheel speeds for goal errors `errors` of a plant working in `T`.
    #[inline]
    pub fn wheel_speeds<T>(&self, errors: &GoalErrors<T>) -> WheelSpeeds<T>
    where
        T: Copy,
        E::Num: EngineNum<T>,
    {
        let mut x = [<E::Num as Real>::ZERO; 2];
        x[ANGLE_ERROR] = E::Num::from_plant(errors.angle_error_rad);
        x[DISTANCE] = E::Num::from_plant(errors.distance_m);
        let y = self.engine.eval(&x);
        WheelSpeeds::new(y[RIGHT].to_plant(), y[LEFT].to_plant())
    }
}

impl<T, E> Controller<T> for Fuzzy<E>
where
    T: Copy,
    E: Engine<2, 2>,
    E::Num: EngineNum<T>,
{
    #[inline]
    fn command(&mut self, errors: &GoalErrors<T>, _: &Pose<T>) -> WheelSpeeds<T> {
        self.wheel_speeds(errors)
    }
}

/// An engine's number type as seen from a plant working in `T`: how a plant value goes in and
/// an output comes back. The same type passes unchanged; [`Q16`](fuzzy_core::Q16) rounds to
/// the nearest step on the way in.
pub trait EngineNum<T>: Real {
    /// The plant value `x` as an engine input.
    fn from_plant(x: T) -> Self;
    /// The engine output as a plant value.
    fn to_plant(self) -> T;
}

impl<T: Real> EngineNum<T> for T {
    #[inline]
    fn from_plant(x: T) -> Self {
        x
    }
    #[inline]
    fn to_plant(self) -> T {
        self
    }
}

#[cfg(feature = "fixed")]
macro_rules! q16_from_plant {
    ($f:ty, $from:ident, $to:ident) => {
        impl EngineNum<$f> for fuzzy_core::Q16 {
            #[inline]
            fn from_plant(x: $f) -> Self {
                fuzzy_core::Q16::$from(x)
            }
            #[inline]
            fn to_plant(self) -> $f {
                self.$to()
            }
        }
    };
}
#[cfg(feature = "fixed")]
q16_from_plant!(f32, from_f32, to_f32);
#[cfg(feature = "fixed")]
q16_from_plant!(f64, from_f64, to_f64);

#[cfg(test)]
mod tests {
    use super::*;

    /// `seed.fis` encodes Tables II and III too: its rules equal the grid's, up to order.
    #[test]
    fn seed_rules_are_the_paper_tables() {
        for rule in PAPER.rules() {
            assert!(SEED.rules().contains(rule), "{rule:?}");
        }
    }

    /// The module docs' claim: no rule fires only for a NaN input, and then both wheels stop;
    /// out-of-range inputs are read as the range ends, so the robot keeps steering.
    #[test]
    #[expect(
        clippy::float_cmp,
        reason = "the no-fire value is exactly 0; clamped inputs are exact"
    )]
    fn no_rule_fires_only_for_nan_and_then_the_wheels_stop() {
        use core::f64::consts::PI;
        use fuzzy_core::{Inference, Status};
        type Dyn = dyn Engine<2, 2, Num = f64, Inference = Inference<f64, 2, 9>>;
        let engines: [&Dyn; 2] = [&PAPER, &PAPER_MONOTONE];
        for x in [[f64::NAN, 1.0], [0.5, f64::NAN], [f64::NAN, f64::NAN]] {
            for engine in engines {
                let out = engine.infer(&x);
                assert_eq!(out.status, [Status::NoRuleFired; 2], "{x:?}");
                assert_eq!(out.outputs, [0.0, 0.0], "{x:?}");
            }
        }
        // Outside the ranges: the range ends' outputs (angle 4 rad turns as hard as π).
        for (outside, end) in [
            ([4.0, 1.0], [PI, 1.0]),
            ([-4.0, 1.0], [-PI, 1.0]),
            ([f64::INFINITY, 5.0], [PI, 5.0]),
            ([0.3, -1.0], [0.3, 0.0]),
            ([0.3, f64::NEG_INFINITY], [0.3, 0.0]),
            ([-0.3, 1e9], [-0.3, 30.0]),
            ([0.1, f64::INFINITY], [0.1, 30.0]),
        ] {
            for engine in engines {
                let out = engine.infer(&outside);
                assert_eq!(out.status, [Status::Fired; 2], "{outside:?}");
                assert_eq!(out.outputs, engine.eval(&end), "{outside:?}");
            }
            let [r, l] = PAPER.eval(&outside);
            assert!(r != l, "{outside:?}: the robot steers ({r}, {l})");
        }
        // Inside the ranges some rule always fires (a grid over them, ends included, and
        // distances past the range).
        for i in 0..=200 {
            for j in 0..=200 {
                let a = -PI + 2.0 * PI * f64::from(i) / 200.0;
                let d = 40.0 * f64::from(j) / 200.0;
                assert_eq!(PAPER.infer(&[a, d]).status, [Status::Fired; 2], "{a} {d}");
            }
        }
    }

    /// Clamping changes nothing the robot can see: inside the ranges, and for distances past
    /// 30 m, the outputs are bit-identical to the same controller without clamping.
    #[test]
    fn clamping_changes_nothing_in_range() {
        use core::f64::consts::PI;
        let unclamped =
            PAPER.with_options(PAPER.options().with_inputs(fuzzy_core::InputPolicy::AsIs));
        let unclamped_f32 = PAPER_F32.with_options(
            PAPER_F32
                .options()
                .with_inputs(fuzzy_core::InputPolicy::AsIs),
        );
        for i in 0..=400 {
            for j in 0..=300 {
                let a = -PI + 2.0 * PI * f64::from(i) / 400.0;
                let d = 1e6 * (f64::from(j) / 300.0).powi(6);
                let x = [a, d];
                assert_eq!(
                    PAPER.eval(&x).map(f64::to_bits),
                    unclamped.eval(&x).map(f64::to_bits)
                );
                let x = [a as f32, d as f32];
                assert_eq!(
                    PAPER_F32.eval(&x).map(f32::to_bits),
                    unclamped_f32.eval(&x).map(f32::to_bits)
                );
            }
        }
    }

    /// The peak (rad/s) of AGILE's speed term `t`.
    fn peak(t: u8) -> f64 {
        [-10.0, -2.5, 0.0, 2.5, 5.0, 7.5, 10.0][usize::from(t)]
    }

    /// The degree of `x` in a triangle `(a, b, c)` (a = b or b = c: a shoulder side), or in a
    /// left (`(-∞, b, c)`) or right (`(a, b, ∞)`) shoulder: an independent formula.
    fn tri(x: f64, (a, b, c): (f64, f64, f64)) -> f64 {
        if x <= b {
            if a == f64::NEG_INFINITY || x >= b {
                1.0
            } else if x <= a {
                0.0
            } else {
                (x - a) / (b - a)
            }
        } else if c == f64::INFINITY {
            1.0
        } else if x >= c {
            0.0
        } else {
            (c - x) / (c - b)
        }
    }

    /// The module docs' claim: with product/sum and equal-area output sets, AGILE's command
    /// is the average of its table's speeds weighted by the rules' strengths (products of the
    /// input degrees), an independent computation here from the sets as printed in the docs.
    #[test]
    fn agile_is_the_weighted_average_of_its_tables() {
        use core::f64::consts::PI;
        const INF: f64 = f64::INFINITY;
        let angles = [
            (-INF, -1.718, -0.3347),
            (-1.7464, -0.5349, -0.0437),
            (-0.4761, 0.0, 0.4761),
            (0.0437, 0.5349, 1.7464),
            (0.3347, 1.718, INF),
        ];
        // Columns F, M, N, Z as the tables print them.
        let distances = [
            (0.0408, 2.3338, INF),
            (0.0678, 0.214, 0.9637),
            (0.0, 0.1947, 0.6064),
            (-INF, 0.0, 0.0543),
        ];
        let mut worst = 0.0f64;
        for i in 0..=240 {
            for j in 0..=300 {
                let a = -PI + 2.0 * PI * f64::from(i) / 240.0;
                let d = 3.0 * f64::from(j) / 300.0;
                for o in [RIGHT, LEFT] {
                    let (mut num, mut den) = (0.0, 0.0);
                    for (r, row) in agile::TABLES[o].iter().enumerate() {
                        for (c, &t) in row.iter().enumerate() {
                            let w = tri(a, angles[r]) * tri(d, distances[c]);
                            num += w * peak(t);
                            den += w;
                        }
                    }
                    let got = AGILE.eval(&[a, d])[o];
                    worst = worst.max((got - num / den).abs());
                }
            }
        }
        assert!(worst < 1e-12, "{worst}");
    }

    /// Left mirrors right: the left wheel at α is the right one at −α, to rounding.
    #[test]
    fn agile_left_mirrors_right() {
        use core::f64::consts::PI;
        for i in 0..=400 {
            for j in 0..=100 {
                let a = -PI + 2.0 * PI * f64::from(i) / 400.0;
                let d = 3.0 * (f64::from(j) / 100.0).powi(2);
                let [r, l] = AGILE.eval(&[a, d]);
                let [rm, lm] = AGILE.eval(&[-a, d]);
                assert!((r - lm).abs() < 1e-12 && (l - rm).abs() < 1e-12, "{a} {d}");
                let [r, l] = AGILE_F32.eval(&[a as f32, d as f32]);
                let [rm, lm] = AGILE_F32.eval(&[-a as f32, d as f32]);
                assert!((r - lm).abs() < 1e-5 && (l - rm).abs() < 1e-5, "{a} {d}");
            }
        }
    }

    /// Stop at the goal, the wheel limit on course, a pivot beyond 1.7464 rad (at any
    /// distance), and both wheels stopped for a NaN input.
    #[test]
    #[expect(
        clippy::float_cmp,
        reason = "a lone set defuzzifies exactly to its peak"
    )]
    fn agile_stops_drives_and_pivots() {
        assert_eq!(AGILE.eval(&[0.0, 0.0]), [0.0, 0.0]);
        assert_eq!(AGILE.eval(&[0.0, 25.0]), [10.0, 10.0]);
        assert_eq!(AGILE.eval(&[0.0, 1e9]), [10.0, 10.0]);
        for d in [0.0, 0.05, 0.3, 2.0, 40.0] {
            assert_eq!(AGILE.eval(&[1.75, d]), [10.0, -10.0], "{d}");
            assert_eq!(AGILE.eval(&[-3.0, d]), [-10.0, 10.0], "{d}");
            assert_eq!(AGILE.eval(&[4.0, d]), [10.0, -10.0], "{d}");
        }
        assert_eq!(AGILE.eval(&[f64::NAN, 1.0]), [0.0, 0.0]);
        assert_eq!(AGILE.eval(&[0.2, f64::NAN]), [0.0, 0.0]);
        assert_eq!(AGILE_F32.eval(&[0.0, 25.0]), [10.0, 10.0]);
    }

    #[test]
    fn speeds_go_to_zero_at_the_goal() {
        let [r, l] = PAPER.eval(&[0.0, 0.0]);
        assert!(r.abs() < 1e-12 && l.abs() < 1e-12, "{r} {l}");
        // Far away and on course: both wheels fast and equal.
        let [r, l] = PAPER.eval(&[0.0, 25.0]);
        assert!((r - l).abs() < 1e-12 && r > 8.0, "{r} {l}");
        // Goal to the left (positive angle error): the right wheel is faster.
        let [r, l] = PAPER.eval(&[0.5, 10.0]);
        assert!(r > l, "{r} {l}");
    }

    /// AGILE's surface is monotone in its tables' directions on a fine grid, not only on the
    /// tuner's 9-point one: the right wheel never slows as the angle error grows, the left
    /// never speeds up, and neither speeds up as the goal nears.
    #[test]
    fn agile_surface_is_monotone_on_a_fine_grid() {
        use fuzzy_core::monotone::{Direction, check_surface};
        for (o, i, d) in [
            (RIGHT, ANGLE_ERROR, Direction::NonDecreasing),
            (LEFT, ANGLE_ERROR, Direction::NonIncreasing),
            (RIGHT, DISTANCE, Direction::NonDecreasing),
            (LEFT, DISTANCE, Direction::NonDecreasing),
        ] {
            let worst = check_surface(&AGILE, o, i, d, 201).worst;
            assert!(
                worst < 1e-9,
                "output {o}, input {i}: a step of {worst} against {d:?}"
            );
        }
    }
}
