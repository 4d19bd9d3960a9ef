//! The `fuzzydrive` binary, run as a user runs it: `eval`, `surface` and `check` on the
//! fixtures and on files written here, compared with the library; bad files, bad rows and bad
//! arguments give a message on stderr and a non-zero status, never a panic.

use std::ffi::OsStr;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};

use fuzzydrive_cli::DefuzzChoice;
use fuzzydrive_cli::model::{self, MAX_INPUTS, Model};

// ---------------------------------------------------------------------------------------
// Helpers.

struct Run {
    status: ExitStatus,
    stdout: String,
    stderr: String,
}

/// Runs the binary with `args`, feeding `stdin`.
fn run<S: AsRef<OsStr>>(args: &[S], stdin: &[u8]) -> Run {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fuzzydrive"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start fuzzydrive");
    let mut input = child.stdin.take().expect("stdin");
    let data = stdin.to_vec();
    // A separate thread, so that a full stdout pipe cannot block the write; the child may
    // exit before reading everything (a bad row), so write errors are expected.
    let writer = std::thread::spawn(move || {
        let _ = input.write_all(&data);
    });
    let out = child.wait_with_output().expect("wait for fuzzydrive");
    writer.join().expect("stdin writer");
    Run {
        status: out.status,
        stdout: String::from_utf8(out.stdout).expect("stdout is UTF-8"),
        stderr: String::from_utf8(out.stderr).expect("stderr is UTF-8"),
    }
}

/// The run succeeded and wrote nothing alarming on stderr.
#[track_caller]
fn assert_ok(r: &Run) {
    assert!(
        r.status.success(),
        "status {:?}, stderr:\n{}",
        r.status,
        r.stderr
    );
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
}

/// The run failed with status 1 and one `fuzzydrive: …` message on stderr containing
/// every one of `needles`; no panic.
#[track_caller]
fn assert_fails(r: &Run, needles: &[&str]) {
    assert_eq!(
        r.status.code(),
        Some(1),
        "stdout:\n{}\nstderr:\n{}",
        r.stdout,
        r.stderr
    );
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
    assert!(r.stderr.starts_with("fuzzydrive: "), "{}", r.stderr);
    assert_eq!(
        r.stderr.lines().count(),
        1,
        "one line of message:\n{}",
        r.stderr
    );
    for n in needles {
        assert!(r.stderr.contains(n), "{n:?} not in stderr:\n{}", r.stderr);
    }
}

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(name)
}

/// A fresh folder under the system's temp folder, removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> Self {
        let dir =
            std::env::temp_dir().join(format!("fuzzydrive-cli-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("create temp dir");
        Self(dir)
    }

    /// Writes `contents` to `name` in the folder and returns its path.
    fn file(&self, name: &str, contents: impl AsRef<[u8]>) -> PathBuf {
        let p = self.0.join(name);
        std::fs::write(&p, contents).expect("write temp file");
        p
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The model the library reads from `path`, with defuzzifier `choice`.
fn library(path: &Path, choice: DefuzzChoice) -> Box<Model> {
    model::with_defuzz(model::load::<f64>(path).unwrap(), choice).unwrap()
}

/// `per` points per input over every input range (ends included), as rows.
fn grid(m: &Model, per: usize) -> Vec<Vec<f64>> {
    let ranges: Vec<(f64, f64)> = m.inputs().iter().map(|v| v.range()).collect();
    let total = per.pow(ranges.len() as u32);
    (0..total)
        .map(|mut k| {
            ranges
                .iter()
                .map(|&(lo, hi)| {
                    let i = k % per;
                    k /= per;
                    lo + (hi - lo) * (i as f64 / (per - 1) as f64)
                })
                .collect()
        })
        .collect()
}

/// Rows as stdin text, with separators that vary from row to row (blank, comma, tab, comma
/// and blanks, padding) and a blank line now and then. Values are written in shortest
/// round-trip form, so the binary reads exactly these numbers.
fn rows_text(rows: &[Vec<f64>]) -> String {
    let seps = [" ", ",", "\t", ", ", "  ,  "];
    let mut s = String::new();
    for (r, row) in rows.iter().enumerate() {
        if r % 7 == 3 {
            s.push('\n');
        }
        if r % 5 == 1 {
            s.push_str("  ");
        }
        let vals: Vec<String> = row.iter().map(|v| format!("{v:?}")).collect();
        s.push_str(&vals.join(seps[r % seps.len()]));
        if r % 4 == 2 {
            s.push(' ');
        }
        s.push('\n');
    }
    s
}

/// Checks that `stdout` has one line per row with the library's outputs, bit for bit.
#[track_caller]
fn assert_outputs(stdout: &str, m: &Model, rows: &[Vec<f64>]) {
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), rows.len(), "{stdout}");
    for (line, row) in lines.iter().zip(rows) {
        let mut x = [0.0; MAX_INPUTS];
        x[..row.len()].copy_from_slice(row);
        let want = m.eval(&x);
        let got: Vec<&str> = line.split(' ').collect();
        assert_eq!(
            got.len(),
            m.n_outputs(),
            "{line:?}: outputs separated by single spaces"
        );
        for (o, tok) in got.iter().enumerate() {
            let v: f64 = tok
                .parse()
                .unwrap_or_else(|_| panic!("{tok:?} in {line:?} is not a number"));
            assert_eq!(
                v.to_bits(),
                want[o].to_bits(),
                "row {row:?}, output {o}: printed {tok}, library {:?}",
                want[o]
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// Files written by the tests.

const HEADER: &str = "Type='mamdani'\nVersion=2.0\nAndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='centroid'\n";

/// A Mamdani system with piecewise-linear output sets (so `--exact` applies).
fn centroid_fis() -> String {
    format!(
        "[System]\nName='tipper'\n{HEADER}NumInputs=2\nNumOutputs=1\nNumRules=3\n\n\
         [Input1]\nName='service'\nRange=[0 10]\nNumMFs=3\nMF1='poor':'trimf',[0 0 5]\n\
         MF2='good':'trimf',[0 5 10]\nMF3='excellent':'trimf',[5 10 10]\n\n\
         [Input2]\nName='food'\nRange=[0 10]\nNumMFs=2\nMF1='rancid':'trapmf',[0 0 1 3]\n\
         MF2='delicious':'trapmf',[7 9 10 10]\n\n\
         [Output1]\nName='tip'\nRange=[0 30]\nNumMFs=3\nMF1='cheap':'trimf',[0 5 10]\n\
         MF2='average':'trimf',[10 15 20]\nMF3='generous':'trimf',[20 25 30]\n\n\
         [Rules]\n1 1, 1 (1) : 2\n2 0, 2 (1) : 1\n3 2, 3 (1) : 2\n"
    )
}

/// Input `x` has no term between 4 and 6: no rule fires there, whatever `y` is. The rule
/// table is monotone: `u` rises with `y` and does not change with `x`.
fn gap_fis() -> String {
    format!(
        "[System]\nName='gap'\n{HEADER}NumInputs=2\nNumOutputs=1\nNumRules=4\n\n\
         [Input1]\nName='x'\nRange=[0 10]\nNumMFs=2\nMF1='lo':'trimf',[0 0 4]\nMF2='hi':'trimf',[6 10 10]\n\n\
         [Input2]\nName='y'\nRange=[0 1]\nNumMFs=2\nMF1='lo':'trimf',[0 0 1]\nMF2='hi':'trimf',[0 1 1]\n\n\
         [Output1]\nName='u'\nRange=[0 1]\nNumMFs=2\nMF1='small':'trimf',[0 0 1]\nMF2='large':'trimf',[0 1 1]\n\n\
         [Rules]\n1 1, 1 (1) : 1\n1 2, 2 (1) : 1\n2 1, 1 (1) : 1\n2 2, 2 (1) : 1\n"
    )
}

/// One input with three terms; `consequents` gives the output term of each (1-based).
fn one_input_fis(consequents: [u8; 3]) -> String {
    let [a, b, c] = consequents;
    format!(
        "[System]\nName='one'\n{HEADER}NumInputs=1\nNumOutputs=1\nNumRules=3\n\n\
         [Input1]\nName='e'\nRange=[-1 1]\nNumMFs=3\nMF1='n':'trimf',[-1 -1 0]\nMF2='z':'trimf',[-1 0 1]\n\
         MF3='p':'trimf',[0 1 1]\n\n\
         [Output1]\nName='u'\nRange=[0 1]\nNumMFs=3\nMF1='lo':'trimf',[0 0 0.5]\nMF2='mid':'trimf',[0 0.5 1]\n\
         MF3='hi':'trimf',[0.5 1 1]\n\n\
         [Rules]\n1, {a} (1) : 1\n2, {b} (1) : 1\n3, {c} (1) : 1\n"
    )
}

// ---------------------------------------------------------------------------------------
// eval

#[test]
fn eval_prints_the_librarys_outputs_bit_for_bit() {
    for name in ["features_mamdani.fis", "features_sugeno.fis"] {
        let path = fixture(name);
        let m = library(&path, DefuzzChoice::Matlab);
        // 9 points per input (3 inputs: 729 rows), plus points outside the ranges.
        let mut rows = grid(&m, 9);
        rows.push(m.inputs().iter().map(|v| v.range().0 - 1.5).collect());
        rows.push(m.inputs().iter().map(|v| v.range().1 * 3.0 + 0.1).collect());
        let r = run(
            &[OsStr::new("eval"), path.as_os_str()],
            rows_text(&rows).as_bytes(),
        );
        assert_ok(&r);
        assert_outputs(&r.stdout, &m, &rows);
    }
}

#[test]
fn eval_exact_and_points() {
    let dir = TempDir::new("exact");
    let path = dir.file("tipper.fis", centroid_fis());
    let exact = library(&path, DefuzzChoice::Exact);
    let rows = grid(&exact, 11);
    let r = run(
        &[OsStr::new("eval"), OsStr::new("--exact"), path.as_os_str()],
        rows_text(&rows).as_bytes(),
    );
    assert_ok(&r);
    assert_outputs(&r.stdout, &exact, &rows);
    // The flag changes the numbers (MATLAB's 101 points are not exact).
    let matlab = run(
        &[OsStr::new("eval"), path.as_os_str()],
        rows_text(&rows).as_bytes(),
    );
    assert_ok(&matlab);
    assert_outputs(&matlab.stdout, &library(&path, DefuzzChoice::Matlab), &rows);
    assert_ne!(matlab.stdout, r.stdout);

    for (file, points) in [
        (path.clone(), "1001"),
        (fixture("features_mamdani.fis"), "7"),
    ] {
        let m = library(&file, DefuzzChoice::Points(points.parse().unwrap()));
        let rows = grid(&m, 6);
        let r = run(
            &[
                OsStr::new("eval"),
                OsStr::new("--points"),
                OsStr::new(points),
                file.as_os_str(),
            ],
            rows_text(&rows).as_bytes(),
        );
        assert_ok(&r);
        assert_outputs(&r.stdout, &m, &rows);
    }
}

#[test]
fn eval_reads_special_values_and_empty_input() {
    let path = fixture("features_mamdani.fis");
    let r = run(&[OsStr::new("eval"), path.as_os_str()], b"");
    assert_ok(&r);
    assert_eq!(r.stdout, "");
    let r = run(&[OsStr::new("eval"), path.as_os_str()], b"\n  \n\t\n");
    assert_ok(&r);
    assert_eq!(r.stdout, "");
    // NaN and infinite inputs are numbers; the outputs stay finite. CRLF line ends are fine.
    let r = run(
        &[OsStr::new("eval"), path.as_os_str()],
        b"NaN inf\r\n-inf 1e300\r\n",
    );
    assert_ok(&r);
    let values: Vec<f64> = r
        .stdout
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    assert_eq!(values.len(), 4, "{}", r.stdout);
    assert!(values.iter().all(|v| v.is_finite()), "{}", r.stdout);
}

#[test]
fn eval_rejects_bad_rows_naming_the_line() {
    let path = fixture("features_mamdani.fis");
    let eval = |stdin: &[u8]| run(&[OsStr::new("eval"), path.as_os_str()], stdin);
    let r = eval(b"0.5 0.3\n\n0.1\n0.2 0.2\n");
    assert_fails(&r, &["input line 3", "expected 2 input value(s), found 1"]);
    // The rows before the bad one were answered.
    assert_eq!(r.stdout.lines().count(), 1, "{}", r.stdout);
    assert_fails(
        &eval(b"0.5 0.3 0.1\n"),
        &["input line 1", "expected 2 input value(s), found 3"],
    );
    assert_fails(
        &eval(b"0.5,0.3\n0.5 abc\n"),
        &["input line 2", "'abc' is not a number"],
    );
    assert_fails(
        &eval(b"0.5,,0.3,\n0x1 2\n"),
        &["input line 2", "'0x1' is not a number"],
    );
    assert_fails(
        &eval(b"1;2\n"),
        &["input line 1", "expected 2 input value(s), found 1"],
    );
    assert_fails(
        &eval(b"0.5 0.3\n\xff\xfe 1\n"),
        &["input line 2", "cannot read stdin"],
    );
    let sugeno = fixture("features_sugeno.fis");
    let r = run(&[OsStr::new("eval"), sugeno.as_os_str()], b"1 2\n");
    assert_fails(&r, &["input line 1", "expected 3 input value(s), found 2"]);
}

#[test]
fn eval_rejects_options_the_model_cannot_use() {
    let r = run(
        &[
            OsStr::new("eval"),
            OsStr::new("--exact"),
            fixture("features_mamdani.fis").as_os_str(),
        ],
        b"",
    );
    assert_fails(&r, &["--exact needs DefuzzMethod='centroid'", "bisector"]);
    let r = run(
        &[
            OsStr::new("eval"),
            OsStr::new("--points"),
            OsStr::new("50"),
            fixture("features_sugeno.fis").as_os_str(),
        ],
        b"",
    );
    assert_fails(&r, &["Sugeno system", "--points"]);
    // The exact centroid needs piecewise-linear output sets.
    let dir = TempDir::new("smooth");
    let smooth = centroid_fis().replace(
        "MF2='average':'trimf',[10 15 20]",
        "MF2='average':'gaussmf',[2 15]",
    );
    let path = dir.file("smooth.fis", smooth);
    let r = run(
        &[OsStr::new("eval"), OsStr::new("--exact"), path.as_os_str()],
        b"",
    );
    assert_fails(&r, &["cannot use the exact centroid", "piecewise-linear"]);
}

#[test]
fn closed_stdout_is_not_an_error() {
    // `fuzzydrive eval … | head -1`: the reader goes away; the tool stops quietly.
    let path = fixture("features_mamdani.fis");
    let mut child = Command::new(env!("CARGO_BIN_EXE_fuzzydrive"))
        .args([OsStr::new("eval"), path.as_os_str()])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || {
        let row = b"0.5 0.3\n".repeat(2000);
        for _ in 0..100 {
            if input.write_all(&row).is_err() {
                break;
            }
        }
    });
    let mut stdout = child.stdout.take().unwrap();
    let mut first = [0u8; 16];
    stdout.read_exact(&mut first).unwrap();
    drop(stdout);
    let mut stderr = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    let status = child.wait().unwrap();
    writer.join().unwrap();
    assert!(status.success(), "{status:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

// ---------------------------------------------------------------------------------------
// Bad files, for every subcommand.

#[test]
fn bad_files_give_a_message_with_the_line() {
    let dir = TempDir::new("bad");
    let good = std::fs::read_to_string(fixture("features_mamdani.fis")).unwrap();
    let line_of =
        |text: &str, needle: &str| text.lines().position(|l| l.starts_with(needle)).unwrap() + 1;
    let method = good.replace("AndMethod='prod'", "AndMethod='product'");
    let mf = good.replace(
        "MF2='cruise':'trimf',[0.3 0.5 0.7]",
        "MF2='cruise':'trimf',[0.3 0.5]",
    );
    let order = good.replace(
        "MF2='cruise':'trimf',[0.3 0.5 0.7]",
        "MF2='cruise':'trimf',[0.7 0.5 0.3]",
    );
    let rule = good.replace("2 2, 2 2 (0.8) : 1", "2 2, 2 7 (0.8) : 1");
    // Beyond the large tier (16 inputs); 9 is read in the large tier.
    let many = good.replace("NumInputs=2", "NumInputs=17");
    let latin1: Vec<u8> = good
        .replace("Name='speed'", "Name='v\u{e4}'")
        .bytes()
        .collect();
    let mut latin1_bytes = Vec::new();
    // 'ä' as the single Latin-1 byte 0xE4 instead of UTF-8's two bytes.
    for (i, b) in latin1.iter().enumerate() {
        if *b == 0xC3 && latin1.get(i + 1) == Some(&0xA4) {
            latin1_bytes.push(0xE4);
        } else if !(*b == 0xA4 && i > 0 && latin1[i - 1] == 0xC3) {
            latin1_bytes.push(*b);
        }
    }
    let cases: Vec<(PathBuf, Vec<String>)> = vec![
        (
            dir.file("method.fis", &method),
            vec![format!(
                "method.fis:{}: unknown AndMethod",
                line_of(&method, "AndMethod")
            )],
        ),
        (
            dir.file("mf.fis", &mf),
            vec![format!(
                "mf.fis:{}: 2 parameter(s) where 3 are needed",
                line_of(&mf, "MF2='cruise'")
            )],
        ),
        (
            dir.file("order.fis", &order),
            vec![format!(
                "order.fis:{}: output 1 'speed', term 2 'cruise': shape parameters are out of order",
                line_of(&order, "MF2='cruise'")
            )],
        ),
        (
            dir.file("rule.fis", &rule),
            vec![format!(
                "rule.fis:{}: rule refers to MF 7 of output 2, which has 3",
                line_of(&rule, "2 2, 2 7")
            )],
        ),
        (
            dir.file("many.fis", &many),
            vec![
                format!(
                    "many.fis:{}: 17 inputs: more than this engine's capacity of 16",
                    line_of(&many, "NumInputs")
                ),
                "fuzzydrive reads at most 16 inputs".into(),
            ],
        ),
        (
            dir.file("latin1.fis", &latin1_bytes),
            vec![format!(
                "latin1.fis:{}: not UTF-8 text (byte 0xE4)",
                line_of(&good, "Name='speed'")
            )],
        ),
        (
            dir.file("empty.fis", ""),
            vec!["empty.fis:1: no [System] section".into()],
        ),
        (
            dir.file("binary.fis", [0u8, 159, 146, 150]),
            vec!["binary.fis:1: not UTF-8 text".into()],
        ),
        (
            dir.0.join("missing.fis"),
            vec!["cannot read".into(), "missing.fis".into()],
        ),
        (dir.0.clone(), vec!["cannot read".into()]),
    ];
    for (path, needles) in &cases {
        let needles: Vec<&str> = needles.iter().map(String::as_str).collect();
        for sub in ["eval", "surface", "check", "codegen"] {
            let r = run(&[OsStr::new(sub), path.as_os_str()], b"0.5 0.5\n");
            assert_fails(&r, &needles);
            assert_eq!(r.stdout, "", "{sub}: nothing on stdout");
        }
    }
}

#[test]
fn bad_arguments_never_panic() {
    let m = fixture("features_mamdani.fis");
    let m = m.to_str().unwrap();
    for args in [
        vec![],
        vec!["nonsense"],
        vec!["eval"],
        vec!["eval", m, "--points", "1"],
        vec!["eval", m, "--points", "x"],
        vec!["eval", m, "--points", "99999999"],
        vec!["eval", m, "--exact", "--points", "5"],
        vec!["surface", m, "--grid", "1"],
        vec!["check", m, "--grid", "0"],
    ] {
        let r = run(&args, b"");
        assert!(!r.status.success(), "{args:?} succeeded");
        assert_eq!(
            r.status.code(),
            Some(2),
            "{args:?}: clap's usage status\n{}",
            r.stderr
        );
        assert!(!r.stderr.contains("panicked"), "{args:?}: {}", r.stderr);
        assert!(
            r.stderr.contains("Usage") || r.stderr.contains("error"),
            "{args:?}: {}",
            r.stderr
        );
    }
}

// ---------------------------------------------------------------------------------------
// surface

/// Parses `x,y,z` CSV: the header and the rows.
fn csv(text: &str) -> (String, Vec<[f64; 3]>) {
    let mut lines = text.lines();
    let header = lines.next().expect("a header").to_owned();
    let rows = lines
        .map(|l| {
            let v: Vec<f64> = l
                .split(',')
                .map(|t| t.parse().unwrap_or_else(|_| panic!("{l:?}")))
                .collect();
            assert_eq!(v.len(), 3, "{l:?}");
            [v[0], v[1], v[2]]
        })
        .collect();
    (header, rows)
}

#[test]
fn surface_writes_csv_and_svg() {
    let dir = TempDir::new("surface");
    let model = fixture("features_mamdani.fis");
    let (csv_path, svg_path) = (dir.0.join("turn.csv"), dir.0.join("turn.svg"));
    let r = run(
        &[
            OsStr::new("surface"),
            model.as_os_str(),
            OsStr::new("--grid"),
            OsStr::new("7"),
            OsStr::new("--x"),
            OsStr::new("heading"),
            OsStr::new("--y"),
            OsStr::new("1"),
            OsStr::new("--output"),
            OsStr::new("turn"),
            OsStr::new("--csv"),
            csv_path.as_os_str(),
            OsStr::new("--plot"),
            svg_path.as_os_str(),
        ],
        b"",
    );
    assert_ok(&r);
    assert_eq!(r.stdout, "", "with --csv and --plot nothing goes to stdout");
    let (header, rows) = csv(&std::fs::read_to_string(&csv_path).unwrap());
    assert_eq!(header, "heading,distance,turn");
    assert_eq!(rows.len(), 7 * 7);
    // x outer, y inner, range ends included; z is the library's output bit for bit.
    let m = library(&model, DefuzzChoice::Matlab);
    let (hlo, hhi) = m.inputs()[1].range();
    let (dlo, dhi) = m.inputs()[0].range();
    assert_eq!((rows[0][0], rows[0][1]), (hlo, dlo));
    assert_eq!((rows[6][0], rows[6][1]), (hlo, dhi));
    assert_eq!((rows[48][0], rows[48][1]), (hhi, dhi));
    for [h, d, z] in &rows {
        let mut x = [0.0; MAX_INPUTS];
        (x[0], x[1]) = (*d, *h);
        assert_eq!(
            z.to_bits(),
            m.eval(&x)[1].to_bits(),
            "at heading {h}, distance {d}"
        );
    }
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    assert!(svg.starts_with("<svg"), "{}", &svg[..svg.len().min(200)]);
    assert!(svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains("features mamdani: turn over heading and distance"));
    assert!(
        svg.matches("<rect").count() >= 7 * 7,
        "one cell per grid point"
    );

    // Without --csv and --plot the CSV goes to stdout; --at fixes the third input.
    let sugeno = fixture("features_sugeno.fis");
    let r = run(
        &[
            OsStr::new("surface"),
            sugeno.as_os_str(),
            OsStr::new("--grid"),
            OsStr::new("4"),
            OsStr::new("--at"),
            OsStr::new("bias=0.25"),
        ],
        b"",
    );
    assert_ok(&r);
    let (header, rows) = csv(&r.stdout);
    assert_eq!(header, "x,y,u");
    assert_eq!(rows.len(), 16);
    let m = library(&sugeno, DefuzzChoice::Matlab);
    for [x, y, z] in &rows {
        let mut p = [0.0; MAX_INPUTS];
        (p[0], p[1], p[2]) = (*x, *y, 0.25);
        assert_eq!(z.to_bits(), m.eval(&p)[0].to_bits());
    }
    // --csv - is stdout too, next to a plot.
    let plot = dir.0.join("u.svg");
    let r = run(
        &[
            OsStr::new("surface"),
            sugeno.as_os_str(),
            OsStr::new("--grid"),
            OsStr::new("3"),
            OsStr::new("--csv"),
            OsStr::new("-"),
            OsStr::new("--plot"),
            plot.as_os_str(),
        ],
        b"",
    );
    assert_ok(&r);
    assert_eq!(r.stdout.lines().count(), 1 + 9);
    assert!(plot.exists());
}

#[test]
fn surface_errors() {
    let dir = TempDir::new("surface-errors");
    let sugeno = fixture("features_sugeno.fis");
    let s = sugeno.as_os_str();
    let cases: [(Vec<&OsStr>, &[&str]); 6] = [
        (
            vec![
                OsStr::new("--x"),
                OsStr::new("1"),
                OsStr::new("--y"),
                OsStr::new("x"),
            ],
            &["the two inputs of a surface must differ"],
        ),
        (
            vec![OsStr::new("--x"), OsStr::new("9")],
            &["no input '9'", "inputs: x, y, bias"],
        ),
        (
            vec![OsStr::new("--output"), OsStr::new("w")],
            &["no output 'w'", "outputs: u, v"],
        ),
        (
            vec![OsStr::new("--at"), OsStr::new("bias")],
            &["--at 'bias': expected INPUT=VALUE"],
        ),
        (
            vec![OsStr::new("--at"), OsStr::new("bias=zz")],
            &["'zz' is not a number"],
        ),
        (
            vec![OsStr::new("--at"), OsStr::new("nope=1")],
            &["no input 'nope'"],
        ),
    ];
    for (extra, needles) in cases {
        let mut args = vec![OsStr::new("surface"), s];
        args.extend(extra);
        assert_fails(&run(&args, b""), needles);
    }
    let one = dir.file("one.fis", one_input_fis([1, 2, 3]));
    assert_fails(
        &run(&[OsStr::new("surface"), one.as_os_str()], b""),
        &["a surface needs two inputs", "'one' has one"],
    );
    let nowhere = dir.0.join("no/such/dir/plot.svg");
    let r = run(
        &[
            OsStr::new("surface"),
            s,
            OsStr::new("--plot"),
            nowhere.as_os_str(),
        ],
        b"",
    );
    assert_fails(&r, &["cannot draw", "plot.svg"]);
    let nowhere = dir.0.join("no/such/dir/s.csv");
    let r = run(
        &[
            OsStr::new("surface"),
            s,
            OsStr::new("--csv"),
            nowhere.as_os_str(),
        ],
        b"",
    );
    assert_fails(&r, &["cannot write", "s.csv"]);
}

// ---------------------------------------------------------------------------------------
// check

#[test]
fn check_reports_a_coverage_gap() {
    let dir = TempDir::new("gap");
    let path = dir.file("gap.fis", gap_fis());
    let r = run(
        &[
            OsStr::new("check"),
            path.as_os_str(),
            OsStr::new("--grid"),
            OsStr::new("11"),
        ],
        b"",
    );
    assert_ok(&r);
    let out = &r.stdout;
    assert!(
        out.starts_with(
            "ok: 'gap' (Mamdani, centroid, 101 points): 2 input(s), 1 output(s), 4 rule(s)\n"
        ),
        "{out}"
    );
    assert!(
        out.contains("coverage: 11 point(s) per input over the input ranges (121 points)\n"),
        "{out}"
    );
    // x = 4, 5, 6 (3 of 11 grid values) at every y: 33 points in one region.
    assert!(
        out.contains(
            "warning: output 'u': no rule fires at 33 of 121 points (27.27%), in 1 region(s)"
        ),
        "{out}"
    );
    assert!(
        out.contains("    x in [4, 6], y in [0, 1] (33 point(s))\n"),
        "{out}"
    );
    assert!(
        out.contains("  output 'u': x: constant; y: non-decreasing\n"),
        "{out}"
    );
    // The default grid finds the same region.
    let r = run(&[OsStr::new("check"), path.as_os_str()], b"");
    assert_ok(&r);
    assert!(
        r.stdout.contains("x in [4, 6], y in [0, 1]"),
        "{}",
        r.stdout
    );
    // --strict turns the warning into a failure.
    let r = run(
        &[
            OsStr::new("check"),
            OsStr::new("--strict"),
            path.as_os_str(),
        ],
        b"",
    );
    assert_fails(&r, &["1 warning(s) (--strict)"]);
    assert!(
        r.stdout.contains("warning: output 'u'"),
        "the report is still printed"
    );
    // Without the gap: every point is covered.
    let covered = dir.file(
        "covered.fis",
        gap_fis()
            .replace("[0 0 4]", "[0 0 10]")
            .replace("[6 10 10]", "[0 10 10]"),
    );
    let r = run(
        &[
            OsStr::new("check"),
            OsStr::new("--strict"),
            covered.as_os_str(),
        ],
        b"",
    );
    assert_ok(&r);
    assert!(
        r.stdout
            .contains("  output 'u': a rule fires at every grid point\n"),
        "{}",
        r.stdout
    );
    assert!(!r.stdout.contains("warning"), "{}", r.stdout);
}

#[test]
fn check_reports_monotone_and_non_monotone_rule_tables() {
    let dir = TempDir::new("monotone");
    let rising = dir.file("rising.fis", one_input_fis([1, 2, 3]));
    let r = run(
        &[
            OsStr::new("check"),
            OsStr::new("--strict"),
            rising.as_os_str(),
        ],
        b"",
    );
    assert_ok(&r);
    assert!(
        r.stdout.contains("  output 'u': e: non-decreasing\n"),
        "{}",
        r.stdout
    );
    let falling = dir.file("falling.fis", one_input_fis([3, 2, 1]));
    let r = run(
        &[
            OsStr::new("check"),
            OsStr::new("--strict"),
            falling.as_os_str(),
        ],
        b"",
    );
    assert_ok(&r);
    assert!(
        r.stdout.contains("  output 'u': e: non-increasing\n"),
        "{}",
        r.stdout
    );
    let valley = dir.file("valley.fis", one_input_fis([3, 1, 3]));
    let r = run(&[OsStr::new("check"), valley.as_os_str()], b"");
    assert_ok(&r);
    assert!(
        r.stdout.contains(
            "  output 'u': e: NOT monotone (rises from rule 2 to 3, falls from rule 1 to 2)\n"
        ),
        "{}",
        r.stdout
    );
    let r = run(
        &[
            OsStr::new("check"),
            OsStr::new("--strict"),
            valley.as_os_str(),
        ],
        b"",
    );
    assert_fails(&r, &["1 warning(s) (--strict)"]);
    // The features fixture: one input leaves an output undetermined.
    let r = run(
        &[
            OsStr::new("check"),
            fixture("features_mamdani.fis").as_os_str(),
        ],
        b"",
    );
    assert_ok(&r);
    assert!(
        r.stdout.contains(
            "output 'turn': distance: undetermined (no rules differ in this input alone)"
        ),
        "{}",
        r.stdout
    );
}

// ---------------------------------------------------------------------------------------
// Out-of-range inputs and outputs no rule fires for: --clamp, --no-fire, codegen --math.

/// Rows past the ends of `feet_in_range.fis` (whose outer terms end on the range ends), and
/// one inside.
const BEYOND: &[u8] = b"-1.5 0.5\n0.8 0.5\n1.5 0.5\n";

fn eval_beyond(extra: &[&str]) -> Vec<Vec<f64>> {
    let path = fixture("feet_in_range.fis");
    let mut args = vec!["eval", path.to_str().unwrap()];
    args.extend_from_slice(extra);
    let r = run(&args, BEYOND);
    assert_ok(&r);
    r.stdout
        .lines()
        .map(|l| l.split(' ').map(|v| v.parse().unwrap()).collect())
        .collect()
}

/// fuzzylite's `Default` on an output is the file's no-fire value; `--clamp` keeps it (as
/// the options `codegen` writes show) and `--no-fire` overrides it.
#[test]
fn a_files_default_survives_clamp() {
    let text = std::fs::read_to_string(fixture("feet_in_range.fis")).unwrap();
    let text = text.replacen("Name='steer'", "Name='steer'\nDefault=0.75", 1);
    let dir = TempDir::new("default");
    let path = dir.file("default.fis", &text);
    let p = path.to_str().unwrap();
    let eval = |extra: &[&str]| -> Vec<f64> {
        let mut args = vec!["eval", p];
        args.extend_from_slice(extra);
        let r = run(&args, b"-1.5 0.5\n");
        assert_ok(&r);
        r.stdout
            .split_whitespace()
            .map(|v| v.parse().unwrap())
            .collect()
    };
    // Past the range no rule fires: steer takes the file's Default, throttle the midpoint.
    assert_eq!(eval(&[]), [0.75, 0.5]);
    assert_eq!(eval(&["--no-fire", "0"]), [0.0, 0.0]);
    let r = run(&["codegen", p, "--clamp"], b"");
    assert_ok(&r);
    assert!(
        r.stdout.contains("NoFire::Value(0.75)") && r.stdout.contains("InputPolicy::Clamp"),
        "{}",
        r.stdout
    );
}

#[test]
fn clamp_and_no_fire_choose_what_happens_past_the_range() {
    // MATLAB: past the range no rule fires, the outputs are their midpoints (no steering).
    let matlab = eval_beyond(&[]);
    assert_eq!(matlab[0], [0.0, 0.5]);
    assert_eq!(matlab[2], [0.0, 0.5]);
    let inside = matlab[1].clone();
    assert!(inside[0] < -0.5, "{inside:?}");
    // Clamped: the range end's value, steering on.
    let clamped = eval_beyond(&["--clamp"]);
    assert_eq!(clamped[1], inside);
    assert_eq!(clamped[2], inside);
    assert_eq!(clamped[0], [-inside[0], inside[1]]);
    // A value, one for all or one per output.
    assert_eq!(eval_beyond(&["--no-fire", "0.25"])[0], [0.25, 0.25]);
    assert_eq!(eval_beyond(&["--no-fire", "0,midpoint"])[2], [0.0, 0.5]);
    assert_eq!(eval_beyond(&["--no-fire", "-0.5, 0"])[0], [-0.5, 0.0]);
    // Hold: the rows are successive steps; before any fires, the midpoint.
    let held = eval_beyond(&["--no-fire", "hold"]);
    assert_eq!(held[0], [0.0, 0.5]);
    assert_eq!(held[2], inside);
    // The bench and surface commands take the same flags.
    let path = fixture("feet_in_range.fis");
    let p = path.to_str().unwrap();
    assert_ok(&run(
        &["surface", p, "--grid", "3", "--clamp", "--no-fire", "0"],
        b"",
    ));
    assert_ok(&run(
        &[
            "bench",
            p,
            "--iterations",
            "10",
            "--rounds",
            "1",
            "--clamp",
            "--no-fire",
            "hold",
        ],
        b"",
    ));
}

#[test]
fn bad_no_fire_values_name_the_value() {
    let path = fixture("feet_in_range.fis");
    let p = path.to_str().unwrap();
    for (arg, needle) in [
        ("x", "'x' is not midpoint, hold or a finite number"),
        ("0,inf", "'inf' is not midpoint, hold or a finite number"),
        ("0,0,0", "3 values for the 2 outputs"),
    ] {
        for sub in ["eval", "codegen"] {
            assert_fails(&run(&[sub, p, "--no-fire", arg], b""), &[needle]);
        }
    }
    // A value f32 cannot hold.
    assert_fails(
        &run(&["codegen", p, "--f32", "--no-fire", "1e300"], b""),
        &["output 1 'steer'", "NaN or infinite"],
    );
}

#[test]
fn codegen_writes_the_policies_and_picks_no_math_for_piecewise_linear_models() {
    let path = fixture("feet_in_range.fis");
    let p = path.to_str().unwrap();
    let r = run(
        &["codegen", p, "--f32", "--clamp", "--no-fire", "0,hold"],
        b"",
    );
    assert_ok(&r);
    assert!(
        r.stdout.contains(", ::fuzzy_core::NoMath> = {"),
        "{}",
        r.stdout
    );
    assert!(
        r.stdout.contains(
            "Options::new(Defuzz::Centroid { points: 101 }).with_inputs(InputPolicy::Clamp).with_no_fire(0, NoFire::Value(0.0)).with_no_fire(1, NoFire::Hold),"
        ),
        "{}",
        r.stdout
    );
    let r = run(&["codegen", p, "--math", "micromath"], b"");
    assert_ok(&r);
    assert!(r.stdout.contains(", ::fuzzy_core::Micromath> = {"));
    // In a crate that depends on the facade only.
    let r = run(&["codegen", p, "--crate", "fuzzydrive::fuzzy_core"], b"");
    assert_ok(&r);
    assert!(
        r.stdout
            .contains("pub const FEET_IN_RANGE: fuzzydrive::fuzzy_core::Mamdani<")
    );
    assert!(r.stdout.contains("    use fuzzydrive::fuzzy_core::*;"));
    assert!(
        !r.stdout.contains("::fuzzy_core::Ops") || r.stdout.contains("fuzzydrive::fuzzy_core::Ops")
    );
    assert_fails(
        &run(&["codegen", p, "--crate", "fuzzy-core"], b""),
        &["--crate 'fuzzy-core': not a Rust path"],
    );
    // A smooth model: libm by default, and `none` is refused naming the shape.
    let smooth = fixture("features_mamdani.fis");
    let s = smooth.to_str().unwrap();
    let r = run(&["codegen", s], b"");
    assert_ok(&r);
    assert!(r.stdout.contains(", ::fuzzy_core::Libm> = {"));
    assert_fails(
        &run(&["codegen", s, "--math", "none"], b""),
        &[
            "input 1 'distance', term 1 'near' (gauss2mf) needs a math backend",
            "--math libm or micromath",
        ],
    );
}

/// `convert` writes FLL and `.fis` by OUT's extension or `--to`; every command reads either
/// format by content, whatever the file's name; the converted model evaluates bit for bit as
/// the original. A failed conversion writes nothing.
#[test]
fn convert_between_fis_and_fll() {
    let dir = TempDir::new("convert");
    for name in ["features_mamdani.fis", "features_sugeno.fis"] {
        let path = fixture(name);
        let m = library(&path, DefuzzChoice::Matlab);
        let rows = rows_text(&grid(&m, 5));
        let eval = |p: &Path| {
            let r = run(&[OsStr::new("eval"), p.as_os_str()], rows.as_bytes());
            assert_ok(&r);
            r.stdout
        };
        let want = eval(&path);
        let fll = dir.0.join(format!("{name}.fll"));
        let r = run(
            &[OsStr::new("convert"), path.as_os_str(), fll.as_os_str()],
            b"",
        );
        assert_ok(&r);
        let text = std::fs::read_to_string(&fll).unwrap();
        assert!(text.starts_with("Engine: "), "{text}");
        assert_eq!(eval(&fll), want, "{name} as FLL");
        // Back to .fis, here by --to and under a name that says nothing; and to stdout.
        let back = dir.0.join(format!("{name}.model"));
        let r = run(
            &[
                OsStr::new("convert"),
                fll.as_os_str(),
                back.as_os_str(),
                OsStr::new("--to"),
                OsStr::new("fis"),
            ],
            b"",
        );
        assert_ok(&r);
        assert!(
            std::fs::read_to_string(&back)
                .unwrap()
                .starts_with("[System]")
        );
        assert_eq!(eval(&back), want, "{name} back as .fis");
        let r = run(
            &[
                OsStr::new("convert"),
                back.as_os_str(),
                OsStr::new("-"),
                OsStr::new("--to"),
                OsStr::new("fll"),
            ],
            b"",
        );
        assert_ok(&r);
        assert_eq!(r.stdout, text, "{name}: FLL written twice");
        let r = run(&[OsStr::new("check"), fll.as_os_str()], b"");
        assert_ok(&r);
    }
    // No format: refused before anything is read or written.
    let out = dir.0.join("model.txt");
    let r = run(
        &[
            OsStr::new("convert"),
            fixture("features_mamdani.fis").as_os_str(),
            out.as_os_str(),
        ],
        b"",
    );
    assert_fails(&r, &["--to fis or --to fll"]);
    assert!(!out.exists());
    // A bad FLL file: its line, nothing written.
    let bad = dir.file(
        "bad.fll",
        "Engine: e\nInputVariable: x\n  range: 0 1\n  term: a Blob 1\n",
    );
    let out = dir.0.join("out.fis");
    let r = run(
        &[OsStr::new("convert"), bad.as_os_str(), out.as_os_str()],
        b"",
    );
    assert_fails(
        &r,
        &["bad.fll:4:", "unknown membership function type 'Blob'"],
    );
    assert!(!out.exists());
    // FCL is read (by content, under any name) and converted; it is not written.
    let fcl = dir.file(
        "tipper.model",
        "FUNCTION_BLOCK tipper\nVAR_INPUT\n  service : REAL;\nEND_VAR\n\
         VAR_OUTPUT\n  tip : REAL;\nEND_VAR\n\
         FUZZIFY service\n  RANGE := (0 .. 10);\n  TERM poor := Ramp 5 0;\n  \
         TERM good := Ramp 5 10;\nEND_FUZZIFY\n\
         DEFUZZIFY tip\n  RANGE := (0 .. 30);\n  TERM cheap := Triangle 0 5 10;\n  \
         TERM generous := Triangle 20 25 30;\n  METHOD : COG;\n  ACCU : MAX;\n  \
         DEFAULT := 15;\nEND_DEFUZZIFY\n\
         RULEBLOCK\n  AND : MIN;\n  ACT : MIN;\n  RULE 1 : IF service IS poor THEN tip IS cheap;\n  \
         RULE 2 : if service is good then tip is generous;\nEND_RULEBLOCK\nEND_FUNCTION_BLOCK\n",
    );
    let rows = "0\n2.5\n5\n7.5\n10\n";
    let r = run(&[OsStr::new("eval"), fcl.as_os_str()], rows.as_bytes());
    assert_ok(&r);
    let want = r.stdout;
    let fll = dir.0.join("tipper.fll");
    let r = run(
        &[OsStr::new("convert"), fcl.as_os_str(), fll.as_os_str()],
        b"",
    );
    assert_ok(&r);
    let r = run(&[OsStr::new("eval"), fll.as_os_str()], rows.as_bytes());
    assert_ok(&r);
    assert_eq!(r.stdout, want, "FCL as FLL");
    let out = dir.0.join("out.fcl");
    let r = run(
        &[OsStr::new("convert"), fll.as_os_str(), out.as_os_str()],
        b"",
    );
    assert_fails(&r, &["FCL is read, not written"]);
    assert!(!out.exists());
    let bad = dir.file(
        "bad.fcl",
        "FUNCTION_BLOCK b\nVAR_INPUT\n  x : REAL;\nEND_VAR\nFUZZIFY y\nEND_FUZZIFY\n",
    );
    let r = run(&[OsStr::new("check"), bad.as_os_str()], b"");
    assert_fails(
        &r,
        &["bad.fcl:5:", "FUZZIFY of an input declared in VAR_INPUT"],
    );
}

/// A Mamdani system with `ni` inputs of `nt` triangles each on [0, 1], one output of `nt`
/// triangles on [0, 10], and every combination of input terms as a rule (`nt^ni` rules),
/// concluding the term of the rounded mean index.
fn grid_fis(ni: usize, nt: usize) -> String {
    let step = 1.0 / (nt - 1) as f64;
    let tri = |lo: f64, step: f64, k: usize| {
        let p = lo + step * k as f64;
        format!("[{} {} {}]", p - step, p, p + step)
    };
    let var = |section: &str, name: &str, hi: f64| {
        let mut s = format!("[{section}]\nName='{name}'\nRange=[0 {hi}]\nNumMFs={nt}\n");
        for k in 0..nt {
            s += &format!("MF{}='t{k}':'trimf',{}\n", k + 1, tri(0.0, step * hi, k));
        }
        s + "\n"
    };
    let n_rules = nt.pow(ni as u32);
    let mut s = format!(
        "[System]\nName='grid'\n{HEADER}NumInputs={ni}\nNumOutputs=1\nNumRules={n_rules}\n\n"
    );
    for i in 0..ni {
        s += &var(&format!("Input{}", i + 1), &format!("x{i}"), 1.0);
    }
    s += &var("Output1", "z", 10.0);
    s += "[Rules]\n";
    for r in 0..n_rules {
        let (mut rest, mut sum) = (r, 0);
        let mut terms = Vec::new();
        for _ in 0..ni {
            terms.push((rest % nt + 1).to_string());
            sum += rest % nt;
            rest /= nt;
        }
        s += &format!("{}, {} (1) : 1\n", terms.join(" "), (sum + ni / 2) / ni + 1);
    }
    s
}

#[test]
fn models_beyond_the_standard_tier_read_in_the_large_tier() {
    let dir = TempDir::new("large");
    // 343 rules (more than the standard tier's 256), and 9 inputs (more than its 8).
    for (ni, nt) in [(3, 7), (9, 2)] {
        let text = grid_fis(ni, nt);
        let path = dir.file(&format!("grid_{ni}_{nt}.fis"), &text);
        let err = model::parse_text::<f64>(&text, "t").unwrap_err();
        assert!(err.is_capacity(), "{err}");
        // The library's numbers, in the large tier (about 1 MB: parsed on a large stack).
        let rows: Vec<Vec<f64>> = (0..40)
            .map(|k| {
                (0..ni)
                    .map(|i| ((k * (i + 3)) % 41) as f64 / 40.0)
                    .collect()
            })
            .collect();
        let want: Vec<String> = std::thread::Builder::new()
            .stack_size(model::STACK_BYTES)
            .spawn({
                let (text, rows) = (text.clone(), rows.clone());
                move || {
                    let m = model::parse_text_in::<
                        f64,
                        { model::LARGE_INPUTS },
                        { model::LARGE_OUTPUTS },
                        { model::LARGE_TERMS },
                        { model::LARGE_RULES },
                    >(&text, "t")
                    .unwrap();
                    assert_eq!(m.n_rules(), nt.pow(ni as u32));
                    rows.iter()
                        .map(|row| {
                            let mut x = [0.0; model::LARGE_INPUTS];
                            x[..row.len()].copy_from_slice(row);
                            format!("{:?}", m.eval(&x)[0])
                        })
                        .collect()
                }
            })
            .unwrap()
            .join()
            .unwrap();
        let r = run(
            &[OsStr::new("eval"), path.as_os_str()],
            rows_text(&rows).as_bytes(),
        );
        assert_ok(&r);
        assert_eq!(r.stdout.lines().collect::<Vec<_>>(), want, "{ni} inputs");
        // Every command that reads a model reads it.
        for args in [
            vec!["check", "--grid", "2"],
            vec!["bench", "--iterations", "20", "--rounds", "1", "--exact"],
            vec!["codegen"],
            vec!["surface", "--grid", "3"],
        ] {
            let mut a: Vec<&OsStr> = vec![OsStr::new(args[0]), path.as_os_str()];
            a.extend(args[1..].iter().map(OsStr::new));
            let r = run(&a, b"");
            assert_ok(&r);
        }
        let fll = dir.0.join(format!("grid_{ni}_{nt}.fll"));
        assert_ok(&run(
            &[OsStr::new("convert"), path.as_os_str(), fll.as_os_str()],
            b"",
        ));
        let r = run(
            &[OsStr::new("eval"), fll.as_os_str()],
            rows_text(&rows).as_bytes(),
        );
        assert_ok(&r);
        assert_eq!(
            r.stdout.lines().collect::<Vec<_>>(),
            want,
            "{ni} inputs, FLL"
        );
    }
    // Read once, parsed in each tier: a large model through a pipe, and its warnings (a
    // label out of order, read by position as MATLAB does) printed once, not once per tier.
    let text = grid_fis(3, 7).replacen("MF2='t1'", "MF3='t1'", 1);
    let r = run(&["check", "/dev/stdin", "--grid", "2"], text.as_bytes());
    assert_ok(&r);
    assert_eq!(r.stderr.matches("warning").count(), 1, "{}", r.stderr);
    assert!(r.stdout.contains("343 rule(s)"), "{}", r.stdout);
    // Beyond the large tier: the limit named.
    let huge = grid_fis(1, 257);
    let path = dir.file("huge.fis", &huge);
    assert_fails(
        &run(&[OsStr::new("check"), path.as_os_str()], b""),
        &[
            &format!(
                "huge.fis:{}: 257 membership functions",
                huge.lines().position(|l| l == "NumMFs=257").unwrap() + 1
            ),
            "at most 16 inputs, 8 outputs, 256 membership functions per variable and 4096 rules",
        ],
    );
}

/// A hybrid system (Mamdani and Takagi-Sugeno outputs) and a chained one (outputs in
/// antecedents): `check` names the kind, `eval` gives the library's outputs, `convert`
/// round-trips the hybrid one through `.fis` and FLL and refuses `.fis` for the chained one
/// (writing nothing), `codegen` refuses the hybrid one by name.
#[test]
fn hybrid_and_chained_systems() {
    let dir = TempDir::new("hybrid");
    let hybrid = fixture("hybrid.fll");
    let r = run(&[OsStr::new("check"), hybrid.as_os_str()], b"");
    assert_ok(&r);
    assert!(
        r.stdout
            .contains("hybrid: 2 Mamdani output(s), centroid, 300 points; 1 Takagi-Sugeno"),
        "{}",
        r.stdout
    );
    let m = library(&hybrid, DefuzzChoice::Matlab);
    let rows = grid(&m, 4);
    let eval = |p: &Path| {
        let r = run(
            &[OsStr::new("eval"), p.as_os_str()],
            rows_text(&rows).as_bytes(),
        );
        assert_ok(&r);
        r.stdout
    };
    let want = eval(&hybrid);
    assert_outputs(&want, &m, &rows);
    let fis = dir.0.join("hybrid.fis");
    let r = run(
        &[OsStr::new("convert"), hybrid.as_os_str(), fis.as_os_str()],
        b"",
    );
    assert_ok(&r);
    assert!(
        std::fs::read_to_string(&fis)
            .unwrap()
            .contains("Type='hybrid'")
    );
    let fll = dir.0.join("again.fll");
    let r = run(
        &[OsStr::new("convert"), fis.as_os_str(), fll.as_os_str()],
        b"",
    );
    assert_ok(&r);
    assert!(eval(&fll).lines().count() == rows.len());
    let r = run(&[OsStr::new("codegen"), hybrid.as_os_str()], b"");
    assert_fails(&r, &["hybrid system", "split the system"]);

    let chained = fixture("chained.fll");
    let r = run(&[OsStr::new("check"), chained.as_os_str()], b"");
    assert_ok(&r);
    let m = library(&chained, DefuzzChoice::Matlab);
    let rows = grid(&m, 9);
    let r = run(
        &[OsStr::new("eval"), chained.as_os_str()],
        rows_text(&rows).as_bytes(),
    );
    assert_ok(&r);
    assert_outputs(&r.stdout, &m, &rows);
    let out = dir.0.join("chained.fis");
    let r = run(
        &[OsStr::new("convert"), chained.as_os_str(), out.as_os_str()],
        b"",
    );
    assert_fails(&r, &["chained system", "write .fll instead"]);
    assert!(!out.exists());
}
