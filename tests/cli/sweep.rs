//! `sweep`: grids, shards and merges, Monte Carlo, declared sweeps.

use std::path::Path;

use crate::util::{assert_exit, stderr, stewart, temp_dir, write_scenario};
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
    assert_exit(&o, 0);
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

/// Issue 20: Ctrl-C during a sweep parks the runs in progress, starts no
/// new one, writes the table with what ran, and exits 3.
#[test]
fn an_interrupted_sweep_parks_its_runs_and_writes_its_partial_table() {
    let dir = temp_dir("sweep_interrupt");
    let scenario = write_scenario(
        &dir,
        "long",
        &crate::util::SHORT_SINE.replace("duration_s = 3.0", "duration_s = 60.0"),
    );
    let out = dir.join("out");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_stewart"))
        .args([
            "sweep",
            scenario.to_str().unwrap(),
            "--vary",
            "payload_kg=0..500:6",
            "--out",
            out.to_str().unwrap(),
        ])
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1000));
    let killed = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    assert_eq!(child.wait().unwrap().code(), Some(3));
    let rows = csv_rows(&out.join("sweep.csv"));
    assert_eq!(rows.len(), 1 + 6, "{rows:?}");
    let outcome = rows[0].split(',').position(|c| c == "outcome").unwrap();
    let outcomes: Vec<&str> = rows[1..]
        .iter()
        .map(|r| r.split(',').nth(outcome).unwrap())
        .collect();
    assert!(
        outcomes
            .iter()
            .all(|o| ["completed", "interrupted", "not-run"].contains(o)),
        "{outcomes:?}"
    );
    assert!(outcomes.iter().any(|o| *o != "completed"), "{outcomes:?}");
    // A run that was stopped parked and wrote its metrics, marked so.
    for (i, o) in outcomes.iter().enumerate() {
        let metrics = out.join(format!("run-{i:04}/metrics.json"));
        assert_eq!(metrics.exists(), *o != "not-run", "run {i}: {o}");
    }
}
