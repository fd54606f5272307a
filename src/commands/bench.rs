//! `stewart bench`: one table of the bench's own performance figures.
//!
//! Each figure is the median of 15 timed batches (each about 20 ms of
//! work) after a warm-up batch, on the reference rig, single-threaded.

use std::hint::black_box;
use std::process::ExitCode;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use anyhow::Result;
use nalgebra::{Vector3, Vector6};
use stewart_app::perf::{
    PlantPeriod, adaptive_controller, controller_case, pid_controller, plant_cases,
};
use stewart_model::dynamics::RigidBodyModel;
use stewart_model::kinematics::{ForwardKinematics, leg_lengths};
use stewart_model::pose::Twist;
use stewart_rig::controller::Controller;
use stewart_rig::sample::SensorSample;

use crate::args::ModelArg;
use stewart_app::recording::{DEFAULT_RATE, RecordingOptions, RerunTarget};
use stewart_app::runner::{RunHooks, run_scenario};
use stewart_app::scenario::Scenario;

/// Flags of `stewart bench`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub model: ModelArg,
    /// Print JSON: an array of `{name, seconds_per_call, target_seconds,
    /// real_time_factor}`, and for the recording `{name, share, target_share}`.
    #[arg(long)]
    pub json: bool,
}

/// Median time per call [s] of `f`.
fn time_per_call(mut f: impl FnMut()) -> f64 {
    let mut calls = 1usize;
    loop {
        let start = Instant::now();
        for _ in 0..calls {
            f();
        }
        if start.elapsed().as_secs_f64() > 0.02 {
            break;
        }
        calls *= 2;
    }
    let mut samples: Vec<f64> = (0..15)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..calls {
                f();
            }
            start.elapsed().as_secs_f64() / calls as f64
        })
        .collect();
    samples.sort_by(f64::total_cmp);
    samples[samples.len() / 2]
}

/// Share of run time [–] that saving a Rerun recording adds to the
/// paper circle (10 s, Rapier, adaptive): the median of three runs each way.
fn recording_overhead() -> Result<f64> {
    let dir = std::env::temp_dir().join(format!("stewart-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let file = dir.join("paper-circle.toml");
    let text = include_str!("../../scenarios/paper-circle.toml");
    anyhow::ensure!(
        text.contains("duration_s = 60.0"),
        "scenarios/paper-circle.toml no longer says duration_s = 60.0"
    );
    // Ten seconds, judged over all of it (the verdict does not matter here).
    let short = text
        .replace("duration_s = 60.0", "duration_s = 10.0")
        .replace("window_start_s = 50.0", "window_start_s = 0.0");
    std::fs::write(&file, short)?;
    let scenario = Scenario::load(&file)?;
    let stop = AtomicBool::new(false);
    let recording = RecordingOptions {
        target: RerunTarget::Save(dir.join("run.rrd")),
        rate: DEFAULT_RATE,
    };
    let timed = |with: Option<&RecordingOptions>| -> Result<f64> {
        let mut times = Vec::new();
        for _ in 0..3 {
            let start = Instant::now();
            let mut hooks = RunHooks {
                observer: None,
                recording: with,
                realtime: false,
            };
            run_scenario(&scenario, &dir.join("out"), &stop, &mut hooks)?;
            times.push(start.elapsed().as_secs_f64());
        }
        times.sort_by(f64::total_cmp);
        Ok(times[1])
    };
    let without = timed(None)?;
    let with = timed(Some(&recording))?;
    std::fs::remove_dir_all(&dir)?;
    Ok(with / without - 1.0)
}

/// Runs the command.
pub fn run(args: &Args) -> Result<ExitCode> {
    let g = args.model.load()?;
    let model = RigidBodyModel::new(g.clone());
    let pose = g
        .neutral_pose
        .offset_by(&Vector6::new(0.05, -0.04, 0.03, 0.05, 0.04, -0.1));
    let previous = pose.offset_by(&Vector6::new(5e-4, 0.0, -3e-4, 1e-3, 0.0, 5e-4));
    let lengths = leg_lengths(&g, &pose);
    let twist = Twist {
        linear: Vector3::new(0.1, -0.2, 0.05),
        angular: Vector3::new(0.3, 0.1, -0.2),
    };
    let nu = Vector6::new(0.1, -0.1, 0.05, 0.0, 0.02, -0.03);
    let fk = ForwardKinematics::default();
    let case = controller_case(&g);
    let (sample, reference) = (case.sample, case.reference);
    let mut adaptive = adaptive_controller(&g);
    let mut pid = pid_controller(&g);
    let mut time = sample.time;
    let mut rows: Vec<(&str, f64, Option<f64>, bool)> = vec![
        (
            "ik: pose -> six leg lengths",
            time_per_call(|| {
                black_box(leg_lengths(&g, black_box(&pose)));
            }),
            Some(1e-6),
            false,
        ),
        (
            "fk: from the previous solution",
            time_per_call(|| drop(black_box(fk.solve(&g, &lengths, &previous)))),
            Some(20e-6),
            false,
        ),
        (
            "dynamics: M, C, G and Y together",
            time_per_call(|| {
                drop(black_box(
                    model.terms_and_regressor(&pose, &twist, &nu, &nu),
                ))
            }),
            Some(5e-6),
            false,
        ),
        (
            "controller: adaptive backstepping update",
            time_per_call(|| {
                time += 1e-3;
                black_box(adaptive.update(&SensorSample { time, ..sample }, &reference));
            }),
            Some(20e-6),
            false,
        ),
        (
            "controller: PID update",
            time_per_call(|| {
                black_box(pid.update(&sample, &reference));
            }),
            None,
            false,
        ),
    ];
    for plant in plant_cases(&g) {
        let mut rig = PlantPeriod::start(&plant)?;
        rows.push((
            plant.description,
            time_per_call(|| {
                black_box(rig.run_one());
            }),
            plant.target_factor.map(|f| 1e-3 / f),
            true,
        ));
    }
    // The recording's cost is a share of a real run, not a time per call.
    let overhead = recording_overhead()?;
    const OVERHEAD_TARGET: f64 = 0.20;
    if args.json {
        let out: Vec<_> = rows
            .iter()
            .map(|(name, t, target, plant)| {
                serde_json::json!({
                    "name": name,
                    "seconds_per_call": t,
                    "target_seconds": target,
                    "real_time_factor": if *plant { Some(1e-3 / t) } else { None },
                })
            })
            .chain(std::iter::once(serde_json::json!({
                "name": "recording: Rerun save, share of run time",
                "share": overhead,
                "target_share": OVERHEAD_TARGET,
            })))
            .collect();
        println!("{}", serde_json::to_string_pretty(&out)?);
        return Ok(ExitCode::SUCCESS);
    }
    println!(
        "{:<44} {:>12} {:>12} {:>8}",
        "figure", "time", "target", "met"
    );
    for (name, t, target, plant) in &rows {
        let shown = if *plant {
            format!("{:.0}x RT", 1e-3 / t)
        } else {
            format!("{:.2} µs", t * 1e6)
        };
        let goal = match (target, plant) {
            (Some(g), true) => format!("{:.0}x RT", 1e-3 / g),
            (Some(g), false) => format!("{:.2} µs", g * 1e6),
            (None, _) => "-".to_string(),
        };
        let met = target.map_or("-", |g| if *t <= g { "yes" } else { "no" });
        println!("{name:<44} {shown:>12} {goal:>12} {met:>8}");
    }
    println!(
        "{:<44} {:>12} {:>12} {:>8}",
        "recording: Rerun save, share of run time",
        format!("{:.0}%", overhead * 100.0),
        format!("≤ {:.0}%", OVERHEAD_TARGET * 100.0),
        if overhead <= OVERHEAD_TARGET {
            "yes"
        } else {
            "no"
        }
    );
    Ok(ExitCode::SUCCESS)
}
