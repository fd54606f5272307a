//! Rerun recordings (issue 9), read back with Rerun's own decoder: the
//! expected entities, timeline and sample counts, and a readable recording
//! of a run the supervisor aborted.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use crate::util::{SHORT_SINE, stewart, temp_dir};

use rerun::StoreKind;
use rerun::external::re_log_encoding::DecoderApp;
use rerun::log::{Chunk, LogMsg};

/// The shared short scenario, 2 s long.
fn short_sine() -> String {
    SHORT_SINE.replace("duration_s = 3.0", "duration_s = 2.0")
}

/// What a recording holds: rows per entity on the timeline (static rows
/// apart), the timelines seen, and whether a blueprint came with it.
#[derive(Debug, Default)]
struct Contents {
    rows: BTreeMap<String, usize>,
    /// Per entity, its `sim_time` stamps [s], sorted.
    times: BTreeMap<String, Vec<f64>>,
    static_entities: BTreeSet<String>,
    timelines: BTreeSet<String>,
    blueprint: bool,
}

fn read(path: &Path) -> Contents {
    let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut contents = Contents::default();
    for msg in DecoderApp::decode_eager(std::io::BufReader::new(file)).expect("an rrd stream") {
        let msg = msg.expect("every message decodes");
        if msg.store_id().kind() == StoreKind::Blueprint {
            contents.blueprint = true;
            continue;
        }
        if let LogMsg::ArrowMsg(_, arrow) = msg {
            let chunk = Chunk::from_arrow_msg(&arrow).expect("a chunk");
            let entity = chunk.entity_path().to_string();
            if chunk.is_static() {
                contents.static_entities.insert(entity);
            } else {
                for (name, column) in chunk.timelines() {
                    contents.timelines.insert(name.to_string());
                    if name.as_str() == "sim_time" {
                        let stamps = contents.times.entry(entity.clone()).or_default();
                        stamps.extend(column.times_raw().iter().map(|ns| *ns as f64 * 1e-9));
                    }
                }
                *contents.rows.entry(entity).or_default() += chunk.num_rows();
            }
        }
    }
    for stamps in contents.times.values_mut() {
        stamps.sort_by(f64::total_cmp);
    }
    contents
}

/// Checks `entity` was sampled once per `1/rate` of simulated time [s]
/// (within a 1 ms control period) over `[0, until]`.
fn sampled_at(c: &Contents, entity: &str, rate: f64, until: f64) {
    let stamps = c
        .times
        .get(entity)
        .unwrap_or_else(|| panic!("{entity} missing"));
    let interval = 1.0 / rate;
    assert!(stamps[0] <= interval, "{entity} starts at {}", stamps[0]);
    for w in stamps.windows(2) {
        let gap = w[1] - w[0];
        assert!(
            (gap - interval).abs() <= 1.0e-3 + 1e-9,
            "{entity}: gap {gap} s at {} s",
            w[0]
        );
    }
    let last = stamps[stamps.len() - 1];
    assert!(last >= until - interval - 1e-3, "{entity} ends at {last} s");
}

/// Runs scenario `text` as `name` with `--rerun save=…` and `extra` flags;
/// returns the exit code, the run's folder and what the recording holds.
fn record(name: &str, text: &str, extra: &[&str]) -> (Option<i32>, PathBuf, Contents) {
    let dir = temp_dir(&format!("rerun_{name}"));
    let scenario = dir.join(format!("{name}.toml"));
    std::fs::write(&scenario, text).unwrap();
    let rrd = dir.join(format!("{name}.rrd"));
    let save = format!("save={}", rrd.display());
    let out = dir.join("out");
    let mut args = vec![
        "run",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--rerun",
        &save,
    ];
    args.extend_from_slice(extra);
    let o = stewart(&args);
    assert!(
        o.status.code().is_some(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let code = o.status.code();
    if code != Some(0) {
        eprintln!("{name}: {}", String::from_utf8_lossy(&o.stderr));
    }
    (code, out, read(&rrd))
}

#[test]
fn a_saved_recording_has_the_scene_the_series_and_the_layout() {
    let (code, out, c) = record("save", &short_sine(), &["--rerun-rate", "50"]);
    assert_eq!(code, Some(0));
    // Both sides went through their queues (issue 17) at the 50 Hz asked:
    // 2 s of run and 30 s of parking, 1601 slots a side, each record passed
    // on or counted as dropped (a starved recorder thread may drop; the
    // loop never waits).
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    let count = |key: &str| m["recording"][key].as_u64().unwrap();
    assert_eq!(
        count("records") + count("dropped"),
        2 * 1601,
        "{}",
        m["recording"]
    );
    assert!(c.blueprint, "the default layout travels with the file");
    // sim_time, and the SDK's own wall-clock `log_time`.
    assert!(c.timelines.contains("sim_time"), "{:?}", c.timelines);
    assert!(
        c.timelines
            .iter()
            .all(|t| t == "sim_time" || t == "log_time")
    );
    // 2 s at 50 Hz of simulated time: the control side samples the run (100
    // samples), the plant side the run and the parking after it.
    for entity in ["/legs/length/desired", "/legs/error", "/legs/command"] {
        sampled_at(&c, entity, 50.0, 2.0);
        let rows = c.rows[entity];
        // The command goes on through the parking.
        assert!(
            (100..=101).contains(&rows) || entity == "/legs/command",
            "{entity}: {rows}"
        );
    }
    for entity in [
        "/legs/length/actual",
        "/legs/force",
        "/world/platform",
        "/world/desired",
        "/world/forces",
        "/world/legs",
    ] {
        sampled_at(&c, entity, 50.0, 2.0);
    }
    // The bodies' shapes are static, from the URDF.
    for entity in [
        "/world/base/base_link_visual0",
        "/world/platform/platform_visual0",
        "/world/platform/payload_visual0",
        "/world/desired/visual0",
    ] {
        assert!(
            c.static_entities.contains(entity),
            "{entity} missing: {:?}",
            c.static_entities
        );
    }
    // No hydraulics on the paper model.
    assert!(!c.rows.contains_key("/hydraulics/supply"));
}

#[test]
fn the_adaptive_controller_records_its_estimates_against_the_truth_and_v() {
    let adaptive = short_sine().replace("kind = \"pid\"", "kind = \"adaptive-backstepping\"");
    let (code, _, c) = record("adaptive", &adaptive, &[]);
    assert_eq!(code, Some(0));
    // 2 s at the default 60 Hz.
    for entity in [
        "/controller/lyapunov_measurable",
        "/controller/payload_mass_estimate_kg",
        "/controller/stiffness_estimate",
        "/controller/theta",
    ] {
        sampled_at(&c, entity, 60.0, 2.0);
        let rows = c.rows[entity];
        assert!((120..=121).contains(&rows), "{entity}: {rows} rows");
    }
    for entity in [
        "/truth/payload_mass_estimate_kg",
        "/truth/stiffness",
        "/truth/theta",
    ] {
        sampled_at(&c, entity, 60.0, 2.0);
    }
}

#[test]
fn hydraulic_runs_record_the_pressures() {
    let oil = short_sine().replace(
        "mechanics = \"analytic\"",
        "mechanics = \"analytic\"\nactuator = \"hydraulic\"",
    );
    // The paper-model PID gains do not suit a valve; the verdict does not
    // matter here, only that the run recorded.
    let (code, _, c) = record("hydraulic", &oil, &[]);
    assert!(code.is_some_and(|c| c <= 1));
    for entity in [
        "/hydraulics/pressure_a",
        "/hydraulics/pressure_b",
        "/hydraulics/supply",
    ] {
        assert!(
            c.rows.get(entity).copied().unwrap_or(0) > 0,
            "{entity} missing"
        );
    }
}

#[test]
fn the_recording_of_an_aborted_run_is_readable_and_holds_the_event() {
    // Leg 3's sensor freezes at 1 s; the supervisor stops the run. The
    // recording must end cleanly up to the stop, with the event logged.
    let freeze = short_sine().replace("duration_s = 2.0", "duration_s = 6.0")
        + "[[faults]]\nat_s = 1.0\nkind = \"sensor-freeze\"\nleg = 3\n";
    let (_, out, c) = record("abort", &freeze, &[]);
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(m["complete"], false, "the supervisor stopped the run");
    assert!(c.rows.get("/supervisor/events").copied().unwrap_or(0) >= 1);
    let stopped = m["simulated_s"].as_f64().unwrap();
    // Control-side samples up to the stop, at 60 Hz.
    sampled_at(&c, "/legs/error", 60.0, stopped);
    let rows = c.rows["/legs/error"];
    assert!(
        (rows as f64 - stopped * 60.0).abs() <= 1.0,
        "{rows} rows for {stopped} s"
    );
}

/// The sim-time stamps [s] of `entity` in the messages of a recording that
/// decode, up to the first that does not (a killed run's file ends mid-way).
fn stamps_until_cut(path: &Path, entity: &str) -> Vec<f64> {
    let file = std::fs::File::open(path).unwrap();
    let mut stamps = Vec::new();
    let Ok(messages) = DecoderApp::decode_eager(std::io::BufReader::new(file)) else {
        return stamps;
    };
    for msg in messages.map_while(Result::ok) {
        if let LogMsg::ArrowMsg(_, arrow) = msg {
            let chunk = Chunk::from_arrow_msg(&arrow).expect("a chunk");
            if chunk.entity_path().to_string() == entity {
                for (name, column) in chunk.timelines() {
                    if name.as_str() == "sim_time" {
                        stamps.extend(column.times_raw().iter().map(|ns| *ns as f64 * 1e-9));
                    }
                }
            }
        }
    }
    stamps
}

/// Issue 20 (output that survives): the recording is flushed every simulated
/// second, so a run killed outright leaves a file readable up to then.
#[test]
fn a_killed_run_keeps_its_recording_up_to_its_last_second() {
    let dir = temp_dir("rerun_killed");
    let scenario = dir.join("long.toml");
    std::fs::write(
        &scenario,
        SHORT_SINE.replace("duration_s = 3.0", "duration_s = 120.0"),
    )
    .unwrap();
    let rrd = dir.join("long.rrd");
    let out = dir.join("out");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_stewart"))
        .args([
            "run",
            scenario.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .args(["--rerun", &format!("save={}", rrd.display())])
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Wait (at most a minute) for four simulated seconds of time series,
    // then a little for the recorder's threads, and kill.
    let series = out.join("timeseries.csv");
    let lines = || std::fs::read_to_string(&series).map_or(0, |t| t.lines().count());
    let started = std::time::Instant::now();
    while lines() < 401 && started.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::thread::sleep(std::time::Duration::from_millis(300));
    child.kill().unwrap();
    child.wait().unwrap();
    let stamps = stamps_until_cut(&rrd, "/legs/length/actual");
    let last = stamps.iter().copied().fold(0.0, f64::max);
    assert!(last >= 2.5, "the killed run's recording ends at {last} s");
}

#[test]
fn bad_rerun_targets_are_refused_before_running() {
    let dir = temp_dir("rerun_bad");
    let scenario = dir.join("short.toml");
    std::fs::write(&scenario, short_sine()).unwrap();
    let o = stewart(&["run", scenario.to_str().unwrap(), "--rerun", "tape"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("save=PATH.rrd"));
}

#[test]
fn a_sweep_records_every_run_in_its_own_file() {
    let dir = temp_dir("rerun_sweep");
    let scenario = dir.join("sw.toml");
    std::fs::write(&scenario, short_sine()).unwrap();
    let folder = dir.join("recordings");
    let o = stewart(&[
        "sweep",
        scenario.to_str().unwrap(),
        "--vary",
        "payload_kg=0..500:2",
        "--out",
        dir.join("out").to_str().unwrap(),
        "--rerun",
        &format!("save={}", folder.display()),
    ]);
    assert!(
        o.status.code().is_some_and(|c| c <= 1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    for run in ["short-0000", "short-0001"] {
        let c = read(&folder.join(format!("{run}.rrd")));
        sampled_at(&c, "/legs/error", 60.0, 2.0);
    }
}
