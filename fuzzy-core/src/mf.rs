//! Membership functions: piecewise-linear shapes and MATLAB's smooth ones.
//!
//! Every shape follows MATLAB's Fuzzy Logic Toolbox definition exactly, degenerate parameters
//! included (`trimf` with `a == b` is 1 at `x == a`; `smf` with `a >= b` is a step at
//! `(a + b) / 2`; ...). Parameters are in MATLAB's order, so `Mf::gauss(sigma, c)` is
//! `gaussmf(x, [sigma c])`.
//!
//! What the rest of the crate knows of a shape besides its formula and checks (its `.fis`
//! name, arity, constructor, ...) is one row of [`MfKind`]'s table; [`Mf::params`] and
//! [`Mf::from_params`] take a shape apart and put it together in MATLAB's order.

use crate::num::{Math, Real};

/// A membership function μ(x) with its parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Mf<T> {
    /// `trimf [a b c]`: 0 outside (a, c), rising to 1 at `b`, falling to 0 at `c`.
    Triangle {
        /// Left foot.
        a: T,
        /// Peak.
        b: T,
        /// Right foot.
        c: T,
    },
    /// `trapmf [a b c d]`: rises on [a, b], 1 on [b, c], falls on [c, d].
    Trapezoid {
        /// Left foot.
        a: T,
        /// Left shoulder.
        b: T,
        /// Right shoulder.
        c: T,
        /// Right foot.
        d: T,
    },
    /// 1 for x ≤ b, falling linearly to 0 at c, 0 beyond (an open left shoulder).
    LeftShoulder {
        /// End of the plateau.
        b: T,
        /// Foot.
        c: T,
    },
    /// 0 for x ≤ a, rising linearly to 1 at b, 1 beyond (an open right shoulder).
    RightShoulder {
        /// Foot.
        a: T,
        /// Start of the plateau.
        b: T,
    },
    /// 1 on [a, b], 0 elsewhere.
    Rectangle {
        /// Left edge.
        a: T,
        /// Right edge.
        b: T,
    },
    /// 1 at exactly `c`, 0 elsewhere.
    Singleton {
        /// The point.
        c: T,
    },
    /// fuzzylite's `Binary` (`binarymf [start direction]`, `binary.cpp`): 1 from `start` on
    /// towards `direction` (x ≥ start if direction > start, x ≤ start if direction < start),
    /// 0 elsewhere, and 0 everywhere if direction = start. Feature `discrete` (without it a
    /// `Binary` term is a configuration error, and no engine has code for it).
    Binary {
        /// Where the step is.
        start: T,
        /// Which side of `start` is 1: any point on that side (fuzzylite writes ±∞ there;
        /// here it must be finite).
        direction: T,
    },
    /// fuzzylite's `Discrete` (`discretemf [x1 y1 x2 y2 …]`, `discrete.cpp`): the points
    /// (x, y) joined by straight lines, x ascending (a repeated x is a jump), y in [0, 1];
    /// the first point's y to its left, the last one's to its right. At most
    /// [`DISCRETE_POINTS`] points: 8 with feature `discrete`, none without it (the variant
    /// then takes no room, and a `Discrete` term is a configuration error).
    Discrete(Points<T>),
    /// `gaussmf [sigma c]`: exp(−(x−c)²/(2σ²)).
    Gauss {
        /// Standard deviation (non-zero).
        sigma: T,
        /// Centre.
        c: T,
    },
    /// `gauss2mf [sigma1 c1 sigma2 c2]`: left Gaussian for x < c1, right one for x > c2, 1 between.
    Gauss2 {
        /// Left standard deviation.
        sigma1: T,
        /// Left centre.
        c1: T,
        /// Right standard deviation.
        sigma2: T,
        /// Right centre.
        c2: T,
    },
    /// `gbellmf [a b c]`: 1/(1 + |(x−c)/a|^(2b)).
    Bell {
        /// Width (non-zero).
        a: T,
        /// Slope exponent.
        b: T,
        /// Centre.
        c: T,
    },
    /// `sigmf [a c]`: 1/(1 + exp(−a(x−c))).
    Sigmoid {
        /// Slope.
        a: T,
        /// Crossover point.
        c: T,
    },
    /// `dsigmf [a1 c1 a2 c2]`: |sigmf(a1, c1) − sigmf(a2, c2)|.
    DiffSigmoid {
        /// First slope.
        a1: T,
        /// First crossover.
        c1: T,
        /// Second slope.
        a2: T,
        /// Second crossover.
        c2: T,
    },
    /// `psigmf [a1 c1 a2 c2]`: sigmf(a1, c1) · sigmf(a2, c2).
    ProdSigmoid {
        /// First slope.
        a1: T,
        /// First crossover.
        c1: T,
        /// Second slope.
        a2: T,
        /// Second crossover.
        c2: T,
    },
    /// `pimf [a b c d]`: smf(a, b) · zmf(c, d).
    Pi {
        /// Foot of the rising spline.
        a: T,
        /// Top of the rising spline.
        b: T,
        /// Top of the falling spline.
        c: T,
        /// Foot of the falling spline.
        d: T,
    },
    /// `smf [a b]`: quadratic spline from 0 at a to 1 at b (a step at (a+b)/2 when a ≥ b).
    S {
        /// Foot.
        a: T,
        /// Top.
        b: T,
    },
    /// `zmf [a b]`: quadratic spline from 1 at a to 0 at b (a step at (a+b)/2 when a ≥ b).
    Z {
        /// Top.
        a: T,
        /// Foot.
        b: T,
    },
    /// fuzzylite's `Spike` (`spikemf [center width]`, `spike.cpp`):
    /// exp(−|10 (x − center) / width|), a sharp peak of 1 at `center`.
    Spike {
        /// Where the peak is.
        center: T,
        /// The width (its sign does not matter; not 0).
        width: T,
    },
    /// fuzzylite's `Cosine` (`cosinemf [center width]`, `cosine.cpp`):
    /// ½ (1 + cos(2π (x − center) / width)) within `width` / 2 of `center`, 0 beyond.
    Cosine {
        /// Where the peak is.
        center: T,
        /// The support's width (> 0).
        width: T,
    },
    /// fuzzylite's `Concave` (`concavemf [inflection end]`, `concave.cpp`): for
    /// inflection ≤ end, (end − inflection) / (2 end − inflection − x) below `end` and 1 from
    /// `end` on (0.5 at `inflection`); mirrored, falling to the right of `end`, for
    /// inflection > end.
    Concave {
        /// Where the degree is 0.5.
        inflection: T,
        /// Where the degree reaches 1.
        end: T,
    },
}

/// How many points a [`Mf::Discrete`] term holds: 8 with feature `discrete`, 0 without it.
/// Every [`Mf`] has room for that many, which is why it is a feature: with it an `Mf<f32>`
/// takes 72 bytes instead of 20.
pub const DISCRETE_POINTS: usize = if cfg!(feature = "discrete") { 8 } else { 0 };

/// The most vertices of a piecewise-linear shape: a trapezoid's 4, or a `Discrete` term's.
pub(crate) const SHAPE_VERTICES: usize = larger(DISCRETE_POINTS, 4);

/// The larger of `a` and `b` (for constants that depend on a feature).
const fn larger(a: usize, b: usize) -> usize {
    if a > b { a } else { b }
}

/// Whether a `Discrete` term of `n` points fits: 1 to [`DISCRETE_POINTS`].
#[cfg_attr(
    not(feature = "discrete"),
    expect(
        clippy::absurd_extreme_comparisons,
        clippy::impossible_comparisons,
        reason = "without the feature no count fits"
    )
)]
pub(crate) const fn points_fit(n: usize) -> bool {
    n >= 1 && n <= DISCRETE_POINTS
}

/// Room for a [`Points`]' points: [`DISCRETE_POINTS`], and one without feature `discrete` (a
/// term that no constructor makes and the configuration checks refuse, so that every
/// `Points` has a value to read).
pub(crate) const POINT_ROOM: usize = larger(DISCRETE_POINTS, 1);

/// The points of a [`Mf::Discrete`] term: `(x, y)` pairs, at most [`DISCRETE_POINTS`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Points<T> {
    /// x₁, y₁, x₂, y₂, …; entries past the last point repeat its y.
    pub(crate) xy: [T; 2 * POINT_ROOM],
    /// How many points (1 to [`DISCRETE_POINTS`] in a valid term).
    pub(crate) n: u8,
}

impl<T: Copy> Points<T> {
    /// How many points (clamped to the room there is: a deserialized value may claim more;
    /// the configuration checks refuse more than [`DISCRETE_POINTS`]).
    pub const fn len(&self) -> usize {
        let n = self.n as usize;
        if n < POINT_ROOM { n } else { POINT_ROOM }
    }

    /// How many points the term claims to have, as the configuration checks see it.
    pub(crate) const fn claimed(&self) -> usize {
        self.n as usize
    }

    /// Whether there are none (never, in a term that passed the configuration checks).
    pub const fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Point `i` as `(x, y)`, or `None` past the last.
    pub const fn get(&self, i: usize) -> Option<(T, T)> {
        // (The second test is the first's consequence; it lets the optimiser see no index
        // past the array.)
        if i < self.len() && 2 * i + 1 < self.xy.len() {
            Some((self.xy[2 * i], self.xy[2 * i + 1]))
        } else {
            None
        }
    }

    /// The points `xy` (x₁, y₁, x₂, …) with `n` of them; `None` for none or too many.
    pub(crate) const fn from_flat(xy: &[T], n: usize) -> Option<Self> {
        if !points_fit(n) || xy.len() < 2 * n {
            return None;
        }
        let mut out = [xy[0]; 2 * POINT_ROOM];
        let mut i = 0;
        while i < 2 * POINT_ROOM {
            out[i] = if i < 2 * n { xy[i] } else { xy[2 * n - 1] };
            i += 1;
        }
        Some(Self {
            xy: out,
            n: n as u8,
        })
    }
}

impl<T: Real> Points<T> {
    /// fuzzylite's `Discrete::membership`: the first y up to the first x, the last y from the
    /// last x on, a point's own y at its x (the first of a repeated x), and between two
    /// points the line through them; clamped to [0, 1] against rounding.
    fn at(&self, x: T) -> T {
        // `get`, not indexing: no bounds check to panic on, whatever `n` says.
        let (Some((x0, y0)), Some((xn, yn))) =
            (self.get(0), self.get(self.len().saturating_sub(1)))
        else {
            return T::ZERO;
        };
        let y = if x <= x0 {
            y0
        } else if x >= xn {
            yn
        } else {
            // The first point at or right of x (x0 < x < xn: one exists, not the first),
            // and the one before it.
            let (mut before, mut here) = ((x0, y0), (xn, yn));
            for i in 1..self.len() {
                if let Some(p) = self.get(i) {
                    here = p;
                    if p.0 >= x {
                        break;
                    }
                    before = p;
                }
            }
            let ((x0, y0), (x1, y1)) = (before, here);
            if x == x1 {
                y1
            } else {
                // x0 < x < x1 here, so t is in [0, 1].
                y0 + (y1 - y0) * ((x - x0) / (x1 - x0))
            }
        };
        y.clamp_to(T::ZERO, T::ONE)
    }
}

impl<T> Mf<T> {
    /// `trimf [a b c]`.
    pub const fn triangle(a: T, b: T, c: T) -> Self {
        Self::Triangle { a, b, c }
    }
    /// `trapmf [a b c d]`.
    pub const fn trapezoid(a: T, b: T, c: T, d: T) -> Self {
        Self::Trapezoid { a, b, c, d }
    }
    /// 1 for x ≤ b, linear to 0 at c.
    pub const fn left_shoulder(b: T, c: T) -> Self {
        Self::LeftShoulder { b, c }
    }
    /// 0 for x ≤ a, linear to 1 at b.
    pub const fn right_shoulder(a: T, b: T) -> Self {
        Self::RightShoulder { a, b }
    }
    /// 1 on [a, b].
    pub const fn rectangle(a: T, b: T) -> Self {
        Self::Rectangle { a, b }
    }
    /// 1 at `c` only.
    pub const fn singleton(c: T) -> Self {
        Self::Singleton { c }
    }
    /// `gaussmf [sigma c]`.
    pub const fn gauss(sigma: T, c: T) -> Self {
        Self::Gauss { sigma, c }
    }
    /// `gauss2mf [sigma1 c1 sigma2 c2]`.
    pub const fn gauss2(sigma1: T, c1: T, sigma2: T, c2: T) -> Self {
        Self::Gauss2 {
            sigma1,
            c1,
            sigma2,
            c2,
        }
    }
    /// `gbellmf [a b c]`.
    pub const fn bell(a: T, b: T, c: T) -> Self {
        Self::Bell { a, b, c }
    }
    /// `sigmf [a c]`.
    pub const fn sigmoid(a: T, c: T) -> Self {
        Self::Sigmoid { a, c }
    }
    /// `dsigmf [a1 c1 a2 c2]`.
    pub const fn diff_sigmoid(a1: T, c1: T, a2: T, c2: T) -> Self {
        Self::DiffSigmoid { a1, c1, a2, c2 }
    }
    /// `psigmf [a1 c1 a2 c2]`.
    pub const fn prod_sigmoid(a1: T, c1: T, a2: T, c2: T) -> Self {
        Self::ProdSigmoid { a1, c1, a2, c2 }
    }
    /// `pimf [a b c d]`.
    pub const fn pi(a: T, b: T, c: T, d: T) -> Self {
        Self::Pi { a, b, c, d }
    }
    /// `smf [a b]`.
    pub const fn s(a: T, b: T) -> Self {
        Self::S { a, b }
    }
    /// `zmf [a b]`.
    pub const fn z(a: T, b: T) -> Self {
        Self::Z { a, b }
    }
    /// fuzzylite's `spikemf [center width]`.
    pub const fn spike(center: T, width: T) -> Self {
        Self::Spike { center, width }
    }
    /// fuzzylite's `cosinemf [center width]`.
    pub const fn cosine(center: T, width: T) -> Self {
        Self::Cosine { center, width }
    }
    /// fuzzylite's `concavemf [inflection end]`.
    pub const fn concave(inflection: T, end: T) -> Self {
        Self::Concave { inflection, end }
    }
    /// fuzzylite's `binarymf [start direction]` (feature `discrete`).
    pub const fn binary(start: T, direction: T) -> Self {
        Self::Binary { start, direction }
    }

    /// The shape, without its parameters.
    pub const fn kind(&self) -> MfKind {
        match self {
            Self::Triangle { .. } => MfKind::Triangle,
            Self::Trapezoid { .. } => MfKind::Trapezoid,
            Self::LeftShoulder { .. } => MfKind::LeftShoulder,
            Self::RightShoulder { .. } => MfKind::RightShoulder,
            Self::Rectangle { .. } => MfKind::Rectangle,
            Self::Singleton { .. } => MfKind::Singleton,
            Self::Gauss { .. } => MfKind::Gauss,
            Self::Gauss2 { .. } => MfKind::Gauss2,
            Self::Bell { .. } => MfKind::Bell,
            Self::Sigmoid { .. } => MfKind::Sigmoid,
            Self::DiffSigmoid { .. } => MfKind::DiffSigmoid,
            Self::ProdSigmoid { .. } => MfKind::ProdSigmoid,
            Self::Pi { .. } => MfKind::Pi,
            Self::S { .. } => MfKind::S,
            Self::Z { .. } => MfKind::Z,
            Self::Spike { .. } => MfKind::Spike,
            Self::Cosine { .. } => MfKind::Cosine,
            Self::Concave { .. } => MfKind::Concave,
            Self::Binary { .. } => MfKind::Binary,
            Self::Discrete(_) => MfKind::Discrete,
        }
    }

    /// Whether the shape is piecewise linear (needs no math backend, has an exact centroid).
    pub const fn is_piecewise_linear(&self) -> bool {
        self.kind().is_piecewise_linear()
    }
}

impl<T: Copy> Mf<T> {
    /// The corners `[a, b, c, d]` of a trapezoid-like shape (0 up to `a`, rising to 1 at `b`,
    /// 1 up to `c`, falling to 0 at `d`; a shoulder's open side at the range end), or `None`
    /// for any other shape.
    pub(crate) const fn corners(&self, lo: T, hi: T) -> Option<[T; 4]> {
        Some(match *self {
            Self::Triangle { a, b, c } => [a, b, b, c],
            Self::Trapezoid { a, b, c, d } => [a, b, c, d],
            Self::LeftShoulder { b, c } => [lo, lo, b, c],
            Self::RightShoulder { a, b } => [a, b, hi, hi],
            Self::Rectangle { a, b } => [a, a, b, b],
            _ => return None,
        })
    }

    /// fuzzylite's `Discrete` term through the points `(x, y)` (feature `discrete`; see
    /// [`Mf::Discrete`]). More than [`DISCRETE_POINTS`] points, or none, fails to compile.
    ///
    /// ```
    /// # #[cfg(feature = "discrete")] {
    /// use fuzzy_core::{Mf, NoMath};
    /// let h = Mf::discrete([(2.0, 0.0), (2.25, 1.0), (2.5, 0.5), (2.75, 1.0), (3.0, 0.0)]);
    /// assert_eq!(h.eval::<NoMath>(2.375), 0.75);
    /// # }
    /// ```
    pub const fn discrete<const N: usize>(points: [(T, T); N]) -> Self {
        const {
            assert!(
                points_fit(N),
                "a Discrete term needs 1 to DISCRETE_POINTS points (8 with feature `discrete`, none without it)"
            );
        }
        let mut out = [points[0].0; 2 * POINT_ROOM];
        let mut i = 0;
        while i < 2 * POINT_ROOM {
            let (x, y) = if i / 2 < N {
                points[i / 2]
            } else {
                points[N - 1]
            };
            out[i] = if i % 2 == 0 && i / 2 < N { x } else { y };
            i += 1;
        }
        Self::Discrete(Points {
            xy: out,
            n: N as u8,
        })
    }

    /// fuzzylite's `Discrete` term through the points `xy` (x₁, y₁, x₂, y₂, …, in pairs), as
    /// a reader builds it; `None` for an odd count, no points, or more than
    /// [`DISCRETE_POINTS`].
    pub const fn try_discrete(xy: &[T]) -> Option<Self> {
        if xy.len() % 2 != 0 {
            return None;
        }
        match Points::from_flat(xy, xy.len() / 2) {
            Some(p) => Some(Self::Discrete(p)),
            None => None,
        }
    }

    /// How many parameters this shape has: [`MfKind::arity`], or two per point of a
    /// `Discrete` term (x₁, y₁, x₂, y₂, …, as [`Mf::param`] gives them).
    pub const fn arity(&self) -> usize {
        match self {
            Self::Discrete(p) => 2 * p.len(),
            _ => self.kind().arity(),
        }
    }

    /// Parameter `i` in MATLAB's order ([`Mf::params`]; a `Discrete` term's x₁, y₁, x₂, …),
    /// or `None` from [`Mf::arity`] on: every parameter of every shape.
    pub const fn param(&self, i: usize) -> Option<T> {
        if i >= self.arity() {
            return None;
        }
        match self {
            Self::Discrete(p) if i < p.xy.len() => Some(p.xy[i]),
            Self::Discrete(_) => None,
            _ if i < MfKind::MAX_ARITY => Some(self.params()[i]),
            _ => None,
        }
    }

    /// The parameters in MATLAB's order (`Mf::gauss(sigma, c)` gives `[sigma, c, ..]`): the
    /// first [`MfKind::arity`] entries are the shape's, the others repeat the last of them.
    /// A `Discrete` term has more than four: its first two points here ([`Mf::param`] gives
    /// them all).
    pub const fn params(&self) -> [T; MfKind::MAX_ARITY] {
        match *self {
            Self::Discrete(p) => {
                let (x0, y0) = (p.xy[0], p.xy[1]);
                match p.get(1) {
                    Some((x1, y1)) => [x0, y0, x1, y1],
                    None => [x0, y0, y0, y0],
                }
            }
            Self::Singleton { c: a } => [a, a, a, a],
            Self::Binary {
                start: a,
                direction: b,
            } => [a, b, b, b],
            Self::LeftShoulder { b: a, c: b }
            | Self::RightShoulder { a, b }
            | Self::Rectangle { a, b }
            | Self::Gauss { sigma: a, c: b }
            | Self::Sigmoid { a, c: b }
            | Self::S { a, b }
            | Self::Z { a, b }
            | Self::Spike {
                center: a,
                width: b,
            }
            | Self::Cosine {
                center: a,
                width: b,
            }
            | Self::Concave {
                inflection: a,
                end: b,
            } => [a, b, b, b],
            Self::Triangle { a, b, c } | Self::Bell { a, b, c } => [a, b, c, c],
            Self::Trapezoid { a, b, c, d }
            | Self::Pi { a, b, c, d }
            | Self::Gauss2 {
                sigma1: a,
                c1: b,
                sigma2: c,
                c2: d,
            }
            | Self::DiffSigmoid {
                a1: a,
                c1: b,
                a2: c,
                c2: d,
            }
            | Self::ProdSigmoid {
                a1: a,
                c1: b,
                a2: c,
                c2: d,
            } => [a, b, c, d],
        }
    }

    /// The shape `kind` with parameters `p` in MATLAB's order ([`Mf::params`]); entries past
    /// its [`MfKind::arity`] are ignored (for `Discrete`, one point: [`Mf::try_discrete`]
    /// gives more).
    pub const fn from_params(kind: MfKind, p: [T; MfKind::MAX_ARITY]) -> Self {
        let [a, b, c, d] = p;
        match kind {
            MfKind::Triangle => Self::triangle(a, b, c),
            MfKind::Trapezoid => Self::trapezoid(a, b, c, d),
            MfKind::LeftShoulder => Self::left_shoulder(a, b),
            MfKind::RightShoulder => Self::right_shoulder(a, b),
            MfKind::Rectangle => Self::rectangle(a, b),
            MfKind::Singleton => Self::singleton(a),
            MfKind::Gauss => Self::gauss(a, b),
            MfKind::Gauss2 => Self::gauss2(a, b, c, d),
            MfKind::Bell => Self::bell(a, b, c),
            MfKind::Sigmoid => Self::sigmoid(a, b),
            MfKind::DiffSigmoid => Self::diff_sigmoid(a, b, c, d),
            MfKind::ProdSigmoid => Self::prod_sigmoid(a, b, c, d),
            MfKind::Pi => Self::pi(a, b, c, d),
            MfKind::S => Self::s(a, b),
            MfKind::Z => Self::z(a, b),
            MfKind::Spike => Self::spike(a, b),
            MfKind::Cosine => Self::cosine(a, b),
            MfKind::Concave => Self::concave(a, b),
            MfKind::Binary => Self::binary(a, b),
            // One point (x, y) = (a, b): room for one is there without feature `discrete`
            // too, where the configuration checks refuse it.
            MfKind::Discrete => {
                let mut xy = [b; 2 * POINT_ROOM];
                xy[0] = a;
                Self::Discrete(Points { xy, n: 1 })
            }
        }
    }
}

/// A membership function's shape without its parameters: one variant per [`Mf`] variant,
/// and the table of what the `.fis` format, the configuration checks and code generators
/// need to know about each.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MfKind {
    /// [`Mf::Triangle`].
    Triangle,
    /// [`Mf::Trapezoid`].
    Trapezoid,
    /// [`Mf::LeftShoulder`].
    LeftShoulder,
    /// [`Mf::RightShoulder`].
    RightShoulder,
    /// [`Mf::Rectangle`].
    Rectangle,
    /// [`Mf::Singleton`].
    Singleton,
    /// [`Mf::Binary`].
    Binary,
    /// [`Mf::Discrete`].
    Discrete,
    /// [`Mf::Gauss`].
    Gauss,
    /// [`Mf::Gauss2`].
    Gauss2,
    /// [`Mf::Bell`].
    Bell,
    /// [`Mf::Sigmoid`].
    Sigmoid,
    /// [`Mf::DiffSigmoid`].
    DiffSigmoid,
    /// [`Mf::ProdSigmoid`].
    ProdSigmoid,
    /// [`Mf::Pi`].
    Pi,
    /// [`Mf::S`].
    S,
    /// [`Mf::Z`].
    Z,
    /// [`Mf::Spike`].
    Spike,
    /// [`Mf::Cosine`].
    Cosine,
    /// [`Mf::Concave`].
    Concave,
}

/// One row of the shape table ([`MfKind::row`]).
struct Row {
    /// The `.fis` type name: MATLAB's, or `fuzzydrive_…` for a shape MATLAB lacks.
    matlab_name: &'static str,
    /// Whether MATLAB has the shape (and so its `.fis` lines may carry extra parameters).
    in_matlab: bool,
    /// How many parameters the shape has.
    arity: usize,
    /// The name of the [`Mf`] constructor.
    constructor: &'static str,
    /// Piecewise linear (no math backend needed, exact centroid possible).
    linear: bool,
    /// The two parameters whose midpoint is where the shape sits ([`MfKind::position`]).
    position: (usize, usize),
    /// fuzzylite's term name in FLL ([`MfKind::fll_name`]).
    fll_name: &'static str,
    /// fuzzylite's parameter order: FLL parameter `i` is MATLAB parameter `fll_order[i]`.
    fll_order: [usize; 4],
}

impl MfKind {
    /// Every shape, in the order of [`Mf`]'s variants.
    pub const ALL: [Self; 20] = [
        Self::Triangle,
        Self::Trapezoid,
        Self::LeftShoulder,
        Self::RightShoulder,
        Self::Rectangle,
        Self::Singleton,
        Self::Binary,
        Self::Discrete,
        Self::Gauss,
        Self::Gauss2,
        Self::Bell,
        Self::Sigmoid,
        Self::DiffSigmoid,
        Self::ProdSigmoid,
        Self::Pi,
        Self::S,
        Self::Z,
        Self::Spike,
        Self::Cosine,
        Self::Concave,
    ];

    /// The largest [`MfKind::arity`] of any shape (a `Discrete` term has two per point:
    /// [`Mf::arity`]).
    pub const MAX_ARITY: usize = 4;

    /// The most parameters of any one term ([`Mf::arity`]): [`MfKind::MAX_ARITY`], or a
    /// full `Discrete` term's, for readers' buffers.
    pub(crate) const PARAM_ROOM: usize = larger(2 * POINT_ROOM, 4);

    #[rustfmt::skip]
    const fn row(self) -> Row {
        const fn r(matlab_name: &'static str, in_matlab: bool, arity: usize, constructor: &'static str, linear: bool, position: (usize, usize), (fll_name, fll_order): (&'static str, [usize; 4])) -> Row {
            Row { matlab_name, in_matlab, arity, constructor, linear, position, fll_name, fll_order }
        }
        const ID: [usize; 4] = [0, 1, 2, 3];
        const SWAP: [usize; 4] = [1, 0, 2, 3];
        const M: bool = true; // a MATLAB shape
        const F: bool = false; // fuzzydrive's own
        match self {
            // .fis name, in MATLAB, arity, constructor, piecewise linear, position, FLL name and order
            Self::Triangle      => r("trimf",                   M, 3, "triangle",       true,  (1, 1), ("Triangle",          ID)),
            Self::Trapezoid     => r("trapmf",                  M, 4, "trapezoid",      true,  (1, 2), ("Trapezoid",         ID)),
            Self::LeftShoulder  => r("fuzzydrive_leftshoulder", F, 2, "left_shoulder",  true,  (0, 0), ("Ramp",              SWAP)),
            Self::RightShoulder => r("fuzzydrive_rightshoulder",F, 2, "right_shoulder", true,  (1, 1), ("Ramp",              ID)),
            Self::Rectangle     => r("fuzzydrive_rectangle",    F, 2, "rectangle",      true,  (0, 1), ("Rectangle",         ID)),
            Self::Singleton     => r("fuzzydrive_singleton",    F, 1, "singleton",      true,  (0, 0), ("Triangle",          ID)),
            // fuzzylite's piecewise-linear terms (next to the others: one range of variants)
            Self::Binary        => r("binarymf",                F, 2, "binary",         true,  (0, 0), ("Binary",            ID)),
            // Arity: one point's (a term has two per point, `Mf::arity`); position: see
            // `monotone::position`.
            Self::Discrete      => r("discretemf",              F, 2, "discrete",       true,  (0, 0), ("Discrete",          ID)),
            Self::Gauss         => r("gaussmf",                 M, 2, "gauss",          false, (1, 1), ("Gaussian",          SWAP)),
            Self::Gauss2        => r("gauss2mf",                M, 4, "gauss2",         false, (1, 3), ("GaussianProduct",   [1, 0, 3, 2])),
            Self::Bell          => r("gbellmf",                 M, 3, "bell",           false, (2, 2), ("Bell",              [2, 0, 1, 3])),
            Self::Sigmoid       => r("sigmf",                   M, 2, "sigmoid",        false, (1, 1), ("Sigmoid",           SWAP)),
            Self::DiffSigmoid   => r("dsigmf",                  M, 4, "diff_sigmoid",   false, (1, 3), ("SigmoidDifference", SWAP)),
            Self::ProdSigmoid   => r("psigmf",                  M, 4, "prod_sigmoid",   false, (1, 3), ("SigmoidProduct",    SWAP)),
            Self::Pi            => r("pimf",                    M, 4, "pi",             false, (1, 2), ("PiShape",           ID)),
            Self::S             => r("smf",                     M, 2, "s",              false, (1, 1), ("SShape",            ID)),
            Self::Z             => r("zmf",                     M, 2, "z",              false, (0, 0), ("ZShape",            ID)),
            // fuzzylite's, under fuzzylite's .fis names
            Self::Spike         => r("spikemf",                 F, 2, "spike",          false, (0, 0), ("Spike",             ID)),
            Self::Cosine        => r("cosinemf",                F, 2, "cosine",         false, (0, 0), ("Cosine",            ID)),
            Self::Concave       => r("concavemf",               F, 2, "concave",        false, (1, 1), ("Concave",           ID)),
        }
    }

    /// The `.fis` type name: MATLAB's (`"trimf"`, `"gaussmf"`, ...), fuzzylite's for its
    /// shapes (`"spikemf"`, `"concavemf"`), or `"fuzzydrive_leftshoulder"` and the like for
    /// shapes both lack.
    pub const fn matlab_name(self) -> &'static str {
        self.row().matlab_name
    }

    /// The shape whose [`MfKind::matlab_name`] is `name`.
    pub fn from_matlab_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.matlab_name() == name)
    }

    /// fuzzylite's name of the term in FLL (`"Triangle"`, `"Gaussian"`, ...). Both shoulders
    /// are fuzzylite's `Ramp` (rising or falling), and a singleton is written as the
    /// triangle `Triangle c c c`, which is 1 at `c` only.
    pub const fn fll_name(self) -> &'static str {
        self.row().fll_name
    }

    /// fuzzylite's parameter order: FLL parameter `i` is [`Mf::params`] entry `fll_order()[i]`
    /// (fuzzylite writes `Gaussian mean sd` where MATLAB writes `gaussmf [sigma c]`: `[1, 0]`).
    /// A left shoulder `[b c]` is `Ramp c b` (falling from 1 at `b` to 0 at `c`). A
    /// `Discrete` term's points are in the same order in both formats.
    pub const fn fll_order(self) -> [usize; 4] {
        self.row().fll_order
    }

    /// Whether MATLAB's Fuzzy Logic Toolbox has the shape.
    pub const fn in_matlab(self) -> bool {
        self.row().in_matlab
    }

    /// How many parameters the shape has (1 to [`MfKind::MAX_ARITY`]).
    pub const fn arity(self) -> usize {
        self.row().arity
    }

    /// The name of the [`Mf`] constructor (`"triangle"` for `Mf::triangle`), for code
    /// generators.
    pub const fn constructor(self) -> &'static str {
        self.row().constructor
    }

    /// Whether the shape is piecewise linear (needs no math backend, has an exact centroid).
    pub const fn is_piecewise_linear(self) -> bool {
        self.row().linear
    }

    /// The indices into [`Mf::params`] of the two parameters whose midpoint is where the shape
    /// sits ([`crate::monotone::position`]; the same index twice for a single parameter).
    pub(crate) const fn position(self) -> (usize, usize) {
        self.row().position
    }
}

impl<T: Real> Mf<T> {
    /// Whether the shape is monotonic, so that a Tsukamoto output can invert it
    /// ([`Mf::tsukamoto`]): a shoulder (fuzzylite's `Ramp`), sigmoid, S, Z or concave shape.
    pub const fn is_monotonic(&self) -> bool {
        matches!(
            self,
            Self::LeftShoulder { .. }
                | Self::RightShoulder { .. }
                | Self::Sigmoid { .. }
                | Self::S { .. }
                | Self::Z { .. }
                | Self::Concave { .. }
        )
    }

    /// Whether [`Mf::tsukamoto`] of this shape needs the math backend (a logarithm for the
    /// sigmoid, a square root for S and Z).
    pub const fn tsukamoto_needs_math(&self) -> bool {
        matches!(self, Self::Sigmoid { .. } | Self::S { .. } | Self::Z { .. })
    }

    /// Tsukamoto inference: the point where a monotonic shape has degree `w` (its inverse),
    /// for a rule of strength `w` in (0, 1]; `lo` and `hi` are the output's range. The
    /// formulas are fuzzylite 7's `tsukamoto` (`src/term/*.cpp`), exact inverses:
    ///
    /// | shape | x |
    /// |---|---|
    /// | `RightShoulder {a, b}` (`Ramp a b`) | a + (b − a)·w |
    /// | `LeftShoulder {b, c}` (`Ramp c b`) | c + (b − c)·w |
    /// | `Sigmoid {a, c}` | c − ln(1/w − 1)/a; within 10⁻⁶ of 1 or 0 the range end the sigmoid tends to, as fuzzylite 6.0 (no infinity) |
    /// | `S {a, b}` | a + (b − a)·√(w/2) up to w = ½, then b − (b − a)·√((1 − w)/2) |
    /// | `Z {a, b}` | b − (b − a)·√(w/2) up to w = ½, then a + (b − a)·√((1 − w)/2) |
    /// | `Concave {inflection i, end e}` | (i − e)/w + 2e − i |
    ///
    /// fuzzylite 6.0's inverses of SShape, ZShape and Concave are not inverses (its
    /// `Concave::tsukamoto` evaluates the membership at w, its `SShape` upper branch lies
    /// beyond the end); fuzzylite 7 corrected them, and this follows 7. Any other shape gives
    /// the midpoint of the range (a checked engine has none). Never NaN: `w` is clamped to
    /// [10⁻⁶, 1] first (to [0, 1] in `Q16`, where 10⁻⁶ is 0; a sigmoid's ends are then w = 0
    /// and w = 1 exactly).
    #[inline]
    pub fn tsukamoto<M: Math<T>>(&self, w: T, lo: T, hi: T) -> T
    where
        T: Real,
    {
        let eps = T::from_f64(1e-6);
        let w = if w > eps { w.min(T::ONE) } else { eps };
        let half = T::ONE.half();
        match *self {
            Self::RightShoulder { a, b } => a + (b - a) * w,
            Self::LeftShoulder { b, c } => c + (b - c) * w,
            Self::Sigmoid { a, c } => {
                let rising = a >= T::ZERO;
                if T::ONE - w <= eps {
                    if rising { hi } else { lo }
                } else if w <= eps {
                    if rising { lo } else { hi }
                } else {
                    c - M::ln(T::ONE / w - T::ONE) / a
                }
            }
            Self::S { a, b } => {
                if w <= half {
                    a + (b - a) * M::sqrt(w.half())
                } else {
                    b - (b - a) * M::sqrt((T::ONE - w).half())
                }
            }
            Self::Z { a, b } => {
                if w <= half {
                    b - (b - a) * M::sqrt(w.half())
                } else {
                    a + (b - a) * M::sqrt((T::ONE - w).half())
                }
            }
            Self::Concave { inflection, end } => (inflection - end) / w + end + end - inflection,
            _ => (lo + hi).half(),
        }
    }

    /// The membership degree of `x`, in [0, 1].
    ///
    /// Exactly MATLAB's formula for finite `x`; infinite `x` gives the shape's limit; NaN gives 0.
    #[inline]
    pub fn eval<M: Math<T>>(&self, x: T) -> T {
        if x.is_nan() {
            return T::ZERO;
        }
        let y = self.raw::<M>(x);
        // One guard for every shape: NaN (from a NaN input) becomes 0, rounding stays in range.
        if y.is_nan() {
            T::ZERO
        } else {
            y.clamp_to(T::ZERO, T::ONE)
        }
    }

    /// As [`Mf::eval`], for a shape that passed the configuration checks (finite, ordered
    /// parameters). Piecewise-linear shapes then give a degree in [0, 1] by construction
    /// (rounding is monotone, so `(x − a)/(b − a)` with `a < x < b` stays in it, and an
    /// infinite `x` takes a constant branch): only smooth shapes need the guard.
    #[cfg_attr(target_pointer_width = "64", inline(always))]
    #[cfg_attr(not(target_pointer_width = "64"), inline)]
    pub(crate) fn degree<M: Math<T>>(&self, x: T) -> T {
        if x.is_nan() {
            T::ZERO
        } else if !M::AVAILABLE || self.is_piecewise_linear() {
            // Without a math backend every shape is piecewise linear (the checks refuse
            // the others): no need to ask.
            self.raw::<M>(x)
        } else {
            self.eval::<M>(x)
        }
    }

    #[cfg_attr(target_pointer_width = "64", inline(always))]
    fn raw<M: Math<T>>(&self, x: T) -> T {
        let zero = T::ZERO;
        let one = T::ONE;
        match *self {
            Self::Triangle { a, b, c } => {
                // trimf.m, in its order: feet, slopes, then the peak.
                if x == b {
                    one
                } else if x <= a || x >= c {
                    zero
                } else if x < b {
                    (x - a) / (b - a)
                } else {
                    (c - x) / (c - b)
                }
            }
            Self::Trapezoid { a, b, c, d } => {
                let left = if x >= b {
                    one
                } else if x < a {
                    zero
                } else {
                    (x - a) / (b - a)
                };
                let right = if x <= c {
                    one
                } else if x > d {
                    zero
                } else {
                    (d - x) / (d - c)
                };
                left.min(right)
            }
            Self::LeftShoulder { b, c } => {
                if x <= b {
                    one
                } else if x >= c {
                    zero
                } else {
                    (c - x) / (c - b)
                }
            }
            Self::RightShoulder { a, b } => {
                if x >= b {
                    one
                } else if x <= a {
                    zero
                } else {
                    (x - a) / (b - a)
                }
            }
            Self::Rectangle { a, b } => {
                if x >= a && x <= b {
                    one
                } else {
                    zero
                }
            }
            Self::Singleton { c } => {
                if x == c {
                    one
                } else {
                    zero
                }
            }
            // Without feature `discrete` the checks refuse Binary and Discrete terms: no code
            // for them (a firmware that uses neither pays nothing).
            Self::Binary { .. } | Self::Discrete(_) if DISCRETE_POINTS == 0 => zero,
            Self::Binary { start, direction } => {
                if (direction > start && x >= start) || (direction < start && x <= start) {
                    one
                } else {
                    zero
                }
            }
            Self::Discrete(p) => p.at(x),
            // Without a math backend the configuration rejects every other shape, and none
            // of their code need be in the program.
            _ if !M::AVAILABLE => zero,
            Self::Gauss { sigma, c } => gauss::<T, M>(x, sigma, c),
            Self::Gauss2 {
                sigma1,
                c1,
                sigma2,
                c2,
            } => {
                let left = if x <= c1 {
                    gauss::<T, M>(x, sigma1, c1)
                } else {
                    one
                };
                let right = if x >= c2 {
                    gauss::<T, M>(x, sigma2, c2)
                } else {
                    one
                };
                left * right
            }
            Self::Bell { a, b, c } => {
                // gbellmf.m / fis.c, including the b == 0 and b < 0 special cases at x == c.
                let t = (x - c) / a;
                let t2 = t * t;
                if t2 == zero && b == zero {
                    T::HALF
                } else if t2 == zero && b < zero {
                    zero
                } else {
                    one / (one + M::powf(t2, b))
                }
            }
            Self::Sigmoid { a, c } => sigmoid::<T, M>(x, a, c),
            Self::DiffSigmoid { a1, c1, a2, c2 } => {
                (sigmoid::<T, M>(x, a1, c1) - sigmoid::<T, M>(x, a2, c2)).abs()
            }
            Self::ProdSigmoid { a1, c1, a2, c2 } => {
                sigmoid::<T, M>(x, a1, c1) * sigmoid::<T, M>(x, a2, c2)
            }
            Self::Pi { a, b, c, d } => s_spline(x, a, b) * z_spline(x, c, d),
            Self::S { a, b } => s_spline(x, a, b),
            Self::Z { a, b } => z_spline(x, a, b),
            Self::Spike { center, width } => {
                let ten = T::from_u32(10);
                M::exp(-(ten * (x - center) / width).abs())
            }
            Self::Cosine { center, width } => {
                let half = T::HALF * width;
                if x < center - half || x > center + half {
                    zero
                } else {
                    let pi = T::from_f64(core::f64::consts::PI);
                    T::HALF * (one + M::cos((pi + pi) * (x - center) / width))
                }
            }
            Self::Concave { inflection, end } => {
                // concave.cpp; the denominators exceed |end − inflection| ≥ 0 where used.
                if inflection <= end && x < end {
                    (end - inflection) / (end + end - inflection - x)
                } else if inflection > end && x > end {
                    (inflection - end) / (inflection - end - end + x)
                } else {
                    one
                }
            }
        }
    }

    /// The corners `[a, b, c, d]` of this shape as a trapezoid within `[lo, hi]`, as
    /// `config::trapezoid` gives them (which checks that they are one): the corners, limited
    /// to the range (where it accepts a shape, `b` is at most `hi` and `c` at least `lo`, so
    /// two comparisons per end do). `None` for a shape that is never a trapezoid.
    #[inline]
    pub(crate) fn trapezoid_in(&self, lo: T, hi: T) -> Option<[T; 4]> {
        let [a, b, c, d] = self.corners(lo, hi)?;
        Some([a.max(lo), b.max(lo), c.min(hi), d.min(hi)])
    }

    /// The shape as vertices for exact integration, or `None` for smooth shapes.
    pub(crate) fn piecewise_linear(&self) -> Option<Pl<T>> {
        let (z, o) = (T::ZERO, T::ONE);
        let pl = match *self {
            Self::Triangle { a, b, c } => Pl::new([a, b, c, c], [z, o, z, z], 3),
            Self::Trapezoid { a, b, c, d } => Pl::new([a, b, c, d], [z, o, o, z], 4),
            Self::LeftShoulder { b, c } => Pl::new([b, c, c, c], [o, z, z, z], 2),
            Self::RightShoulder { a, b } => Pl::new([a, b, b, b], [z, o, o, o], 2),
            Self::Rectangle { a, b } => Pl::new([a, a, b, b], [z, o, o, z], 4),
            Self::Singleton { c } => Pl::new([c, c, c, c], [z, z, z, z], 1),
            // (Refused without feature `discrete`: as in `raw`.)
            Self::Binary { .. } | Self::Discrete(_) if DISCRETE_POINTS == 0 => return None,
            Self::Binary {
                start: s,
                direction,
            } => {
                if direction > s {
                    Pl::new([s, s, s, s], [z, o, o, o], 2)
                } else if direction < s {
                    Pl::new([s, s, s, s], [o, z, z, z], 2)
                } else {
                    Pl::new([s, s, s, s], [z, z, z, z], 1)
                }
            }
            Self::Discrete(p) => {
                let n = p.len();
                let mut pl = Pl {
                    xs: [z; SHAPE_VERTICES],
                    ys: [z; SHAPE_VERTICES],
                    n: n.max(1),
                };
                // Past the last point: its own, so that every entry is a vertex in order.
                let last = p.get(n.saturating_sub(1)).unwrap_or((z, z));
                for (i, (x, y)) in pl.xs.iter_mut().zip(&mut pl.ys).enumerate() {
                    (*x, *y) = p.get(i).unwrap_or(last);
                }
                return Some(pl);
            }
            _ => return None,
        };
        Some(pl)
    }
}

fn gauss<T: Real, M: Math<T>>(x: T, sigma: T, c: T) -> T {
    let d = x - c;
    M::exp(-(d * d) / ((sigma + sigma) * sigma))
}

fn sigmoid<T: Real, M: Math<T>>(x: T, a: T, c: T) -> T {
    T::ONE / (T::ONE + M::exp(-(a * (x - c))))
}

/// smf.m: 0 up to a, 2((x−a)/(b−a))² up to the middle, 1 − 2((x−b)/(b−a))² up to b, then 1.
fn s_spline<T: Real>(x: T, a: T, b: T) -> T {
    let (zero, one) = (T::ZERO, T::ONE);
    let mid = (a + b).half();
    if a >= b {
        return if x >= mid { one } else { zero };
    }
    if x <= a {
        zero
    } else if x <= mid {
        let t = (x - a) / (b - a);
        (t + t) * t
    } else if x <= b {
        let t = (x - b) / (b - a);
        one - (t + t) * t
    } else {
        one
    }
}

/// zmf.m: the mirror image of [`s_spline`].
fn z_spline<T: Real>(x: T, a: T, b: T) -> T {
    let (zero, one) = (T::ZERO, T::ONE);
    let mid = (a + b).half();
    if a >= b {
        return if x <= mid { one } else { zero };
    }
    if x <= a {
        one
    } else if x <= mid {
        let t = (x - a) / (b - a);
        one - (t + t) * t
    } else if x <= b {
        let t = (x - b) / (b - a);
        (t + t) * t
    } else {
        zero
    }
}

/// A piecewise-linear function given by up to `V` vertices (x ascending, repeated x for a
/// jump); constant at the first vertex's value to the left and the last one's to the right.
/// A shape has at most [`SHAPE_VERTICES`] (4, more for a `Discrete` term); the exact
/// centroid's implied sets (a shape with its clip points) use more.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Pl<T, const V: usize = SHAPE_VERTICES> {
    pub(crate) xs: [T; V],
    pub(crate) ys: [T; V],
    pub(crate) n: usize,
}

impl<T: Real> Pl<T> {
    /// A shape of up to 4 vertices (entries past `n` repeat the last), padded to
    /// [`SHAPE_VERTICES`] with its last vertex.
    fn new(xs: [T; 4], ys: [T; 4], n: usize) -> Self {
        let mut pl = Self {
            xs: [xs[3]; SHAPE_VERTICES],
            ys: [ys[3]; SHAPE_VERTICES],
            n,
        };
        pl.xs[..4].copy_from_slice(&xs);
        pl.ys[..4].copy_from_slice(&ys);
        pl
    }
}

impl<T: Real, const V: usize> Pl<T, V> {
    /// `1 − μ` (MATLAB's NOT).
    pub(crate) fn complement(mut self) -> Self {
        for y in &mut self.ys {
            *y = T::ONE - *y;
        }
        self
    }
}

#[cfg(all(test, feature = "libm"))]
#[expect(clippy::float_cmp, reason = "these tests check exact values")]
mod tests {
    use super::*;
    use crate::num::{Libm, NoMath};

    fn mu(mf: Mf<f64>, x: f64) -> f64 {
        mf.eval::<Libm>(x)
    }

    /// fuzzylite's spike, concave and cosine, at points computed by hand from `spike.cpp`,
    /// `concave.cpp` and `cosine.cpp`.
    #[test]
    fn fuzzylites_spike_and_concave() {
        let spike = Mf::spike(1.0, 2.0);
        assert_eq!(mu(spike, 1.0), 1.0);
        // exp(−|10 · 0.2 / 2|) = e⁻¹, either side, and for a negative width too.
        let e1 = (-1.0f64).exp();
        for x in [0.8, 1.2] {
            assert!((mu(spike, x) - e1).abs() < 1e-15);
            assert!((mu(Mf::spike(1.0, -2.0), x) - e1).abs() < 1e-15);
        }
        assert_eq!(mu(spike, f64::INFINITY), 0.0);
        // Rising: 0.5 at the inflection, 1 from `end` on, (e − i) / (2e − i − x) below.
        let up = Mf::concave(1.0, 2.0);
        assert_eq!(mu(up, 1.0), 0.5);
        assert_eq!(mu(up, 0.0), 1.0 / 3.0);
        assert_eq!((mu(up, 2.0), mu(up, 5.0)), (1.0, 1.0));
        assert_eq!(mu(up, f64::NEG_INFINITY), 0.0);
        // Falling: the mirror image.
        let down = Mf::concave(2.0, 1.0);
        assert_eq!(mu(down, 2.0), 0.5);
        assert_eq!(mu(down, 3.0), 1.0 / 3.0);
        assert_eq!((mu(down, 1.0), mu(down, -5.0)), (1.0, 1.0));
        // inflection = end: a step to 1 at `end`.
        assert_eq!(
            (
                mu(Mf::concave(1.0, 1.0), 0.5),
                mu(Mf::concave(1.0, 1.0), 1.0)
            ),
            (0.0, 1.0)
        );
        assert_eq!(mu(Mf::concave(1.0, 1.0), 2.0), 1.0);
        // (e − i) / (2e − i − x) with e = 3: 2 / 5 at 0.
        assert_eq!(mu(Mf::concave(1.0, 3.0), 0.0), 0.4);
        // They need a math backend (spike: exp; concave is rational but not piecewise linear).
        assert!(!spike.is_piecewise_linear() && !up.is_piecewise_linear());
        assert_eq!(MfKind::from_matlab_name("spikemf"), Some(MfKind::Spike));
        assert_eq!(MfKind::from_matlab_name("concavemf"), Some(MfKind::Concave));
        // Cosine: 1 at the centre, ½ at a quarter width, 0 from half a width on.
        let cos = Mf::cosine(1.0, 2.0);
        assert_eq!(mu(cos, 1.0), 1.0);
        assert!((mu(cos, 1.5) - 0.5).abs() < 1e-15 && (mu(cos, 0.5) - 0.5).abs() < 1e-15);
        assert!(mu(cos, 2.0).abs() < 1e-15 && mu(cos, 0.0).abs() < 1e-15);
        assert_eq!((mu(cos, 2.01), mu(cos, -3.0)), (0.0, 0.0));
        // An eighth of a width off the centre: ½ (1 + cos(π/4)) = (2 + √2) / 4, either side.
        let wide = Mf::cosine(1.0, 4.0);
        for x in [1.5, 0.5] {
            assert!(
                (mu(wide, x) - (2.0 + 2f64.sqrt()) / 4.0).abs() < 1e-15,
                "{x}"
            );
        }
    }

    /// For checked piecewise-linear shapes the unguarded degree is the guarded one, at every
    /// kind of point: vertices, between them, beyond them, infinite and NaN.
    #[test]
    fn degree_needs_no_guard_for_checked_shapes() {
        let shapes = [
            Mf::triangle(0.0, 1.0, 2.0),
            Mf::triangle(0.0, 0.0, 3.0),
            Mf::triangle(6.0, 10.0, 10.0),
            Mf::triangle(1.0, 1.0, 1.0),
            Mf::trapezoid(-1.0, 0.0, 0.5, 4.0),
            Mf::trapezoid(0.0, 0.0, 1.0, 1.0),
            Mf::left_shoulder(0.2, 0.3),
            Mf::right_shoulder(-3.0, 1e-9),
            Mf::rectangle(0.0, 2.0),
            Mf::singleton(0.5),
            Mf::binary(1.0, 2.0),
            Mf::binary(1.0, -1e300),
            Mf::binary(1.0, 1.0),
        ];
        #[cfg(feature = "discrete")]
        let shapes = {
            extern crate std;
            let mut all = std::vec::Vec::from(shapes);
            all.extend([
                Mf::discrete([(0.5, 0.0)]),
                Mf::discrete([(0.0, 1.0), (1.0, 1.0), (2.0, 0.8), (5.0, 0.0)]),
                Mf::discrete([(1.0, 0.0), (2.0, 0.2), (2.0, 0.5), (4.0, 0.8), (6.0, 1.0)]),
                Mf::discrete([
                    (-3.0, 0.1),
                    (-1.0, 1.0),
                    (0.0, 0.0),
                    (0.0, 1.0),
                    (1e-9, 0.3),
                    (0.3, 0.7),
                    (0.3, 0.2),
                    (7.0, 0.9),
                ]),
            ]);
            all
        };
        let xs = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e-300,
            -0.0,
            1e300,
        ];
        let mut r = 0x2545_F491_4F6C_DD1Du64;
        for mf in shapes {
            for i in 0..2000 {
                r ^= r << 13;
                r ^= r >> 7;
                r ^= r << 17;
                let x = if i < xs.len() {
                    xs[i]
                } else {
                    (r >> 11) as f64 / (1u64 << 53) as f64 * 14.0 - 5.0
                };
                let (d, e) = (mf.degree::<NoMath>(x), mf.eval::<NoMath>(x));
                assert!(d.to_bits() == e.to_bits(), "{mf:?} at {x}: {d} vs {e}");
            }
            // The vertices themselves.
            if let Some(pl) = mf.piecewise_linear() {
                for x in pl.xs {
                    assert_eq!(
                        mf.degree::<NoMath>(x).to_bits(),
                        mf.eval::<NoMath>(x).to_bits()
                    );
                }
            }
        }
    }

    /// The shape table agrees with `Mf`: each kind round-trips through its parameters (the
    /// unused ones repeating the last), its name finds it again, and exactly the shapes
    /// MATLAB lacks carry the `fuzzydrive_` prefix or fuzzylite's name.
    #[test]
    fn kind_table_agrees_with_mf() {
        let p = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(MfKind::ALL.len(), MfKind::Concave as usize + 1);
        for (i, kind) in MfKind::ALL.into_iter().enumerate() {
            assert_eq!(kind as usize, i, "ALL is in declaration order");
            let n = kind.arity();
            let mf = Mf::from_params(kind, p);
            assert_eq!(mf.kind(), kind);
            // (Without feature `discrete`, no code for Binary and Discrete.)
            let has_code =
                cfg!(feature = "discrete") || !matches!(kind, MfKind::Binary | MfKind::Discrete);
            assert_eq!(
                mf.is_piecewise_linear() && has_code,
                mf.piecewise_linear().is_some()
            );
            assert_eq!(mf.params()[..n], p[..n], "{kind:?}");
            assert!(mf.params()[n..].iter().all(|&x| x == p[n - 1]), "{kind:?}");
            assert_eq!(MfKind::from_matlab_name(kind.matlab_name()), Some(kind));
            let fuzzylites = matches!(
                kind,
                MfKind::Spike
                    | MfKind::Cosine
                    | MfKind::Concave
                    | MfKind::Binary
                    | MfKind::Discrete
            );
            let ours = kind.matlab_name().starts_with("fuzzydrive_");
            assert_eq!(kind.in_matlab(), !ours && !fuzzylites, "{kind:?}");
        }
        assert_eq!(MfKind::from_matlab_name("constant"), None);
    }

    /// Each kind's constructor name is the snake-case of its variant (`DiffSigmoid` is
    /// `Mf::diff_sigmoid`), as code generators write it.
    #[test]
    fn constructor_names_are_the_constructors() {
        extern crate std;
        use std::string::String;
        for kind in MfKind::ALL {
            let mut snake = String::new();
            for (i, ch) in std::format!("{kind:?}").chars().enumerate() {
                if ch.is_ascii_uppercase() && i > 0 {
                    snake.push('_');
                }
                snake.push(ch.to_ascii_lowercase());
            }
            assert_eq!(kind.constructor(), snake, "{kind:?}");
        }
        assert_eq!(MfKind::Gauss2.constructor(), "gauss2");
        assert_eq!(MfKind::LeftShoulder.constructor(), "left_shoulder");
    }

    /// Where each shape sits ([`crate::monotone::position`]) for parameters `[1, 2, 3, 4]`:
    /// the peak, the middle of a plateau, a centre or crossover, or where a shoulder or
    /// spline reaches 1.
    #[test]
    fn position_of_each_kind() {
        let want = [
            (MfKind::Triangle, 2.0),      // peak b
            (MfKind::Trapezoid, 2.5),     // middle of the plateau [b, c]
            (MfKind::LeftShoulder, 1.0),  // end of the plateau b
            (MfKind::RightShoulder, 2.0), // start of the plateau b
            (MfKind::Rectangle, 1.5),     // middle of [a, b]
            (MfKind::Singleton, 1.0),     // c
            (MfKind::Gauss, 2.0),         // centre c
            (MfKind::Gauss2, 3.0),        // middle of [c1, c2]
            (MfKind::Bell, 3.0),          // centre c
            (MfKind::Sigmoid, 2.0),       // crossover c
            (MfKind::DiffSigmoid, 3.0),   // middle of the crossovers c1, c2
            (MfKind::ProdSigmoid, 3.0),   // middle of the crossovers c1, c2
            (MfKind::Pi, 2.5),            // middle of the top [b, c]
            (MfKind::S, 2.0),             // top b
            (MfKind::Z, 1.0),             // top a
            (MfKind::Spike, 1.0),         // centre
            (MfKind::Cosine, 1.0),        // centre
            (MfKind::Concave, 2.0),       // end (where it reaches 1)
            (MfKind::Binary, 1.0),        // start
            (MfKind::Discrete, 1.0),      // its one point (1, 2) here
        ];
        assert_eq!(want.len(), MfKind::ALL.len());
        for (kind, x) in want {
            let mf = Mf::from_params(kind, [1.0, 2.0, 3.0, 4.0]);
            assert_eq!(crate::monotone::position(&mf), x, "{kind:?}");
        }
    }

    /// fuzzylite's `Binary` and `Discrete` (`binary.cpp`, `discrete.cpp`), at points worked
    /// out by hand: a point's own degree at its x (the first of a repeated x), the line
    /// between points, the end degrees beyond them.
    #[test]
    #[cfg(feature = "discrete")]
    fn fuzzylites_binary_and_discrete() {
        let up = Mf::binary(1.0, 5.0);
        assert_eq!((mu(up, 0.999), mu(up, 1.0), mu(up, 1e300)), (0.0, 1.0, 1.0));
        let down = Mf::binary(1.0, -5.0);
        assert_eq!(
            (mu(down, 1.001), mu(down, 1.0), mu(down, -1e300)),
            (0.0, 1.0, 1.0)
        );
        assert_eq!(
            (mu(Mf::binary(1.0, 1.0), 1.0), mu(up, f64::NAN)),
            (0.0, 0.0)
        );
        assert!(up.is_piecewise_linear());
        #[cfg(feature = "discrete")]
        {
            // Laundry's `high` with a jump at 2: 0.2 there, 0.5 just past it.
            let high = Mf::discrete([(1.0, 0.0), (2.0, 0.2), (2.0, 0.5), (4.0, 0.8), (6.0, 1.0)]);
            assert_eq!(mu(high, 0.0), 0.0);
            assert_eq!(mu(high, 1.5), 0.1);
            assert_eq!(mu(high, 2.0), 0.2);
            assert!((mu(high, 3.0) - 0.65).abs() < 1e-15);
            assert_eq!(
                (mu(high, 6.0), mu(high, 9.0), mu(high, f64::INFINITY)),
                (1.0, 1.0, 1.0)
            );
            assert_eq!(mu(high, f64::NEG_INFINITY), 0.0);
            assert_eq!(high.arity(), 10);
            assert_eq!(high.param(5), Some(0.5));
            assert_eq!(high.param(10), None);
            assert!(high.is_piecewise_linear());
            let one = Mf::discrete([(3.0, 0.25)]);
            assert_eq!(
                (mu(one, -1.0), mu(one, 3.0), mu(one, 9.0)),
                (0.25, 0.25, 0.25)
            );
            assert_eq!(Mf::try_discrete(&[1.0, 0.5, 2.0]), None);
            assert_eq!(Mf::try_discrete(&[]), None::<Mf<f64>>);
            assert_eq!(Mf::try_discrete(&[0.0; 18]), None);
        }
        #[cfg(not(feature = "discrete"))]
        assert_eq!(Mf::try_discrete(&[1.0, 0.5]), None);
    }

    /// Without a math backend every smooth shape is 0 everywhere: nothing is computed from
    /// `NoMath`'s placeholder zeros (which would make a sigmoid or a bell 1 everywhere, and
    /// `gauss2mf` 1 between its centres).
    #[test]
    fn smooth_shapes_are_zero_without_a_backend() {
        for kind in MfKind::ALL {
            let mf = Mf::from_params(kind, [1.0, 2.0, 3.0, 4.0]);
            for x in [0.0, 1.0, 2.5, 3.0, 10.0] {
                let y = mf.eval::<NoMath>(x);
                if mf.is_piecewise_linear() {
                    assert_eq!(y, mu(mf, x), "{kind:?} at {x}");
                } else {
                    assert_eq!(y, 0.0, "{kind:?} at {x}");
                }
            }
        }
    }

    /// (shape, x, expected) computed by hand from MATLAB's m-files.
    #[test]
    fn matlab_vectors() {
        let cases: &[(Mf<f64>, f64, f64)] = &[
            (Mf::triangle(0.0, 1.0, 2.0), 0.5, 0.5),
            (Mf::triangle(0.0, 1.0, 2.0), 1.0, 1.0),
            (Mf::triangle(0.0, 1.0, 2.0), 1.5, 0.5),
            (Mf::triangle(0.0, 1.0, 2.0), 2.0, 0.0),
            (Mf::triangle(0.0, 1.0, 2.0), -1.0, 0.0),
            // a == b: 1 at the vertical edge, 0 left of it.
            (Mf::triangle(0.0, 0.0, 2.0), 0.0, 1.0),
            (Mf::triangle(0.0, 0.0, 2.0), -1e-9, 0.0),
            (Mf::triangle(0.0, 0.0, 2.0), 1.0, 0.5),
            (Mf::triangle(0.0, 2.0, 2.0), 2.0, 1.0),
            (Mf::triangle(1.0, 1.0, 1.0), 1.0, 1.0),
            (Mf::trapezoid(0.0, 1.0, 2.0, 4.0), 0.5, 0.5),
            (Mf::trapezoid(0.0, 1.0, 2.0, 4.0), 1.5, 1.0),
            (Mf::trapezoid(0.0, 1.0, 2.0, 4.0), 3.0, 0.5),
            (Mf::trapezoid(0.0, 1.0, 2.0, 4.0), 4.0, 0.0),
            (Mf::trapezoid(0.0, 0.0, 2.0, 4.0), 0.0, 1.0),
            (Mf::trapezoid(0.0, 1.0, 4.0, 4.0), 4.0, 1.0),
            (Mf::left_shoulder(1.0, 3.0), -100.0, 1.0),
            (Mf::left_shoulder(1.0, 3.0), 2.0, 0.5),
            (Mf::right_shoulder(1.0, 3.0), 2.5, 0.75),
            (Mf::right_shoulder(1.0, 3.0), 100.0, 1.0),
            (Mf::rectangle(1.0, 2.0), 1.0, 1.0),
            (Mf::rectangle(1.0, 2.0), 2.0, 1.0),
            (Mf::rectangle(1.0, 2.0), 2.1, 0.0),
            (Mf::singleton(1.0), 1.0, 1.0),
            (Mf::singleton(1.0), 1.1, 0.0),
            (Mf::gauss(2.0, 5.0), 5.0, 1.0),
            (Mf::gauss(2.0, 5.0), 7.0, 0.606_530_659_712_633_4),
            (Mf::gauss(-2.0, 5.0), 3.0, 0.606_530_659_712_633_4),
            (Mf::gauss2(1.0, 3.0, 2.0, 5.0), 4.0, 1.0),
            (Mf::gauss2(1.0, 3.0, 2.0, 5.0), 2.0, 0.606_530_659_712_633_4),
            (Mf::gauss2(1.0, 3.0, 2.0, 5.0), 7.0, 0.606_530_659_712_633_4),
            // gauss2mf with c1 > c2: both Gaussians apply in between.
            (
                Mf::gauss2(1.0, 5.0, 1.0, 3.0),
                4.0,
                0.367_879_441_171_442_33,
            ),
            (Mf::bell(2.0, 4.0, 6.0), 6.0, 1.0),
            (Mf::bell(2.0, 4.0, 6.0), 8.0, 0.5),
            (Mf::bell(2.0, 1.0, 6.0), 10.0, 0.2),
            (Mf::bell(2.0, 0.0, 6.0), 6.0, 0.5),
            (Mf::bell(2.0, 0.0, 6.0), 7.0, 0.5),
            (Mf::bell(2.0, -1.0, 6.0), 6.0, 0.0),
            // b < 0 away from c: 1/(1 + |4/2|^-2) = 1/(1 + 1/4).
            (Mf::bell(2.0, -1.0, 6.0), 10.0, 0.8),
            (Mf::sigmoid(2.0, 4.0), 4.0, 0.5),
            (Mf::sigmoid(2.0, 4.0), 5.0, 0.880_797_077_977_882_3),
            (
                Mf::diff_sigmoid(5.0, 2.0, 5.0, 7.0),
                4.5,
                0.999_992_546_721_431_7,
            ),
            (
                Mf::prod_sigmoid(2.0, 3.0, -5.0, 8.0),
                3.0,
                0.499_999_999_993_056,
            ),
            (Mf::s(1.0, 8.0), 1.0, 0.0),
            (Mf::s(1.0, 8.0), 2.75, 0.125),
            (Mf::s(1.0, 8.0), 4.5, 0.5),
            (Mf::s(1.0, 8.0), 6.25, 0.875),
            (Mf::s(1.0, 8.0), 8.0, 1.0),
            (Mf::s(3.0, 3.0), 2.9, 0.0),
            (Mf::s(3.0, 3.0), 3.0, 1.0),
            (Mf::s(5.0, 1.0), 3.0, 1.0),
            (Mf::s(5.0, 1.0), 2.9, 0.0),
            (Mf::z(1.0, 8.0), 2.75, 0.875),
            (Mf::z(1.0, 8.0), 6.25, 0.125),
            (Mf::z(3.0, 3.0), 3.0, 1.0),
            (Mf::z(3.0, 3.0), 3.1, 0.0),
            (Mf::pi(1.0, 4.0, 5.0, 10.0), 4.5, 1.0),
            (Mf::pi(1.0, 4.0, 5.0, 10.0), 2.5, 0.5),
            (Mf::pi(1.0, 4.0, 5.0, 10.0), 7.5, 0.5),
        ];
        for &(mf, x, want) in cases {
            let got = mu(mf, x);
            assert!(
                (got - want).abs() <= 1e-12,
                "{mf:?} at {x}: got {got}, want {want}"
            );
        }
    }

    /// `gbellmf` with b < 0 is 0 at its centre (MATLAB's 1/(1 + 0^(2b)) = 1/(1 + ∞)). In
    /// `Q16` the ∞ saturates (1/(1 + 32768) would be 2⁻¹⁵): only the special case gives 0.
    #[cfg(feature = "fixed")]
    #[test]
    fn q16_bell_with_a_negative_exponent_is_zero_at_its_centre() {
        use crate::Q16;
        let q = Q16::from_f64;
        let bell = |b| Mf::bell(q(2.0), q(b), q(6.0));
        assert_eq!(bell(-1.0).eval::<Libm>(q(6.0)), Q16::ZERO);
        assert_eq!(bell(-1.0).eval::<Libm>(q(10.0)), q(0.8));
        assert_eq!(bell(0.0).eval::<Libm>(q(6.0)), q(0.5));
    }

    #[test]
    fn non_finite_inputs() {
        let shapes = [
            Mf::triangle(0.0, 1.0, 2.0),
            Mf::trapezoid(0.0, 1.0, 2.0, 3.0),
            Mf::left_shoulder(0.0, 1.0),
            Mf::right_shoulder(0.0, 1.0),
            Mf::gauss(1.0, 0.0),
            Mf::bell(1.0, 2.0, 0.0),
            Mf::sigmoid(1.0, 0.0),
            Mf::s(0.0, 1.0),
            Mf::pi(0.0, 1.0, 2.0, 3.0),
        ];
        for mf in shapes {
            assert_eq!(mu(mf, f64::NAN), 0.0, "{mf:?}");
            for x in [f64::INFINITY, f64::NEG_INFINITY] {
                let y = mu(mf, x);
                assert!((0.0..=1.0).contains(&y), "{mf:?} at {x}: {y}");
            }
        }
        assert_eq!(mu(Mf::left_shoulder(0.0, 1.0), f64::NEG_INFINITY), 1.0);
        assert_eq!(mu(Mf::right_shoulder(0.0, 1.0), f64::INFINITY), 1.0);
        assert_eq!(mu(Mf::sigmoid(1.0, 0.0), f64::INFINITY), 1.0);
    }

    /// A `Discrete` term's points: counts, the point past the last, what a deserialized value
    /// may claim, and the flat constructor's refusals.
    #[test]
    #[cfg(feature = "discrete")]
    fn points_of_a_discrete_term() {
        let Some(Mf::Discrete(p)) = Mf::try_discrete(&[0.0, 1.0, 2.0, 0.5, 3.0, 0.0]) else {
            panic!("Discrete")
        };
        assert_eq!((p.len(), p.claimed(), p.is_empty()), (3, 3, false));
        assert_eq!(
            (p.get(2), p.get(3), p.get(99)),
            (Some((3.0, 0.0)), None, None)
        );
        // Past the last point, its y fills the room; the `const` constructor makes the same.
        assert!(p.xy[6..].iter().all(|&v| v == 0.0));
        assert_eq!(
            Mf::discrete([(0.0, 1.0), (2.0, 0.5), (3.0, 0.0)]),
            Mf::Discrete(p)
        );
        let eight: [(f64, f64); 8] = core::array::from_fn(|i| (i as f64, 0.1 * i as f64));
        let flat: [f64; 16] = core::array::from_fn(|i| {
            eight[i / 2].0 * ((i + 1) % 2) as f64 + eight[i / 2].1 * (i % 2) as f64
        });
        assert_eq!(Mf::discrete(eight), Mf::try_discrete(&flat).unwrap());
        assert_eq!(
            Mf::discrete([(1.0, 0.25)]),
            Mf::try_discrete(&[1.0, 0.25]).unwrap()
        );
        let full = Points::from_flat(&[0.0; 16], DISCRETE_POINTS).unwrap();
        assert_eq!(
            (full.len(), full.get(7), full.get(8)),
            (8, Some((0.0, 0.0)), None)
        );
        // Claimed counts beyond the room (a deserialized value): clamped for reading,
        // refused by the checks; none: empty.
        let claims = Points { n: 9, ..full };
        assert_eq!((claims.len(), claims.claimed()), (8, 9));
        let none = Points { n: 0, ..full };
        assert!(none.is_empty());
        assert_eq!(none.get(0), None);
        // Too few numbers for the count, no points, too many.
        assert_eq!(Points::from_flat(&[1.0, 2.0, 3.0], 2), None);
        assert!(Points::from_flat(&[1.0, 2.0, 3.0, 4.0], 2).is_some());
        assert_eq!(Points::from_flat(&[1.0, 2.0], 0), None);
        assert_eq!(Points::from_flat(&[0.0; 18], 9), None);
        assert_eq!((larger(3, 5), larger(5, 3), larger(4, 4)), (5, 5, 4));
    }

    /// Where a `Discrete` term sits (`monotone::position`): the middle of its first to its
    /// last point at its highest degree.
    #[test]
    #[cfg(feature = "discrete")]
    fn position_of_a_discrete_term() {
        let at = |xy: &[f64]| crate::monotone::position(&Mf::try_discrete(xy).unwrap());
        assert_eq!(at(&[0.0, 0.2, 1.0, 0.5, 2.0, 0.5, 4.0, 0.1]), 1.5);
        assert_eq!(at(&[0.0, 0.9, 1.0, 0.5, 5.0, 0.9]), 2.5);
        assert_eq!(at(&[0.0, 0.1, 1.0, 0.3, 6.0, 0.7]), 6.0);
        assert_eq!(at(&[3.0, 0.0]), 3.0);
        assert_eq!(at(&[0.0, 0.0, 2.0, 0.0]), 1.0);
        assert_eq!(at(&[2.0, 1.0, 4.0, 0.0, 8.0, 0.0]), 2.0);
    }

    /// The vertices the exact centroid integrates are the shape: interpolated, they give
    /// the degree everywhere but at a jump.
    #[test]
    fn piecewise_linear_is_the_shape() {
        let all = [
            Mf::triangle(1.0, 2.0, 4.0),
            Mf::trapezoid(0.0, 1.0, 3.0, 5.0),
            Mf::left_shoulder(1.0, 3.0),
            Mf::right_shoulder(2.0, 4.0),
            Mf::rectangle(1.0, 2.5),
            // (With feature `discrete`.)
            Mf::binary(2.0, 3.0),
            Mf::binary(2.0, -1.0),
            Mf::binary(2.0, 2.0),
            Mf::from_params(MfKind::Discrete, [1.5, 0.5, 0.0, 0.0]),
        ];
        let shapes = &all[..if cfg!(feature = "discrete") { 9 } else { 5 }];
        #[cfg(feature = "discrete")]
        let more = [Mf::try_discrete(&[0.5, 0.2, 1.0, 1.0, 1.0, 0.4, 3.0, 0.8, 4.5, 0.0]).unwrap()];
        #[cfg(not(feature = "discrete"))]
        let more: [Mf<f64>; 0] = [];
        for &mf in shapes.iter().chain(&more) {
            let pl = mf.piecewise_linear().expect("piecewise linear");
            let (xs, ys) = (&pl.xs[..pl.n], &pl.ys[..pl.n]);
            for k in 0..=60 {
                let x = -0.95 + f64::from(k) * 0.1;
                if xs.iter().any(|&v| (v - x).abs() < 1e-9) {
                    continue;
                }
                let y = match xs.iter().position(|&v| v > x) {
                    None => ys[pl.n - 1],
                    Some(0) => ys[0],
                    Some(j) => {
                        let t = (x - xs[j - 1]) / (xs[j] - xs[j - 1]);
                        ys[j - 1] + t * (ys[j] - ys[j - 1])
                    }
                };
                assert!((y - mu(mf, x)).abs() < 1e-12, "{mf:?} at {x}: {y}");
            }
        }
    }
}
