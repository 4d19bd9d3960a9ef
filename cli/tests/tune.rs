//! `fuzzydrive tune`: a small run writes a model `check` accepts and ends with the JSON
//! line; bad input fails with a message naming the file line or parameter, exit status 1,
//! and leaves the output file as it was.

use std::path::{Path, PathBuf};
use std::process::Command;

const MODEL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/tune_seed.fis");

fn fuzzydrive(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_fuzzydrive"))
        .args(args)
        .output()
        .expect("run fuzzydrive");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// A fresh directory for one test.
fn dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Rows whose targets the seed model misses: a slower robot.
fn rows() -> String {
    let mut s = String::from("angle_error,distance,right_speed,left_speed\n");
    for i in 0..40 {
        let a = -3.0 + 0.15 * f64::from(i);
        let d = 0.3 * f64::from(i % 20);
        let v = (d * 0.8).min(7.0);
        s.push_str(&format!("{a},{d},{},{}\n", v + a.max(0.0), v - a.min(0.0)));
    }
    s
}

#[test]
fn a_small_run_writes_a_model_check_accepts() {
    let d = dir("tune_ok");
    let (data, out) = (d.join("rows.csv"), d.join("tuned.fis"));
    std::fs::write(&data, rows()).unwrap();
    let (code, stdout, stderr) = fuzzydrive(&[
        "tune",
        MODEL,
        "--data",
        data.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--budget",
        "60",
        "--seed",
        "3",
        "--threads",
        "2",
        "--symmetric",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let json = stdout.lines().last().unwrap();
    for key in [
        "\"initial_cost\":",
        "\"tuned_cost\":",
        "\"evaluations\":",
        "\"seconds\":",
        "\"optimizer\":\"de\"",
        "\"seed\":3",
        "\"train_rmse\":",
        "\"validation_rmse\":",
    ] {
        assert!(json.contains(key), "{key} missing from {json}");
    }
    assert!(stderr.contains("'angle_error' mirrors about 0"), "{stderr}");
    let (code, _, stderr) = fuzzydrive(&["check", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{stderr}");
    // The same seed gives the same model.
    let again = d.join("again.fis");
    let (code, _, _) = fuzzydrive(&[
        "tune",
        MODEL,
        "--data",
        data.to_str().unwrap(),
        "--out",
        again.to_str().unwrap(),
        "--budget",
        "60",
        "--seed",
        "3",
        "--threads",
        "1",
        "--symmetric",
    ]);
    assert_eq!(code, 0);
    assert_eq!(std::fs::read(&out).unwrap(), std::fs::read(&again).unwrap());
}

#[test]
fn bad_input_names_the_line_or_parameter_and_writes_nothing() {
    let d = dir("tune_bad");
    let out = d.join("tuned.fis");
    std::fs::write(&out, "left as it was").unwrap();
    let cases: &[(&str, &[&str], &str)] = &[
        (
            "1,2,3,4\n1,2,3\n",
            &[],
            "rows.csv:2: 3 column(s) where the model needs 4",
        ),
        (
            "1,2,3,x\n",
            &[],
            "rows.csv:1: column 4: 'x' is not a number",
        ),
        (
            "1,2,3,4\n1,inf,3,4\n",
            &[],
            "rows.csv:2: column 2: 'inf' is not finite",
        ),
        ("", &[], "rows.csv:1: no data rows"),
        ("a,b,c,d\n1,2,3,4\n", &[], "rows.csv:1: header names 'a'"),
        (
            "1,2,3,4\n",
            &["--bound", "angle_error.Z.1=0.5:0.2"],
            "bound of angle_error.Z.1: lower bound 0.5 is above upper bound 0.2",
        ),
        (
            "1,2,3,4\n",
            &[
                "--fix",
                "angle_error.Z.2",
                "--bound",
                "angle_error.Z.1=0.5:0.9",
            ],
            "contradicts the shape's order",
        ),
        (
            "1,2,3,4\n",
            &["--bound", "angle_error.N.1=-3:-2"],
            "'angle_error.N.1': fixed",
        ),
        (
            "1,2,3,4\n",
            &["--bound", "nope.Z.1=0:1"],
            "'nope.Z.1': no such parameter",
        ),
        (
            "1,2,3,4\n",
            &["--free", "speed"],
            "'speed': no such variable",
        ),
        (
            "1,2,3,4\n",
            &["--optimizer", "ga"],
            "--optimizer 'ga': unknown",
        ),
        ("1,2,3,4\n", &["--budget", "1"], "budget: 1 evaluations"),
    ];
    for (i, (text, extra, want)) in cases.iter().enumerate() {
        let data = d.join("rows.csv");
        std::fs::write(&data, text).unwrap();
        let mut args = vec![
            "tune",
            MODEL,
            "--data",
            data.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ];
        if !extra.contains(&"--budget") {
            args.extend(["--budget", "8"]);
        }
        args.extend_from_slice(extra);
        let (code, stdout, stderr) = fuzzydrive(&args);
        assert_eq!(code, 1, "case {i}: {stderr}");
        assert!(stderr.contains(want), "case {i}: {stderr:?} lacks {want:?}");
        assert!(!stderr.contains("panicked"), "case {i}: {stderr}");
        assert!(stdout.is_empty(), "case {i}: {stdout}");
        assert_eq!(
            std::fs::read_to_string(&out).unwrap(),
            "left as it was",
            "case {i}"
        );
    }
}

/// `--task go-to-goal` on a battery of two goals close by: the tuned model is written, read
/// back by `check`, and the JSON line has both scores.
#[test]
fn go_to_goal_writes_a_model_check_accepts() {
    let d = dir("tune_goal");
    let out = d.join("tuned.fis");
    let (code, stdout, stderr) = fuzzydrive(&[
        "tune",
        MODEL,
        "--task",
        "go-to-goal",
        "--battery",
        "0,2,0",
        "--out",
        out.to_str().unwrap(),
        "--budget",
        "8",
        "--seed",
        "3",
        "--symmetric",
        "--monotone",
        "--exact",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let json = stdout.lines().last().unwrap();
    for key in [
        "\"task\":\"go-to-goal\"",
        "\"initial_cost\":",
        "\"tuned_cost\":",
        "\"evaluations\":",
        "\"initial_score\":{\"runs\":2,",
        "\"tuned_score\":{\"runs\":2,",
    ] {
        assert!(json.contains(key), "{json} lacks {key}");
    }
    assert!(!json.contains("train_rmse"), "{json}");
    assert!(
        stderr.contains("'left_speed' takes the sets of 'right_speed'"),
        "{stderr}"
    );
    let (code, _, stderr) = fuzzydrive(&["check", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{stderr}");
}

/// A model that does not fit the task, or a bad battery: exit 1, a message, nothing written.
#[test]
fn go_to_goal_bad_input_writes_nothing() {
    let d = dir("tune_goal_bad");
    let out = d.join("tuned.fis");
    std::fs::write(&out, "left as it was").unwrap();
    let tipper = d.join("one_output.fis");
    let text = std::fs::read_to_string(MODEL).unwrap();
    // The same model with one output: cut at the second output.
    let one = text
        .split("[Output2]")
        .next()
        .unwrap()
        .replace("NumOutputs=2", "NumOutputs=1");
    let rules = "[Rules]\n1 1, 1 (1) : 1\n";
    std::fs::write(
        &tipper,
        format!("{}{rules}", one.replace("NumRules=9", "NumRules=1")),
    )
    .unwrap();
    let cases: &[(&str, &[&str], &str)] = &[
        (
            tipper.to_str().unwrap(),
            &[],
            "needs 2 inputs (angle error, distance) and 2 outputs",
        ),
        (
            MODEL,
            &["--battery", "1,2"],
            "--battery '1,2': expected three counts",
        ),
        (MODEL, &["--battery", "0,0,0"], "--battery 0,0,0: no runs"),
        (
            MODEL,
            &["--partition", "angle_error"],
            "variable 'angle_error' is not a strong partition: angle_error.Z.1 is -1",
        ),
        (
            MODEL,
            &["--weights", "1,1,1,1"],
            "--weights '1,1,1,1': expected five",
        ),
        (
            MODEL,
            &["--weights=1,1,-1,1,1"],
            "--weights '1,1,-1,1,1': expected five",
        ),
        (
            MODEL,
            &["--noise-scale=-1"],
            "--noise-scale -1: must be finite and >= 0",
        ),
    ];
    for (i, (model, extra, want)) in cases.iter().enumerate() {
        let mut args = vec![
            "tune",
            model,
            "--task",
            "go-to-goal",
            "--out",
            out.to_str().unwrap(),
            "--budget",
            "8",
        ];
        args.extend_from_slice(extra);
        let (code, stdout, stderr) = fuzzydrive(&args);
        assert_eq!(code, 1, "case {i}: {stderr}");
        assert!(stderr.contains(want), "case {i}: {stderr:?} lacks {want:?}");
        assert!(stdout.is_empty(), "case {i}: {stdout}");
        assert_eq!(
            std::fs::read_to_string(&out).unwrap(),
            "left as it was",
            "case {i}"
        );
    }
    // --data and --task together, or neither: clap refuses.
    let (code, _, stderr) = fuzzydrive(&["tune", MODEL, "--out", out.to_str().unwrap()]);
    assert_eq!(code, 2, "{stderr}");
}
