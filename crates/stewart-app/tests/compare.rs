//! Where the adaptive controller beats its fairly tuned baselines, and by
//! how much, as measured with the honest signals (issue 14, point 7). The
//! bounds leave a margin over the figures `docs/baselines.md` reports; a
//! change that loses the margin fails here.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use stewart_app::compare::{self, Comparison};
use stewart_app::scenario::vary::parse_range;
use stewart_app::scenario::{ControllerKind, Scenario};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Worst-leg RMS [mm] per (cell, controller) of comparing every built-in
/// controller on `file`, over `vary` if given.
fn compared(file: &str, vary: &[&str], out: &str) -> HashMap<(usize, String), f64> {
    let base = Scenario::load(&root().join(file)).unwrap();
    let ranges: Vec<_> = vary.iter().map(|v| parse_range(v).unwrap()).collect();
    let entries = compare::plan(&base, &ControllerKind::ALL, &ranges, None, 0).unwrap();
    let out = std::env::temp_dir().join(format!("stewart-compare-{out}-{}", std::process::id()));
    let rows = compare::run_all(
        &entries,
        &out,
        !ranges.is_empty(),
        &AtomicBool::new(false),
        &|| {},
    )
    .unwrap();
    let table = Comparison::new(&ranges, &rows);
    assert!(table.complete);
    let errors = table.json["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            let key = (
                r["cell"].as_u64().unwrap() as usize,
                r["controller"].as_str().unwrap().to_owned(),
            );
            (key, r["worst_rms_leg_error_mm"].as_f64().unwrap())
        })
        .collect();
    std::fs::remove_dir_all(&out).unwrap();
    errors
}

/// Asserts cell `cell`'s adaptive error against each other controller's:
/// at most `pid` and `ct` times theirs, and `fixed` times below the
/// adaptive law without adaptation.
fn assert_margins(e: &HashMap<(usize, String), f64>, cell: usize, pid: f64, ct: f64, fixed: f64) {
    let get = |name: &str| e[&(cell, name.to_owned())];
    let adaptive = get("adaptive-backstepping");
    println!(
        "cell {cell}: adaptive {adaptive:.4} mm, PID {:.4}, computed torque {:.4}, adaptation off {:.4}",
        get("pid"),
        get("computed-torque"),
        get("adaptive-fixed")
    );
    assert!(
        adaptive <= pid * get("pid"),
        "cell {cell}: adaptive {adaptive} vs PID {}",
        get("pid")
    );
    assert!(
        adaptive <= ct * get("computed-torque"),
        "cell {cell}: adaptive {adaptive} vs CT {}",
        get("computed-torque")
    );
    assert!(
        adaptive * fixed <= get("adaptive-fixed"),
        "cell {cell}: adaptive {adaptive} vs adaptation off {}",
        get("adaptive-fixed")
    );
}

#[test]
fn on_the_paper_circle_the_adaptive_controller_beats_its_tuned_baselines() {
    // Measured: 0.0110 mm against PID 0.0223 (0.49), computed torque 0.0150
    // (0.74), adaptation off 0.449 (41×).
    let e = compared("scenarios/paper-circle.toml", &[], "circle");
    assert_margins(&e, 0, 0.65, 0.85, 20.0);
}

#[test]
fn over_a_payload_sweep_with_the_rated_payload_at_500_kg_it_stays_ahead() {
    // Measured, 0 / 250 / 500 kg: adaptive over PID 0.39 / 0.42 / 0.51,
    // over computed torque 0.29 / 0.36 / 0.32, adaptation off 32 / 30 / 14×.
    let e = compared(
        "tests/fixtures/payload-compare.toml",
        &["payload_kg=0..500:3"],
        "payload",
    );
    for cell in 0..3 {
        assert_margins(&e, cell, 0.65, 0.5, 8.0);
    }
}
