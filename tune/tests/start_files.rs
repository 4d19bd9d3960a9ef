//! The committed starts of the README's tuning runs read as sets of the built-in controllers
//! they were tuned into (`fuzzydrive_tune::sets_from`), and a file shaped otherwise is refused.

use fuzzydrive::controllers::{AGILE, TRACKER};
use fuzzydrive_tune::{fis_of, sets_from};

fn read(name: &str) -> String {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/figures/tuning/");
    std::fs::read_to_string(format!("{path}{name}")).expect("committed file")
}

#[test]
fn the_committed_starts_fit_their_controllers() {
    let agile = fis_of("agile", &AGILE).unwrap();
    let start = sets_from(&read("agile_start.fis"), &agile).unwrap();
    assert_ne!(start, agile, "the hand design is not the tuned AGILE");
    let tracker = fis_of("tracker", &TRACKER).unwrap();
    let start = sets_from(&read("tracker_start.fis"), &tracker).unwrap();
    assert_ne!(start, tracker);
    // A written controller reads back as itself.
    assert_eq!(sets_from(&tracker.to_string(), &tracker).unwrap(), tracker);
}

#[test]
fn a_file_shaped_otherwise_is_refused() {
    let tracker = fis_of("tracker", &TRACKER).unwrap();
    let text = read("tracker_start.fis");
    for (old, new) in [
        ("AndMethod='prod'", "AndMethod='min'"),
        ("Range=[-2 2]", "Range=[-3 3]"),
        ("1 1, 1 (1) : 1", "1 1, 2 (1) : 1"),
        (
            "'fuzzydrive_leftshoulder',[-0.3 -0.15]",
            "'trapmf',[-2 -2 -0.3 -0.15]",
        ),
    ] {
        assert!(text.contains(old), "{old}");
        let e = sets_from(&text.replacen(old, new, 1), &tracker).unwrap_err();
        assert!(
            e.to_string().contains("not shaped like 'tracker'"),
            "{new}: {e}"
        );
    }
    let e = sets_from("[System]\nName='x'", &tracker).unwrap_err();
    assert!(e.to_string().contains("line"), "{e}");
}
