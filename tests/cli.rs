//! End-to-end tests of the `stewart` binary: flags, JSON output, exit codes.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

mod common;
use common::{SHORT_SINE, stderr, stewart, temp_dir};

fn json(output: &Output) -> serde_json::Value {
    assert!(
        output.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("valid JSON on stdout")
}

fn reference_rig() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("models/reference-rig.urdf")
}

#[test]
fn ik_then_fk_round_trips_through_the_cli() {
    let pose = [12.5, -30.0, 40.0, 2.0, -3.0, 5.0];
    let pose_arg = pose.map(|v| v.to_string()).join(",");
    let ik = json(&stewart(&["ik", "--pose", &pose_arg, "--json"]));
    let lengths: Vec<f64> = ik["leg_lengths_mm"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(lengths.len(), 6);
    let legs_arg = lengths
        .iter()
        .map(|v| format!("{v:.9}"))
        .collect::<Vec<_>>()
        .join(",");
    let fk = json(&stewart(&["fk", "--legs", &legs_arg, "--json"]));
    // Leg lengths printed to 1e-9 mm; the pose comes back to well under 1e-6 mm/deg.
    for (key, want) in ["x", "y", "z", "roll", "pitch", "yaw"].iter().zip(pose) {
        let got = fk["pose"][key].as_f64().unwrap();
        assert!((got - want).abs() < 1e-6, "{key}: {got} vs {want}");
    }
}

#[test]
fn ik_at_neutral_gives_the_neutral_lengths_of_the_model() {
    let ik = json(&stewart(&[
        "ik",
        "--pose",
        "0,0,0,0,0,0",
        "--json",
        "--model",
        reference_rig().to_str().unwrap(),
    ]));
    let text = std::fs::read_to_string(reference_rig()).unwrap();
    // The URDF's first rod tip offset is leg 1's neutral length.
    let at = text.find("<joint name=\"leg1_tip\"").unwrap();
    let origin = &text[at..];
    let xyz = &origin[origin.find("xyz=\"").unwrap() + 5..];
    let z: f64 = xyz[..xyz.find('"').unwrap()]
        .split_whitespace()
        .nth(2)
        .unwrap()
        .parse()
        .unwrap();
    let l1 = ik["leg_lengths_mm"][0].as_f64().unwrap();
    assert!((l1 - z * 1e3).abs() < 1e-6, "{l1} vs {}", z * 1e3);
}

#[test]
fn workspace_json_has_every_axis_with_heave_from_zero() {
    let ws = json(&stewart(&["workspace", "--json"]));
    for axis in ["heave", "sway", "surge", "roll", "pitch", "yaw"] {
        let range = ws[axis]
            .as_array()
            .unwrap_or_else(|| panic!("{axis} missing"));
        assert_eq!(range.len(), 2);
        assert!(range[0].as_f64().unwrap() < range[1].as_f64().unwrap());
    }
    assert!(
        ws["heave"][0].as_f64().unwrap().abs() < 1e-6,
        "heave counts from the settled pose"
    );
}

#[test]
fn unreachable_pose_is_an_error_naming_the_limit() {
    let out = stewart(&["ik", "--pose", "0,0,400,0,0,0"]);
    assert_eq!(out.status.code(), Some(2));
    let e = stderr(&out);
    assert!(
        e.contains("--pose 0,0,400,0,0,0") && e.contains("stroke (longest)"),
        "{e}"
    );
}

#[test]
fn malformed_pose_and_legs_are_errors_naming_the_flag() {
    let out = stewart(&["ik", "--pose", "1,2,3"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--pose: expected 6"),
        "{}",
        stderr(&out)
    );
    let out = stewart(&["fk", "--legs", "700,700,700,700,700,nan"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("`nan`"), "{}", stderr(&out));
    let out = stewart(&["fk", "--legs", "100,700,700,700,700,700"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("leg 1 length 100 mm is outside its stroke"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn broken_model_file_is_an_error_naming_file_and_link() {
    let dir = temp_dir("broken_model");
    let text = std::fs::read_to_string(reference_rig()).unwrap();
    let broken = dir.join("no-anchor.urdf");
    std::fs::write(&broken, text.replace("leg6_platform_anchor", "leg6_anchor")).unwrap();
    let out = stewart(&["workspace", "--model", broken.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let e = stderr(&out);
    assert!(
        e.contains("no-anchor.urdf") && e.contains("leg6_platform_anchor"),
        "{e}"
    );
    let out = stewart(&[
        "workspace",
        "--model",
        dir.join("absent.urdf").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("absent.urdf"), "{}", stderr(&out));
}

/// The URDF must pass urdfdom's `check_urdf` (Debian package
/// liburdfdom-tools). CI installs it (`.ci/run`) and sets `CI`, so there the
/// test fails when the tool is missing; elsewhere it says so and passes.
#[test]
fn reference_rig_passes_check_urdf() {
    let output = match Command::new("check_urdf").arg(reference_rig()).output() {
        Ok(output) => output,
        Err(e) if std::env::var_os("CI").is_none() => {
            eprintln!("check_urdf not available ({e}); install liburdfdom-tools to run this check");
            return;
        }
        Err(e) => panic!("check_urdf is required in CI: {e}"),
    };
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "check_urdf failed: {text}{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(
        text.contains("robot name is: stewart_reference_rig"),
        "{text}"
    );
    assert!(
        text.contains("root Link: base_link has 7 child(ren)"),
        "{text}"
    );
}

fn leg_forces(args: &[&str]) -> Vec<f64> {
    let out = json(&stewart(args));
    out["leg_forces_n"]
        .as_array()
        .expect("leg_forces_n")
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect()
}

#[test]
fn dynamics_prints_the_static_leg_forces_and_follows_the_payload() {
    let loaded = leg_forces(&[
        "dynamics",
        "--pose",
        "0,0,0,0,0,0",
        "--payload-kg",
        "500",
        "--json",
    ]);
    let empty = leg_forces(&[
        "dynamics",
        "--pose",
        "0,0,0,0,0,0",
        "--payload-kg",
        "0",
        "--json",
    ]);
    assert_eq!(loaded.len(), 6);
    // Symmetric rig, payload on the axis: six equal forces.
    for f in &loaded {
        assert!((f - loaded[0]).abs() < 1e-6 * loaded[0], "{loaded:?}");
    }
    // 500 kg more shared by six legs inclined at most 25° from vertical.
    let added = 6.0 * (loaded[0] - empty[0]);
    let weight = 500.0 * 9.80665;
    assert!(
        added > weight && added < weight / 25f64.to_radians().cos(),
        "{added} N"
    );
    let accelerating = leg_forces(&[
        "dynamics",
        "--pose",
        "0,0,0,0,0,0",
        "--acceleration",
        "0,0,1000,0,0,0",
        "--json",
    ]);
    assert!(
        accelerating[0] > loaded[0],
        "upward acceleration needs more force"
    );
}

#[test]
fn dynamics_rejects_a_negative_payload_and_an_unreachable_pose() {
    let out = stewart(&["dynamics", "--pose", "0,0,0,0,0,0", "--payload-kg", "-3"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--payload-kg: -3 kg"),
        "{}",
        stderr(&out)
    );
    let out = stewart(&["dynamics", "--pose", "0,0,0,0,30,0"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--pose 0,0,0,0,30,0"),
        "{}",
        stderr(&out)
    );
    let out = stewart(&["dynamics", "--pose", "0,0,0,0,0,0", "--velocity", "1,2"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--velocity: expected 6"),
        "{}",
        stderr(&out)
    );
}

fn write_scenario(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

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
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        stderr(&o)
    );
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
fn bad_scenarios_are_rejected_before_running_naming_file_field_and_value() {
    let dir = temp_dir("run_bad");
    let cases = [
        (
            "unknown-key",
            SHORT_SINE.replace("[controller]\nkind", "[controller]\ngain = 3\nkind"),
            "unknown field `gain`",
        ),
        (
            "bad-value",
            SHORT_SINE.replace("duration_s = 3.0", "duration_s = -3.0"),
            "field `scenario.duration_s` = -3",
        ),
        (
            "bad-kind",
            SHORT_SINE.replace("mechanics = \"analytic\"", "mechanics = \"mujoco\""),
            "field `plant.mechanics` = \"mujoco\"",
        ),
        (
            "outside",
            SHORT_SINE
                .replace("amplitude_mm = 20.0", "amplitude_mm = 150.0")
                .replace("frequency_hz = 0.5", "frequency_hz = 0.1")
                .replace("blend_s = 1.0", "blend_s = 3.0")
                .replace("duration_s = 3.0", "duration_s = 6.0"),
            "leaves the workspace",
        ),
        (
            "too-fast",
            SHORT_SINE
                .replace("amplitude_mm = 20.0", "amplitude_mm = 5.0")
                .replace("frequency_hz = 0.5", "frequency_hz = 8.0"),
            "beyond Table 1's ±1 g",
        ),
        (
            "too-quick",
            SHORT_SINE
                .replace("amplitude_mm = 20.0", "amplitude_mm = 100.0")
                .replace("frequency_hz = 0.5", "frequency_hz = 0.6"),
            "beyond the supervisor's 0.3 m/s",
        ),
        (
            "bad-inertia",
            SHORT_SINE.replace("[controller]", "[payload]\nmass_kg = 100.0\ninertia_kg_m2 = [1.0, 1.0, 5.0, 0.0, 0.0, 0.0]\n[controller]"),
            "field `payload.inertia_kg_m2`",
        ),
        (
            "missing",
            SHORT_SINE.replace("[controller]\nkind = \"pid\"\n", "[controller]\n"),
            "missing field `kind`",
        ),
        (
            "cold-oil",
            SHORT_SINE.replace(
                "mechanics = \"analytic\"",
                "mechanics = \"analytic\"\nactuator = \"hydraulic\"\noil_temperature_c = -5.0",
            ),
            "field `plant.oil_temperature_c` = -5",
        ),
        (
            "adaptive-on-oil",
            SHORT_SINE
                .replace(
                    "mechanics = \"analytic\"",
                    "mechanics = \"analytic\"\nactuator = \"hydraulic\"",
                )
                .replace("kind = \"pid\"", "kind = \"adaptive-backstepping\""),
            "needs plant.actuator = \"paper\"",
        ),
        (
            "valve-on-paper",
            SHORT_SINE.replace(
                "[criteria]",
                "[[faults]]\nat_s = 1.0\nkind = \"stuck-valve\"\nleg = 2\n[criteria]",
            ),
            "needs plant.actuator = \"hydraulic\"",
        ),
        (
            "adaptive-rate-on-pid",
            SHORT_SINE.replace("[controller]\nkind = \"pid\"", "[controller]\nkind = \"pid\"\nadaptive_rigid_body_rate = 0.1"),
            "field `controller.adaptive_rigid_body_rate` = 0.1: applies to kind = \"adaptive-backstepping\" only",
        ),
        (
            "negative-rate",
            SHORT_SINE.replace(
                "[controller]\nkind = \"pid\"",
                "[controller]\nkind = \"adaptive-backstepping\"\nadaptive_stiffness_rate_n_per_m3 = -1.0",
            ),
            "field `controller.adaptive_stiffness_rate_n_per_m3` = -1",
        ),
        (
            "missing-hydraulics",
            SHORT_SINE.replace(
                "mechanics = \"analytic\"",
                "mechanics = \"analytic\"\nactuator = \"hydraulic\"\nhydraulics = \"nowhere.toml\"",
            ),
            "nowhere.toml",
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
        (
            "header",
            format!("time,x,y,z\n{good}"),
            Some("header.csv:1: header"),
        ),
        (
            "text",
            format!("{header}0.00,0,0,0,0,0,0\n0.01,0,abc,0,0,0,0\n"),
            Some("text.csv:3: y_mm = \"abc\""),
        ),
        (
            "uneven",
            format!("{header}0.00,0,0,0,0,0,0\n0.01,0,0,0,0,0,0\n0.03,0,0,0,0,0,0\n"),
            Some("breaks the uniform step"),
        ),
        (
            "short",
            format!(
                "{header}{}",
                rows(&|k| format!("{:.2},0,0,0,0,0,0\n", k as f64 * 0.01))
                    .lines()
                    .take(101)
                    .collect::<Vec<_>>()
                    .join("\n")
            ),
            Some("ends at 1 s"),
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

#[test]
fn interrupted_run_still_writes_its_metrics_marked_incomplete() {
    let dir = temp_dir("run_interrupt");
    let scenario = write_scenario(
        &dir,
        "long",
        &SHORT_SINE.replace("duration_s = 3.0", "duration_s = 120.0"),
    );
    let out = dir.join("out");
    let mut child = Command::new(env!("CARGO_BIN_EXE_stewart"))
        .args([
            "run",
            scenario.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let status = child.wait().unwrap();
    assert!(
        status.code().is_some(),
        "exited by itself after parking, not killed by the signal"
    );
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(m["complete"], false);
    assert_eq!(m["outcome"], "interrupted");
    assert!(m["simulated_s"].as_f64().unwrap() < 120.0);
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

const SWEEP_BASE: &str = r#"
[scenario]
name = "sw"
duration_s = 2.0
[plant]
mechanics = "analytic"
[payload]
mass_kg = 500.0
[trajectory]
kind = "table2-circle"
[controller]
kind = "pid"
[criteria]
rms_leg_error_mm = 1.0
"#;

fn csv_rows(path: &Path) -> Vec<String> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(str::to_owned)
        .collect()
}

#[test]
fn a_sweep_declared_in_the_file_runs_without_flags_and_bad_ones_are_named() {
    let dir = temp_dir("sweep_in_file");
    let text =
        format!("{SWEEP_BASE}\n[sweep]\nvary = [\"payload_kg=0..500:2\", \"f=0.25..0.5:2\"]\n");
    let scenario = write_scenario(&dir, "declared", &text);
    let out = dir.join("out");
    let o = stewart(&[
        "sweep",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let rows = csv_rows(&out.join("sweep.csv"));
    assert_eq!(rows.len(), 1 + 4, "{rows:?}");
    assert!(rows[0].starts_with("run,payload_kg,f,pass"));
    let bad = write_scenario(
        &dir,
        "bad-sweep",
        &format!("{SWEEP_BASE}\n[sweep]\nvary = [\"mass=0..500:2\"]\n"),
    );
    let o = stewart(&[
        "run",
        bad.to_str().unwrap(),
        "--out",
        dir.join("bad").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("bad-sweep.toml") && e.contains("sweep.vary[0]") && e.contains("\"mass\""),
        "{e}"
    );
}

#[test]
fn sweep_runs_the_grid_and_shards_merge_back_to_it() {
    let dir = temp_dir("sweep");
    let scenario = write_scenario(&dir, "sw", SWEEP_BASE);
    let s = scenario.to_str().unwrap();
    let full = dir.join("full");
    let o = stewart(&[
        "sweep",
        s,
        "--vary",
        "payload_kg=0..500:3",
        "--vary",
        "f=0.25..0.5:2",
        "--out",
        full.to_str().unwrap(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        stderr(&o)
    );
    let rows = csv_rows(&full.join("sweep.csv"));
    assert_eq!(rows.len(), 1 + 6, "{rows:?}");
    assert!(rows[0].starts_with("run,payload_kg,f,pass"));
    assert!(
        rows[1].starts_with("0,0,0.25,true") && rows[6].starts_with("5,500,0.5,true"),
        "{rows:?}"
    );
    for i in 0..6 {
        assert!(full.join(format!("run-{i:04}/metrics.json")).exists());
    }
    // Two shards, merged, give the same table.
    let shards = dir.join("shards");
    for k in ["1/2", "2/2"] {
        let o = stewart(&[
            "sweep",
            s,
            "--vary",
            "payload_kg=0..500:3",
            "--vary",
            "f=0.25..0.5:2",
            "--shard",
            k,
            "--out",
            shards.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    }
    let merged = dir.join("merged");
    let o = stewart(&[
        "sweep",
        "--merge",
        shards.join("sweep-shard-1-of-2.csv").to_str().unwrap(),
        shards.join("sweep-shard-2-of-2.csv").to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let strip = |rows: Vec<String>| {
        rows.into_iter()
            .map(|r| r.rsplit_once(',').unwrap().0.to_string())
            .collect::<Vec<_>>()
    };
    assert_eq!(
        strip(csv_rows(&merged.join("sweep.csv"))),
        strip(rows),
        "everything but the wall-clock column agrees"
    );
}

#[test]
fn adaptation_rates_are_swept_and_reach_the_controller() {
    let dir = temp_dir("sweep_gamma");
    let adaptive = SWEEP_BASE.replace("kind = \"pid\"", "kind = \"adaptive-backstepping\"");
    let scenario = write_scenario(&dir, "sw", &adaptive);
    let out = dir.join("out");
    let o = stewart(&[
        "sweep",
        scenario.to_str().unwrap(),
        "--vary",
        "gamma_r=0..0.3:2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let rows = csv_rows(&out.join("sweep.csv"));
    assert_eq!(rows.len(), 1 + 2, "{rows:?}");
    assert!(rows[0].starts_with("run,gamma_r,pass"), "{rows:?}");
    // No adaptation and γ_r = 0.3 fly differently: the figures after the
    // varied value differ (the last column, the real-time factor, aside).
    let figures = |row: &str| {
        let cols: Vec<&str> = row.split(',').collect();
        cols[3..cols.len() - 1].join(",")
    };
    assert_ne!(figures(&rows[1]), figures(&rows[2]), "{rows:?}");
    // On another controller the rate means nothing: refused before any run.
    let pid = write_scenario(&dir, "pid", SWEEP_BASE);
    let o = stewart(&[
        "sweep",
        pid.to_str().unwrap(),
        "--vary",
        "gamma_r=0..0.3:2",
        "--out",
        dir.join("bad").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("pid.toml") && stderr(&o).contains("not adaptive-backstepping"),
        "{}",
        stderr(&o)
    );
    assert!(!dir.join("bad").exists());
}

#[test]
fn monte_carlo_sweep_is_deterministic_per_seed_and_checks_every_run_first() {
    let dir = temp_dir("sweep_mc");
    let scenario = write_scenario(&dir, "sw", SWEEP_BASE);
    let s = scenario.to_str().unwrap();
    let run_mc = |out: &str| {
        let o = stewart(&[
            "sweep",
            s,
            "--vary",
            "payload_kg=100..400:1",
            "--monte-carlo",
            "3",
            "--seed",
            "9",
            "--out",
            dir.join(out).to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        csv_rows(&dir.join(out).join("sweep.csv"))
            .into_iter()
            .map(|r| r.split(',').take(2).collect::<Vec<_>>().join(","))
            .collect::<Vec<_>>()
    };
    let (a, b) = (run_mc("a"), run_mc("b"));
    assert_eq!(a, b);
    assert_eq!(a.len(), 4);
    // A varied value out of range stops the sweep before any run.
    let o = stewart(&[
        "sweep",
        s,
        "--vary",
        "payload_kg=0..5000:2",
        "--out",
        dir.join("bad").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("payload_kg = 5000"), "{}", stderr(&o));
    assert!(!dir.join("bad").exists());
}
