//! Every committed corpus and seed file through its target's checks, on the stable toolchain:
//! the inputs libFuzzer found (and the crashes it found, once fixed) stay covered by CI.

use std::path::Path;

/// Every file of `corpus/TARGET` (what libFuzzer found, minimised) and `seeds/TARGET` (written
/// by hand) through `check`.
fn replay(target: &str, check: fn(&[u8])) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut n = 0;
    for dir in [
        root.join("corpus").join(target),
        root.join("seeds").join(target),
    ] {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for entry in entries {
            let path = entry.unwrap().path();
            let data = std::fs::read(&path).unwrap();
            let result = std::panic::catch_unwind(|| check(&data));
            assert!(result.is_ok(), "{target}: {} fails", path.display());
            n += 1;
        }
    }
    assert!(n > 0, "{target}: no corpus and no seeds");
    println!("{target}: {n} inputs");
}

#[test]
fn parse_fis() {
    replay("parse_fis", fuzzydrive_fuzz::parse_fis);
}

#[test]
fn parse_fll() {
    replay("parse_fll", fuzzydrive_fuzz::parse_fll);
}

#[test]
fn parse_fcl() {
    replay("parse_fcl", fuzzydrive_fuzz::parse_fcl);
}

#[test]
fn eval_fis() {
    replay("eval_fis", fuzzydrive_fuzz::eval_fis);
}

#[test]
fn q16() {
    replay("q16", fuzzydrive_fuzz::q16);
}

#[test]
fn tune_data() {
    replay("tune_data", fuzzydrive_fuzz::tune_data);
}

#[test]
fn cli_eval() {
    replay("cli_eval", fuzzydrive_fuzz::cli_eval);
}

#[test]
fn closed_loop() {
    replay("closed_loop", |d| {
        fuzzydrive_fuzz::closed_loop(d);
    });
    // The hand-written seeds are valid configurations: each runs the loop (the target's
    // checks are not vacuous), the navigator alone or the simulation.
    for name in [
        "navigator_fuzzy",
        "navigator_point",
        "navigator_pose",
        "simulation_fuzzy",
        "simulation_point",
    ] {
        let seed = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("seeds/closed_loop")
            .join(name);
        let steps = fuzzydrive_fuzz::closed_loop(&std::fs::read(&seed).unwrap());
        assert!(steps > 0, "{}", seed.display());
        println!("{name}: {steps} steps");
    }
}
