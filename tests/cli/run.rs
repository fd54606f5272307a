//! `run`: metrics, exit codes, what a bad scenario writes (nothing), the
//! shipped scenarios. The scenario rules themselves are unit-tested in
//! `stewart-app` (`scenario/tests.rs`).

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::util::{SHORT_SINE, assert_exit, stderr, stewart, temp_dir, write_scenario};
#[test]
fn run_writes_versioned_metrics_and_passes() {
    let dir = temp_dir("run_pass");
    let scenario = write_scenario(&dir, "short", SHORT_SINE);
    let out = dir.join("out");
    let o = stewart(&[
        "run",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_exit(&o, 0);
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(m["schema_version"], 1);
    assert_eq!(m["complete"], true);
    assert_eq!(m["legs"].as_array().unwrap().len(), 6);
    for key in ["surge", "sway", "heave", "roll", "pitch", "yaw"] {
        assert!(m["dof"][key]["rms"].is_number(), "{key}");
    }
    // Faster than real time is a release-build figure (`stewart bench`); a
    // debug test binary on a busy machine only has to report one.
    assert!(m["real_time_factor"].as_f64().unwrap() > 0.0);
    assert_eq!(m["pass"], true);
    assert!(!out.join("metrics.json.partial").exists());
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    assert!(csv.starts_with("time_s,leg1_desired_m"));
    assert!(csv.lines().count() > 250, "{} rows", csv.lines().count());
}

#[test]
fn run_exits_1_when_a_criterion_fails() {
    let dir = temp_dir("run_fail");
    let scenario = write_scenario(
        &dir,
        "strict",
        &SHORT_SINE.replace("rms_leg_error_mm = 1.0", "rms_leg_error_mm = 0.000001"),
    );
    let o = stewart(&[
        "run",
        scenario.to_str().unwrap(),
        "--out",
        dir.join("out").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stdout).contains("FAIL"));
}

#[test]
fn bad_scenarios_exit_2_before_running_naming_file_field_and_value() {
    let dir = temp_dir("run_bad");
    // One case of each kind: TOML, a range, the workspace check. Every rule
    // is tested in the library (stewart-app, scenario/tests.rs).
    let cases = [
        (
            "unknown-key",
            SHORT_SINE.replace("[plant]\n", "[plant]\nstiffness = 1\n"),
            "unknown field `stiffness`",
        ),
        (
            "bad-value",
            SHORT_SINE.replace(
                "mechanics = \"analytic\"",
                "mechanics = \"analytic\"\nperiod_ms = 20.0",
            ),
            "field `plant.period_ms` = 20",
        ),
        (
            "outside",
            SHORT_SINE
                .replace("axis = \"heave\"", "axis = \"surge\"")
                .replace("amplitude_mm = 20.0", "amplitude_mm = 400.0")
                .replace("frequency_hz = 0.5", "frequency_hz = 0.05"),
            "leaves the workspace",
        ),
    ];
    for (name, text, expected) in cases {
        let scenario = write_scenario(&dir, name, &text);
        let out = dir.join(name);
        let o = stewart(&[
            "run",
            scenario.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", stderr(&o));
        let e = stderr(&o);
        assert!(
            e.contains(&format!("{name}.toml")) && e.contains(expected),
            "{name}: {e}"
        );
        assert!(
            !out.exists(),
            "{name}: nothing may run before validation passes"
        );
    }
}

#[test]
fn pose_files_are_checked_naming_file_line_and_value() {
    let dir = temp_dir("run_csv");
    let scenario = |name: &str| {
        write_scenario(
            &dir,
            name,
            &SHORT_SINE
                .replace("kind = \"axis-sine\"", "kind = \"csv\"")
                .replace("axis = \"heave\"", &format!("file = \"{name}.csv\""))
                .replace("amplitude_mm = 20.0\n", "")
                .replace("frequency_hz = 0.5\n", "")
                .replace("blend_s = 1.0\n", ""),
        )
    };
    let header = "time_s,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg\n";
    let rows = |f: &dyn Fn(usize) -> String| (0..=400).map(f).collect::<String>();
    let good = rows(&|k| {
        format!(
            "{:.2},0,0,{:.4},0,0,0\n",
            k as f64 * 0.01,
            5.0 * (k as f64 * 0.01).sin()
        )
    });
    let cases = [
        ("fine", format!("{header}{good}"), None),
        // One bad file: the pose-file rules are unit-tested in the library
        // (stewart-app, scenario/poses.rs); the binary must exit 2 naming it.
        (
            "text",
            format!("{header}0.00,0,0,0,0,0,0\n0.01,0,abc,0,0,0,0\n"),
            Some("text.csv:3: y_mm = \"abc\""),
        ),
    ];
    for (name, csv, expected) in cases {
        std::fs::write(dir.join(format!("{name}.csv")), csv).unwrap();
        let file = scenario(name);
        let o = stewart(&[
            "run",
            file.to_str().unwrap(),
            "--out",
            dir.join(name).to_str().unwrap(),
        ]);
        match expected {
            None => assert_eq!(o.status.code(), Some(0), "{name}: {}", stderr(&o)),
            Some(text) => {
                assert_eq!(o.status.code(), Some(2), "{name}");
                let e = stderr(&o);
                assert!(
                    e.contains(&format!("{name}.toml"))
                        && (e.contains("trajectory.file") || e.contains("scenario.duration_s")),
                    "{name}: {e}"
                );
                assert!(e.contains(text), "{name}: {e}");
            }
        }
    }
}

/// Starts a 120 s run in a fresh folder `name`; its output folder.
fn spawn_long_run(name: &str) -> (std::process::Child, PathBuf) {
    let dir = temp_dir(name);
    let scenario = write_scenario(
        &dir,
        "long",
        &SHORT_SINE.replace("duration_s = 3.0", "duration_s = 120.0"),
    );
    let out = dir.join("out");
    let child = Command::new(env!("CARGO_BIN_EXE_stewart"))
        .args([
            "run",
            scenario.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    (child, out)
}

#[test]
fn interrupted_run_still_writes_its_metrics_marked_incomplete() {
    let (mut child, out) = spawn_long_run("run_interrupt");
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let status = child.wait().unwrap();
    // Exited by itself after parking, not killed by the signal, with the
    // interrupted run's own code.
    assert_eq!(status.code(), Some(3));
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(m["complete"], false);
    assert_eq!(m["outcome"], "interrupted");
    assert!(m["simulated_s"].as_f64().unwrap() < 120.0);
}

/// Issue 20 (output that survives): a run killed outright keeps its time
/// series up to its last simulated second, every line whole, and writes no
/// half metrics file.
#[test]
fn a_killed_run_keeps_its_time_series_up_to_its_last_second() {
    let (mut child, out) = spawn_long_run("run_killed");
    // Wait (at most a minute) until three simulated seconds have been
    // flushed: 300 rows of every 10th period.
    let series = out.join("timeseries.csv");
    let lines = || std::fs::read_to_string(&series).map_or(0, |t| t.lines().count());
    let started = std::time::Instant::now();
    while lines() < 301 && started.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let text = std::fs::read_to_string(&series).unwrap();
    assert!(
        text.lines().count() >= 301,
        "{} lines",
        text.lines().count()
    );
    // Flushed at whole seconds: the file ends with a whole row.
    assert!(text.ends_with('\n'));
    let width = text.lines().next().unwrap().split(',').count();
    assert!(text.lines().all(|l| l.split(',').count() == width));
    assert!(!out.join("metrics.json").exists() && !out.join("metrics.json.partial").exists());
}

/// Every scenario under `scenarios/` passes its own criteria (issue 8).
#[test]
fn every_shipped_scenario_passes() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut names: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    names.sort();
    assert!(names.len() >= 3, "{names:?}");
    let out = temp_dir("scenarios");
    for scenario in names {
        let stem = scenario.file_stem().unwrap().to_str().unwrap().to_owned();
        let o = stewart(&[
            "run",
            scenario.to_str().unwrap(),
            "--out",
            out.join(&stem).to_str().unwrap(),
        ]);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{stem}: {}{}",
            String::from_utf8_lossy(&o.stdout),
            stderr(&o)
        );
    }
}

/// Issue 17: `--realtime` paces the run to the wall clock and reports the
/// period jitter; an unpaced run reports none. Whether every period made
/// its deadline depends on the machine's load, so only what holds either
/// way is asserted: no paced period, run or parking, ends before its
/// deadline (an unpaced run parks its 30 s in well under a second).
#[test]
fn realtime_runs_no_faster_than_the_clock_and_report_their_jitter() {
    let dir = temp_dir("run_realtime");
    let scenario = write_scenario(
        &dir,
        "short",
        &SHORT_SINE.replace("duration_s = 3.0", "duration_s = 0.5"),
    );
    let metrics = |out: &Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap()
    };
    let (paced, free) = (dir.join("paced"), dir.join("free"));
    let s = scenario.to_str().unwrap();
    stewart(&["run", s, "--realtime", "--out", paced.to_str().unwrap()]);
    stewart(&["run", s, "--out", free.to_str().unwrap()]);
    let clocked = |m: &serde_json::Value| {
        m["simulated_s"].as_f64().unwrap() + m["loop"]["parking_s"].as_f64().unwrap()
    };
    let m = metrics(&paced);
    assert_eq!(m["loop"]["realtime"], true);
    let wall = m["wall_time_s"].as_f64().unwrap();
    // The first period is not paced: one period of slack, and rounding.
    assert!(
        wall >= clocked(&m) - 2e-3,
        "{wall} s wall for {} s",
        clocked(&m)
    );
    let j = &m["loop"]["jitter_us"];
    let (p50, p99, max) = (j["p50"].as_f64(), j["p99"].as_f64(), j["max"].as_f64());
    assert!(p50 <= p99 && p99 <= max && p50 >= Some(0.0), "{j}");
    let m = metrics(&free);
    assert_eq!(m["loop"]["realtime"], false);
    assert!(m["loop"]["jitter_us"].is_null());
}
