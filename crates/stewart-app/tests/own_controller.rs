//! A controller of the caller's runs through the same code path as the
//! built-in ones (issue 24): a built-in controller run by name and passed
//! as an object gives the same metrics, and the example's own controller
//! runs and is compared on a paper-model and a hydraulic scenario.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use stewart_app::runner::{RunHooks, controller_for, run_scenario, run_scenario_with};
use stewart_app::scenario::Scenario;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn temp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("stewart-own-{name}-{}", std::process::id()))
}

/// `metrics.json` without the figures that time the run.
fn untimed(mut m: serde_json::Value) -> serde_json::Value {
    for key in ["wall_time_s", "real_time_factor"] {
        m[key] = serde_json::Value::Null;
    }
    for key in ["worst_period_ms", "overruns"] {
        m["loop"][key] = serde_json::Value::Null;
    }
    m
}

#[test]
fn a_built_in_controller_by_name_or_as_an_object_gives_the_same_metrics() {
    for file in [
        "tests/fixtures/short-sine.toml",
        "scenarios/unknown-payload.toml",
    ] {
        let scenario = Scenario::load(&root().join(file)).unwrap();
        let stop = AtomicBool::new(false);
        let (by_name, as_object) = (temp("name"), temp("object"));
        let a = run_scenario(&scenario, &by_name, &stop, &mut RunHooks::default()).unwrap();
        let mut controller = controller_for(&scenario);
        let b = run_scenario_with(
            &scenario,
            &as_object,
            &stop,
            &mut RunHooks::default(),
            controller.as_mut(),
        )
        .unwrap();
        assert_eq!(untimed(a.json), untimed(b.json), "{file}");
        let series = |d: &Path| std::fs::read_to_string(d.join("timeseries.csv")).unwrap();
        assert_eq!(series(&by_name), series(&as_object), "{file}");
        for d in [by_name, as_object] {
            std::fs::remove_dir_all(d).unwrap();
        }
    }
}

#[test]
fn the_example_controller_runs_and_is_compared_on_paper_and_hydraulic_legs() {
    // `cargo test --workspace` builds the examples before the tests; the
    // binary sits beside the test's. Run alone, this test builds it.
    let deps = std::env::current_exe().unwrap();
    let examples = deps.parent().unwrap().parent().unwrap().join("examples");
    let find = || {
        // The uplifted copy, or else the newest hashed build of it.
        Some(examples.join("sliding_mode"))
            .filter(|p| p.exists())
            .or_else(|| {
                std::fs::read_dir(&examples)
                    .ok()?
                    .filter_map(|e| e.ok().map(|e| e.path()))
                    .filter(|p| {
                        let name = p.file_name().unwrap().to_string_lossy().into_owned();
                        name.starts_with("sliding_mode-") && p.extension().is_none()
                    })
                    .max_by_key(|p| p.metadata().and_then(|m| m.modified()).ok())
            })
    };
    let example = find()
        .or_else(|| {
            let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
            let built = std::process::Command::new(cargo)
                .current_dir(root())
                .args([
                    "build",
                    "-q",
                    "-p",
                    "stewart-app",
                    "--example",
                    "sliding_mode",
                ])
                .status()
                .ok()?;
            built.success().then(find).flatten()
        })
        .expect("the example is built");
    let out = temp("example");
    let o = std::process::Command::new(&example)
        .current_dir(root())
        .args([
            "tests/fixtures/short-sine.toml",
            "tests/fixtures/short-hydraulic-circle.toml",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    for (name, controllers) in [
        (
            "short",
            &[
                "sliding-mode",
                "adaptive-backstepping",
                "adaptive-fixed",
                "pid",
                "computed-torque",
            ][..],
        ),
        (
            "short-hydraulic-circle",
            &["sliding-mode", "pid", "computed-torque"][..],
        ),
    ] {
        let table: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(out.join(format!("{name}-sliding-mode/compare.json")))
                .unwrap(),
        )
        .unwrap();
        let rows = table["rows"].as_array().unwrap();
        let listed: Vec<&str> = rows
            .iter()
            .map(|r| r["controller"].as_str().unwrap())
            .collect();
        assert_eq!(listed, controllers, "{name}");
        for r in rows {
            // On valves the example's law and computed torque (both tuned for
            // the paper's force actuators) fall 50 mm behind within a second:
            // the supervisor's following check stops them, and the table says so.
            let untuned = name == "short-hydraulic-circle" && r["controller"] != "pid";
            let expected = if untuned { "faulted" } else { "completed" };
            assert_eq!(r["outcome"], expected, "{name}: {r}");
            assert!(r["worst_rms_leg_error_mm"].as_f64().unwrap().is_finite());
        }
    }
    std::fs::remove_dir_all(&out).unwrap();
}
