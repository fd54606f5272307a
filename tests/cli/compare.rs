//! `compare`: every controller on the same plant, seed and sensors, side by
//! side, per cell of a sweep; controllers the plant cannot take refused.

use crate::util::{json, stderr, stewart, temp_dir, write_scenario};

const BASE: &str = r#"
[scenario]
name = "cmp"
duration_s = 2.0
seed = 4
[plant]
mechanics = "analytic"
[trajectory]
kind = "axis-sine"
axis = "heave"
amplitude_mm = 10.0
frequency_hz = 0.5
blend_s = 0.5
[controller]
kind = "adaptive-backstepping"
[criteria]
rms_leg_error_mm = 1.0
"#;

#[test]
fn every_controller_flies_every_cell_and_the_table_is_written() {
    let dir = temp_dir("compare_cells");
    let scenario = write_scenario(&dir, "cmp", BASE);
    let out = dir.join("out");
    let o = stewart(&[
        "compare",
        scenario.to_str().unwrap(),
        "--vary",
        "payload_kg=0..500:2",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let table = json(&o);
    let rows = table["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2 * 4);
    assert_eq!(table["complete"], true);
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row["cell"], i / 4);
        assert_eq!(row["payload_kg"], if i < 4 { 0.0 } else { 500.0 });
        assert_eq!(
            row["controller"],
            [
                "adaptive-backstepping",
                "adaptive-fixed",
                "pid",
                "computed-torque"
            ][i % 4]
        );
        assert!(row["worst_rms_leg_error_mm"].as_f64().unwrap() > 0.0);
        assert!(row["command_rms_step_v"].as_f64().is_some());
    }
    // Each run's own outputs, and the same table as CSV.
    let metrics = out.join("cell-0001/pid/metrics.json");
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&metrics).unwrap()).unwrap();
    assert_eq!(m["scenario"], "cmp-0001-pid");
    let csv = std::fs::read_to_string(out.join("compare.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert!(lines[0].starts_with("cell,payload_kg,controller,pass,outcome,worst_rms_leg_error_mm"));
    assert_eq!(lines.len(), 9);
    // The same cell, plant and start for each controller: after the first
    // period the legs are where they started whatever the command did
    // (time, desired and true length of leg 1; the forces are the
    // controllers' own).
    let first = |c: &str| {
        let text =
            std::fs::read_to_string(out.join(format!("cell-0000/{c}/timeseries.csv"))).unwrap();
        let row = text.lines().nth(1).unwrap().to_owned();
        row.split(',').take(3).collect::<Vec<_>>().join(",")
    };
    assert_eq!(first("pid"), first("computed-torque"));
    assert_eq!(first("pid"), first("adaptive-backstepping"));
}

#[test]
fn a_controller_the_plant_cannot_take_is_refused_before_anything_runs() {
    let dir = temp_dir("compare_refused");
    let hydraulic = BASE
        .replace(
            "mechanics = \"analytic\"",
            "mechanics = \"analytic\"\nactuator = \"hydraulic\"",
        )
        .replace(
            "kind = \"adaptive-backstepping\"",
            "kind = \"pid\"\nnewtons_per_volt = 150000.0",
        );
    let scenario = write_scenario(&dir, "hyd", &hydraulic);
    let out = dir.join("out");
    let o = stewart(&[
        "compare",
        scenario.to_str().unwrap(),
        "--controllers",
        "pid,adaptive-backstepping",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("controller.kind") && e.contains("needs plant.actuator = \"paper\""),
        "{e}"
    );
    assert!(!out.exists(), "nothing ran");
    let o = stewart(&[
        "compare",
        scenario.to_str().unwrap(),
        "--controllers",
        "lqr",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--controllers \"lqr\""));
}
