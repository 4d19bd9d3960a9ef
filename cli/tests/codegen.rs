//! `fuzzydrive codegen` output compiles, and the generated `const` controllers give exactly
//! the outputs of the parsed models.
//!
//! One scratch crate (under Cargo's per-test temp folder, with its own target folder) holds
//! the generated code of the fixtures and, when `shared/conformance/matlab` is beside the
//! checkout, of all 27 MATLAB conformance engines; it is built and run once with
//! `cargo run --offline`, fed input rows on stdin, and its outputs are compared bit for bit.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use fuzzy_core::NoFire;
use fuzzydrive_cli::codegen::{MathBackend, generate};
use fuzzydrive_cli::model::{MAX_INPUTS, Policy, parse_text, with_policy};

struct Case {
    ident: String,
    f32: bool,
    n_in: usize,
    n_out: usize,
    rows: Vec<Vec<f64>>,
    /// The parsed model's outputs per row, as `{:?}` strings (`None`: only run, for a math
    /// backend other than the parsed model's).
    want: Option<Vec<String>>,
}

/// How a case is generated: policies, math backend and whether its rows go past the ranges.
#[derive(Clone, Default)]
struct Variant {
    policy: Policy,
    math: Option<MathBackend>,
    beyond: bool,
}

fn fixtures() -> Vec<PathBuf> {
    let mut v = vec![
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/features_mamdani.fis"),
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/features_sugeno.fis"),
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/feet_in_range.fis"),
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/norms_mamdani.fis"),
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/hedges_floor.fll"),
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/tsukamoto.fll"),
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/discrete_binary.fll"),
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/chained.fll"),
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/function.fll"),
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/activation.fll"),
    ];
    let shared = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/conformance/matlab");
    match std::fs::read_dir(&shared) {
        Ok(dir) => {
            let mut fis: Vec<PathBuf> = dir
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "fis"))
                .collect();
            fis.sort();
            v.extend(fis);
        }
        Err(_) => println!(
            "conformance engines SKIPPED: {} not found; only the repository's fixtures are compiled",
            shared.display()
        ),
    }
    v
}

/// A small grid over the input ranges (3 points per input, at most 81 rows); with `beyond`,
/// half a range past each end and one point inside.
fn grid(ranges: &[(f64, f64)], beyond: bool) -> Vec<Vec<f64>> {
    let (first, step) = if beyond { (-0.5, 0.8) } else { (0.1, 0.4) };
    let per = 3usize;
    let total = per.pow(ranges.len() as u32).min(81);
    (0..total)
        .map(|mut k| {
            ranges
                .iter()
                .map(|&(lo, hi)| {
                    let i = k % per;
                    k /= per;
                    lo + (hi - lo) * (first + step * i as f64)
                })
                .collect()
        })
        .collect()
}

fn case<T>(text: &str, ident: &str, source: &str, variant: Variant, out: &mut String) -> Case
where
    T: fuzzy_core::fis::FisReal + 'static + Into<f64>,
    fuzzy_core::DefaultMath: fuzzy_core::Math<T>,
    f64: Conv<T>,
{
    let model = with_policy(
        parse_text::<T>(text, source).expect("parse"),
        &variant.policy,
    )
    .expect("policy");
    out.push_str(
        &generate(
            &*model,
            ident,
            source,
            variant.math,
            fuzzydrive_cli::codegen::FUZZY_CORE,
        )
        .expect("generate"),
    );
    out.push('\n');
    let ranges: Vec<(f64, f64)> = model
        .inputs()
        .iter()
        .map(|v| (v.range().0.into(), v.range().1.into()))
        .collect();
    let rows = grid(&ranges, variant.beyond);
    let n_out = model.n_outputs();
    let want = rows
        .iter()
        .map(|r| {
            let mut x = [T::ZERO; MAX_INPUTS];
            for (d, s) in x.iter_mut().zip(r) {
                *d = s.conv();
            }
            let y = model.eval(&x);
            y[..n_out]
                .iter()
                .map(|v| format!("{v:?}"))
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect();
    Case {
        ident: ident.into(),
        f32: std::any::TypeId::of::<T>() == std::any::TypeId::of::<f32>(),
        n_in: ranges.len(),
        n_out,
        rows,
        want: (variant.math != Some(MathBackend::Micromath)).then_some(want),
    }
}

/// `f64` to the model's number type.
trait Conv<T> {
    fn conv(&self) -> T;
}
impl Conv<f64> for f64 {
    fn conv(&self) -> f64 {
        *self
    }
}
impl Conv<f32> for f64 {
    fn conv(&self) -> f32 {
        *self as f32
    }
}

#[test]
fn generated_controllers_compile_and_match() {
    let mut generated = String::new();
    let mut cases = Vec::new();
    for (k, path) in fixtures().iter().enumerate() {
        let text = std::fs::read_to_string(path).expect("read");
        let source = path.file_name().unwrap().to_string_lossy().to_string();
        let plain = Variant::default();
        cases.push(case::<f64>(
            &text,
            &format!("C{k}"),
            &source,
            plain.clone(),
            &mut generated,
        ));
        // The f32 variant of the first few (the number type is a flag of the generator).
        if k < 4 {
            cases.push(case::<f32>(
                &text,
                &format!("C{k}_F32"),
                &source,
                plain.clone(),
                &mut generated,
            ));
        }
        // The fixtures with clamped inputs and each no-fire policy, on rows past the ranges
        // (`hold` is the midpoint in a stateless `eval`), and with each math backend that
        // fits.
        if k < 3 {
            let no_fires = [
                vec![],
                vec![NoFire::Value(-0.25)],
                vec![NoFire::Hold],
                vec![NoFire::Value(0.75), NoFire::Midpoint],
            ];
            for (v, no_fire) in no_fires.into_iter().enumerate() {
                for clamp in [false, true] {
                    let policy = Policy {
                        clamp,
                        no_fire: no_fire.clone(),
                    };
                    let variant = Variant {
                        policy,
                        beyond: true,
                        ..plain.clone()
                    };
                    cases.push(case::<f64>(
                        &text,
                        &format!("C{k}_P{v}{}", u8::from(clamp)),
                        &source,
                        variant,
                        &mut generated,
                    ));
                }
            }
            for (name, math) in [
                ("LIBM", MathBackend::Libm),
                ("MICRO", MathBackend::Micromath),
            ] {
                let variant = Variant {
                    math: Some(math),
                    ..plain.clone()
                };
                cases.push(case::<f32>(
                    &text,
                    &format!("C{k}_{name}"),
                    &source,
                    variant,
                    &mut generated,
                ));
            }
        }
    }

    // main.rs: reads "case x1 x2 ..." lines, prints the outputs with {:?}.
    let mut main = String::from(
        "#![allow(clippy::all)]\nmod generated {\n    include!(\"generated.rs\");\n}\n\nfn main() {\n    use std::io::BufRead;\n    for line in std::io::stdin().lock().lines() {\n        let line = line.unwrap();\n        let mut it = line.split_whitespace();\n        let k: usize = it.next().unwrap().parse().unwrap();\n        let x: Vec<f64> = it.map(|t| t.parse().unwrap()).collect();\n        let out: Vec<String> = match k {\n",
    );
    for (k, c) in cases.iter().enumerate() {
        let (ty, cast) = if c.f32 {
            ("f32", " as f32")
        } else {
            ("f64", "")
        };
        let args: Vec<String> = (0..c.n_in).map(|i| format!("x[{i}]{cast}")).collect();
        let _ = writeln!(
            main,
            "            {k} => {{ let y: [{ty}; {}] = generated::{}.eval(&[{}]); y.iter().map(|v| format!(\"{{v:?}}\")).collect() }}",
            c.n_out,
            c.ident,
            args.join(", ")
        );
    }
    main.push_str("            _ => unreachable!(),\n        };\n        println!(\"{}\", out.join(\" \"));\n    }\n}\n");

    let tmp = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let dir = tmp.join("codegen-check");
    std::fs::create_dir_all(dir.join("src")).unwrap();
    // Resolved afresh each run: offline, cargo picks the versions downloaded (those of the
    // workspace's lock file, after `cargo fetch`), where a lock file left by an earlier run
    // may name one that is not.
    let _ = std::fs::remove_file(dir.join("Cargo.lock"));
    let core = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../fuzzy-core")
        .canonicalize()
        .unwrap();
    std::fs::write(
        dir.join("Cargo.toml"),
        format!(
            "[package]\nname = \"codegen-check\"\nversion = \"0.0.0\"\nedition = \"2024\"\npublish = false\n\n[dependencies]\nfuzzy-core = {{ path = {:?}, features = [\"micromath\", \"hedges\", \"discrete\", \"chained\", \"function\", \"activation\"] }}\n\n[workspace]\n",
            core.display().to_string()
        ),
    )
    .unwrap();
    std::fs::write(dir.join("src/generated.rs"), &generated).unwrap();
    std::fs::write(dir.join("src/main.rs"), &main).unwrap();

    let mut stdin = String::new();
    for (k, c) in cases.iter().enumerate() {
        for r in &c.rows {
            let xs: Vec<String> = r.iter().map(|v| format!("{v:?}")).collect();
            let _ = writeln!(stdin, "{k} {}", xs.join(" "));
        }
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut child = Command::new(cargo)
        .args(["run", "--quiet", "--offline", "--manifest-path"])
        .arg(dir.join("Cargo.toml"))
        .env("CARGO_TARGET_DIR", tmp.join("codegen-target"))
        .env_remove("RUSTFLAGS")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start cargo");
    child
        .stdin
        .take()
        .unwrap()
        .write_all(stdin.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "generated code failed to build or run (see {}):\n{}",
        dir.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    let got = String::from_utf8(out.stdout).unwrap();
    let mut lines = got.lines();
    let mut rows = 0;
    for c in &cases {
        for (k, r) in c.rows.iter().enumerate() {
            let line = lines.next().expect("a line per row");
            match &c.want {
                Some(want) => assert_eq!(line, want[k], "{} at {r:?}", c.ident),
                None => assert!(
                    line.split(' ')
                        .all(|v| v.parse::<f64>().is_ok_and(f64::is_finite)),
                    "{} at {r:?}: {line}",
                    c.ident
                ),
            }
            rows += 1;
        }
    }
    assert_eq!(lines.next(), None);
    println!(
        "{} generated controllers, {rows} rows: identical outputs",
        cases.len()
    );
}
