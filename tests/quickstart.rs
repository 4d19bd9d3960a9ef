//! The README's firmware quick start is `examples/quickstart` exactly: its `rust` block is
//! `src/main.rs`, its `toml` block the marked part of `Cargo.toml`. (CI builds that crate for
//! `thumbv7em-none-eabihf` and runs it under QEMU: `scripts/quickstart.sh`.)

use std::path::Path;

fn read(path: &str) -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(root.join(path)).unwrap_or_else(|e| panic!("read {path}: {e}"))
}

/// The body of the first code block opened by `fence` after `from` in `text`.
fn block<'a>(text: &'a str, from: usize, fence: &str) -> &'a str {
    let start = from + text[from..].find(fence).expect("the block") + fence.len();
    let len = text[start..].find("\n```\n").expect("the block's end");
    &text[start..=start + len]
}

#[test]
fn the_readme_quick_start_is_the_example_crate() {
    let readme = read("README.md");
    let at = readme
        .find("\n## Firmware quick start\n")
        .expect("the README has the quick start");
    let main = read("examples/quickstart/src/main.rs");
    assert_eq!(
        block(&readme, at, "```rust,ignore\n"),
        main,
        "the README's quick start differs from examples/quickstart/src/main.rs"
    );
    let cargo = read("examples/quickstart/Cargo.toml");
    let (begin, end) = (
        "# --- quick start: dependencies ---\n",
        "# --- end of quick start ---",
    );
    let a = cargo.find(begin).expect("marker") + begin.len();
    let b = cargo.find(end).expect("marker");
    let want = cargo[a..b].replace("# --- quick start: release profile ---\n", "");
    assert_eq!(
        block(&readme, at, "```toml\n").trim_end(),
        want.trim_end(),
        "the README's Cargo.toml differs from examples/quickstart/Cargo.toml"
    );
}
