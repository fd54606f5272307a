//! Issue 20, point 1: every fault parks without an end-stop hit. The shipped
//! fault scenarios each pass their own criteria (a supervisor fault where
//! one is expected, none where the rig rides the fault out) and their
//! implicit `no_end_stop_hit`, and a valve
//! jammed at three openings has the supervisor dump the supply so that the
//! platform settles onto an end cushion of the free leg.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use serde_json::Value;
use stewart_app::runner::metrics::end_stops::LANDING_SPEED;
use stewart_app::runner::{RunHooks, run_scenario};
use stewart_app::scenario::Scenario;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Runs `scenario` in a scratch folder; its metrics.
fn run(scenario: &Scenario, name: &str) -> Value {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("fault-parking-{name}"));
    let m = run_scenario(
        scenario,
        &out,
        &AtomicBool::new(false),
        &mut RunHooks::default(),
    );
    m.unwrap_or_else(|e| panic!("{name}: {e:#}")).json
}

/// The implicit criterion, evaluated and passed, and no hit recorded.
fn assert_no_hit(m: &Value, name: &str) {
    let criterion = m["criteria"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["name"] == "no_end_stop_hit")
        .unwrap_or_else(|| panic!("{name}: no no_end_stop_hit criterion"));
    assert_eq!(criterion["evaluated"], true, "{name}");
    assert_eq!(criterion["pass"], true, "{name}: {}", m["end_stops"]);
    assert!(
        m["end_stops"]["hits"].as_array().unwrap().is_empty(),
        "{name}"
    );
    let fastest = m["end_stops"]["fastest_m_s"].as_f64().unwrap();
    assert!(fastest <= LANDING_SPEED, "{name}: arrived at {fastest} m/s");
}

fn events(m: &Value) -> Vec<String> {
    m["events"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["reason"].as_str().unwrap().to_owned())
        .collect()
}

#[test]
fn every_shipped_fault_scenario_parks_without_an_end_stop_hit() {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("scenarios"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            p.file_name()
                .unwrap()
                .to_string_lossy()
                .starts_with("fault-")
        })
        .collect();
    files.sort();
    assert_eq!(files.len(), 5, "{files:?}");
    for file in files {
        let scenario = Scenario::load(&file).unwrap();
        let m = run(&scenario, &scenario.name);
        assert_no_hit(&m, &scenario.name);
        assert_eq!(m["pass"], true, "{}: {}", scenario.name, m["criteria"]);
    }
}

#[test]
fn a_valve_jammed_at_three_openings_dumps_the_supply_and_settles_onto_a_cushion() {
    let path = root().join("scenarios/fault-stuck-valve.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.contains("kind = \"stuck-valve\"\n"));
    for opening in [-1.0, 0.3, 1.0] {
        let jammed = text.replace(
            "kind = \"stuck-valve\"\n",
            &format!("kind = \"stuck-valve\"\nopening = {opening}\n"),
        );
        let name = format!("jammed-{opening}");
        let scenario = Scenario::parse(&path, &jammed).unwrap();
        let m = run(&scenario, &name);
        assert_no_hit(&m, &name);
        let events = events(&m);
        assert!(
            events
                .iter()
                .any(|e| e.contains("does not follow the parking move"))
                && events.iter().any(|e| e.contains("supply dumped")),
            "{name}: {events:?}"
        );
        // The jammed leg came to an end of its stroke through its cushion: a
        // landing, not a hit.
        assert!(m["end_stops"]["contacts"].as_u64().unwrap() >= 1, "{name}");
        assert_eq!(m["loop"]["parked"], true, "{name}");
    }
}
