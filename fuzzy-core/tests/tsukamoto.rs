//! Tsukamoto inference (`Crisp::Tsukamoto`): every monotonic shape's inverse is an inverse;
//! engines read from FLL (`WeightedAverage Tsukamoto` or `Automatic` over shapes) and from
//! fuzzylite's `.fis` (`Type='tsukamoto'`), written back in both formats, in `f64` and `Q16`;
//! the errors.
#![expect(clippy::float_cmp, reason = "the same engine gives the same bits")]

use fuzzy_core::fis::{Fis, FisEngine, FisErrorKind, Format};
use fuzzy_core::{Crisp, DefaultMath, ErrorKind, Math, Mf, NoMath};

type F = Fis<f64, 1, 2, 4, 4>;

/// How closely a shape's degree at its inverse gives the strength back: to rounding with
/// `libm`; with `micromath` alone (`exp`, `ln`, `sqrt` approximate to about 1e-3 relative) the
/// sigmoid's comes back within 2.9e-2 and the S and Z shapes' within 8.7e-4 (measured).
const ROUND_TRIP: f64 = if cfg!(feature = "libm") { 1e-12 } else { 5e-2 };

/// Every monotonic shape, rising and falling.
fn shapes() -> [Mf<f64>; 9] {
    [
        Mf::right_shoulder(0.2, 0.7),
        Mf::left_shoulder(0.3, 0.9),
        Mf::sigmoid(12.0, 0.5),
        Mf::sigmoid(-8.0, 0.4),
        Mf::s(0.1, 0.8),
        Mf::z(0.2, 0.9),
        Mf::concave(0.4, 0.9),
        Mf::concave(0.6, 0.1),
        Mf::right_shoulder(0.0, 1.0),
    ]
}

#[test]
fn each_inverse_is_an_inverse() {
    if !<DefaultMath as Math<f64>>::AVAILABLE {
        return;
    }
    for mf in shapes() {
        assert!(mf.is_monotonic());
        for k in 1..=99 {
            let w = f64::from(k) / 100.0;
            let x = mf.tsukamoto::<DefaultMath>(w, 0.0, 1.0);
            let back = mf.eval::<DefaultMath>(x);
            assert!(
                (back - w).abs() < ROUND_TRIP,
                "{mf:?}: μ({x}) = {back}, not {w}"
            );
        }
        // At 1 the point where the shape reaches 1 (for a sigmoid, which never does, the
        // range end it tends to); never infinite.
        let top = mf.tsukamoto::<DefaultMath>(1.0, 0.0, 1.0);
        assert!(top.is_finite(), "{mf:?}");
        if !matches!(mf, Mf::Sigmoid { .. }) {
            assert!(
                (mf.eval::<DefaultMath>(top) - 1.0).abs() < ROUND_TRIP,
                "{mf:?}: {top}"
            );
        }
        // Out of [0, 1] (never a strength): clamped, finite.
        for w in [0.0, -1.0, 2.0, f64::NAN] {
            assert!(
                mf.tsukamoto::<DefaultMath>(w, 0.0, 1.0).is_finite(),
                "{mf:?} at {w}"
            );
        }
    }
    assert_eq!(
        Mf::sigmoid(12.0, 0.5).tsukamoto::<DefaultMath>(1.0, -3.0, 4.0),
        4.0
    );
    assert_eq!(
        Mf::sigmoid(-12.0, 0.5).tsukamoto::<DefaultMath>(1.0, -3.0, 4.0),
        -3.0
    );
    assert!(!Mf::triangle(0.0, 0.5, 1.0).is_monotonic());
}

/// Input `x` in [0, 1] with `lo` (μ = 1 − x) and `hi` (μ = x). Output `y` has `up` (rising
/// `SHAPE_UP`) and `down` (falling `SHAPE_DOWN`); `hi → up`, `lo → down`.
fn fll(up: &str, down: &str, kind: &str) -> String {
    format!(
        "Engine: t
InputVariable: x
  range: 0.000 1.000
  term: lo Triangle -1.000 0.000 1.000
  term: hi Triangle 0.000 1.000 2.000
OutputVariable: y
  range: 0.000 1.000
  defuzzifier: WeightedAverage{kind}
  default: nan
  term: up {up}
  term: down {down}
OutputVariable: z
  range: 0.000 1.000
  defuzzifier: WeightedAverage{kind}
  default: nan
  term: up Ramp 0.000 1.000
  term: down Ramp 1.000 0.000
RuleBlock: 
  conjunction: Minimum
  disjunction: Maximum
  implication: none
  activation: General
  rule: if x is hi then y is up and z is up
  rule: if x is lo then y is down and z is down
"
    )
}

#[test]
fn a_tsukamoto_engine_weighs_the_inverses() {
    // Ramps: z₁ = x (rising, strength x), z₂ = x (falling, strength 1 − x): y = x.
    for kind in ["", " Automatic", " Tsukamoto"] {
        let f = F::parse_fll(&fll("Ramp 0.000 1.000", "Ramp 1.000 0.000", kind)).unwrap();
        for k in 0..=10 {
            let x = f64::from(k) / 10.0;
            let [y, z] = f.eval(&[x]);
            assert!(
                (y - x).abs() < 1e-12 && (z - x).abs() < 1e-12,
                "{kind} at {x}: {y} {z}"
            );
        }
    }
    // Other shapes: the weighted average of the inverses, by hand.
    if !<DefaultMath as Math<f64>>::AVAILABLE {
        return;
    }
    let (up, down) = (Mf::s(0.1, 0.8), Mf::sigmoid(-8.0, 0.4));
    let f = F::parse_fll(&fll("SShape 0.100 0.800", "Sigmoid 0.400 -8.000", "")).unwrap();
    for x in [0.1, 0.25, 0.5, 0.9] {
        let (w1, w2) = (x, 1.0 - x);
        let z1 = up.tsukamoto::<DefaultMath>(w1, 0.0, 1.0);
        let z2 = down.tsukamoto::<DefaultMath>(w2, 0.0, 1.0);
        let want = (w1 * z1 + w2 * z2) / (w1 + w2);
        assert!((f.eval(&[x])[0] - want).abs() < 1e-12, "at {x}");
    }
}

#[test]
fn both_formats_read_and_write_it() {
    if !<DefaultMath as Math<f64>>::AVAILABLE {
        return;
    }
    let f = F::parse_fll(&fll("Concave 0.400 0.900", "ZShape 0.200 0.900", "")).unwrap();
    let FisEngine::Sugeno(s) = &f.engine else {
        panic!("a weighted-average engine")
    };
    assert_eq!(
        s.outputs()[0].terms()[0].f,
        Crisp::Tsukamoto(Mf::concave(0.4, 0.9))
    );
    for format in [Format::Fis, Format::Fll] {
        let mut text = String::new();
        f.write_as(format, &mut text).unwrap();
        let g = match format {
            Format::Fis => {
                assert!(text.contains("Type='tsukamoto'"), "{text}");
                F::parse(&text)
            }
            Format::Fll => {
                assert!(text.contains("WeightedAverage Tsukamoto"), "{text}");
                F::parse_fll(&text)
            }
            Format::Fcl => unreachable!("FCL is not written"),
        }
        .unwrap_or_else(|e| panic!("{format:?}: {e}\n{text}"));
        for k in 0..=10 {
            let x = [f64::from(k) / 10.0];
            assert_eq!(f.eval(&x), g.eval(&x), "{format:?}\n{text}");
        }
    }
    // fuzzylite 4 wrote Tsukamoto systems as `Type='sugeno'` with shapes: read the same.
    let mut text = String::new();
    f.write_as(Format::Fis, &mut text).unwrap();
    let old = F::parse(&text.replace("Type='tsukamoto'", "Type='sugeno'")).unwrap();
    assert_eq!(old.eval(&[0.3]), f.eval(&[0.3]));
}

#[test]
fn errors_name_the_term() {
    let config = |text: &str| match F::parse_fll(text) {
        Err(e) => match e.kind {
            FisErrorKind::Config(c) => c.kind,
            k => panic!("{k:?}"),
        },
        Ok(_) => panic!("should fail"),
    };
    assert_eq!(
        config(&fll("Triangle 0 0.5 1", "Ramp 1.000 0.000", "")),
        ErrorKind::NotMonotonic
    );
    assert_eq!(
        config(&fll("Sigmoid 0.5 0", "Ramp 1.000 0.000", "")),
        ErrorKind::ZeroWidth
    );
    // A sigmoid's, S's or Z's inverse needs the math backend; a ramp's and concave's do not.
    let e = Fis::<f64, 1, 2, 4, 4, NoMath>::parse_fll(&fll("SShape 0 1", "Ramp 1 0", ""));
    assert!(
        matches!(e, Err(e) if matches!(e.kind, FisErrorKind::Config(c) if c.kind == ErrorKind::NeedsMathBackend))
    );
    assert!(
        Fis::<f64, 1, 2, 4, 4, NoMath>::parse_fll(&fll("Concave 0.4 0.9", "Ramp 1 0", "")).is_ok()
    );
    // One kind per output, and the kind named must fit the terms.
    let mixed =
        fll("Ramp 0 1", "Ramp 1 0", "").replace("term: down Ramp 1 0", "term: down Constant 0.5");
    assert!(matches!(
        F::parse_fll(&mixed).unwrap_err().kind,
        FisErrorKind::Unsupported(_)
    ));
    let named = fll("Ramp 0 1", "Ramp 1 0", " TakagiSugeno");
    assert!(matches!(
        F::parse_fll(&named).unwrap_err().kind,
        FisErrorKind::Unsupported(_)
    ));
}

#[cfg(feature = "fixed")]
#[test]
fn q16_agrees_with_f64() {
    use fuzzy_core::{Q16, Sugeno};
    if !<DefaultMath as Math<f64>>::AVAILABLE {
        return;
    }
    let f = F::parse_fll(&fll("Sigmoid 0.500 12.000", "Concave 0.600 0.100", "")).unwrap();
    let FisEngine::Sugeno(s) = &f.engine else {
        panic!("a weighted-average engine")
    };
    let q = Sugeno::<Q16, 1, 2, 4, 4, _, DefaultMath>::try_quantize(s).unwrap();
    for k in 0..=20 {
        let x = f64::from(k) / 20.0;
        let a = f.eval(&[x]);
        let b = q.eval(&[Q16::from_f64(x)]).map(Q16::to_f64);
        for (a, b) in a.iter().zip(b) {
            assert!((a - b).abs() < 2e-3, "at {x}: {a} in f64, {b} in Q16");
        }
    }
}
