//! A controller of your own on the bench, written against the library API
//! only: a sliding-mode law on the scenario's rated model, run on shipped
//! scenarios and compared with the built-in controllers exactly as
//! `stewart compare` does (docs/your-controller.md).
//!
//! ```text
//! cargo run --release -p stewart-app --example sliding_mode -- \
//!     scenarios/paper-circle.toml scenarios/flow-limited-circle.toml
//! ```

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use anyhow::Result;
use nalgebra::Vector6;
use stewart_app::compare::{self, Comparison, Custom};
use stewart_app::scenario::{ControllerKind, Scenario};
use stewart_control::estimator::PoseEstimator;
use stewart_model::dynamics::RigidBodyModel;
use stewart_rig::controller::{Controller, Reference, Signals};
use stewart_rig::sample::{SensorSample, ValveCommand};

/// Gains of the law.
#[derive(Debug, Clone, Copy)]
struct Gains {
    /// Sliding surface slope `Λ` [1/s]: `s = ė + Λ e`.
    lambda: f64,
    /// Linear gain on `s` [N·s/m].
    k: f64,
    /// Switching gain [N], against what the rated model misses.
    eta: f64,
    /// Boundary layer [m/s]: `sat(s/φ)` in place of `sign(s)`, so the
    /// command does not chatter on the sensors' noise.
    phi: f64,
}

/// `τ = M̂(q̈_d + Λė) + Ĉq̇ + Ĝ + K s + η sat(s/φ)` per leg, on the rated
/// model at the pose forward kinematics gives from the measured legs.
struct SlidingMode {
    gains: Gains,
    model: RigidBodyModel,
    estimator: PoseEstimator,
    newtons_per_volt: f64,
    last_s: Vector6<f64>,
}

impl SlidingMode {
    /// For `scenario`: its rated model (never the plant) and the amplifier
    /// gain it declares.
    fn for_scenario(scenario: &Scenario) -> Self {
        let gains = Gains {
            lambda: 30.0,
            k: 3.0e4,
            eta: 500.0,
            phi: 2e-3,
        };
        Self {
            gains,
            model: RigidBodyModel::new(scenario.rated_geometry.clone()),
            estimator: PoseEstimator::new(scenario.rated_geometry.clone()),
            newtons_per_volt: scenario.newtons_per_volt,
            last_s: Vector6::zeros(),
        }
    }
}

impl Controller for SlidingMode {
    fn update(&mut self, sample: &SensorSample, r: &Reference) -> ValveCommand {
        let g = self.gains;
        let (pose, twist) = self.estimator.update(&sample.leg_length, &sample.leg_rate);
        let Ok(t) = self.model.leg_space_terms(&pose, &twist) else {
            // A singular pose: a non-finite command makes the supervisor park.
            return ValveCommand {
                volts: Vector6::repeat(f64::NAN),
            };
        };
        let e = r.leg[0] - sample.leg_length;
        let e_dot = r.leg[1] - sample.leg_rate;
        let s = e_dot + e * g.lambda;
        let switching = s.map(|v| g.eta * (v / g.phi).clamp(-1.0, 1.0));
        let force = t.mass * (r.leg[2] + e_dot * g.lambda)
            + t.coriolis * t.leg_rates
            + t.gravity
            + s * g.k
            + switching;
        self.last_s = s;
        ValveCommand {
            volts: force / self.newtons_per_volt,
        }
    }

    fn reset(&mut self) {
        self.estimator.reset();
        self.last_s = Vector6::zeros();
    }

    /// The sliding variable per leg reaches the recording and the metrics'
    /// observers under these names.
    fn signals(&self) -> Signals {
        let mut signals = Signals::default();
        for (i, s) in self.last_s.iter().enumerate() {
            signals.push(format!("leg{}/sliding_m_per_s", i + 1), *s);
        }
        signals
    }
}

fn main() -> Result<()> {
    let mut args: Vec<PathBuf> = std::env::args().skip(1).map(PathBuf::from).collect();
    let out = match args.iter().position(|a| a == Path::new("--out")) {
        Some(i) => {
            let dir = args.get(i + 1).cloned().unwrap_or_else(|| "out".into());
            args.drain(i..(i + 2).min(args.len()));
            dir
        }
        None => PathBuf::from("out"),
    };
    if args.is_empty() {
        args = vec![
            "scenarios/paper-circle.toml".into(),
            "scenarios/flow-limited-circle.toml".into(),
        ];
    }
    let mine = Custom {
        name: "sliding-mode".into(),
        build: Arc::new(|s: &Scenario| {
            Box::new(SlidingMode::for_scenario(s)) as Box<dyn Controller>
        }),
    };
    for path in &args {
        // Loaded and checked exactly as `stewart run` loads it.
        let base = Scenario::load(path)?;
        // The built-in controllers this plant takes, beside mine.
        let builtins: Vec<ControllerKind> = ControllerKind::ALL
            .into_iter()
            .filter(|k| base.with_controller(*k).is_ok())
            .collect();
        let entries =
            compare::plan_with(&base, std::slice::from_ref(&mine), &builtins, &[], None, 0)?;
        let dir = out.join(format!("{}-sliding-mode", base.name));
        let rows = compare::run_all(&entries, &dir, false, &AtomicBool::new(false), &|| {})?;
        let table = Comparison::new(&[], &rows);
        table.write(&dir)?;
        println!("{}:", base.name);
        for (entry, metrics) in &rows {
            let f = compare::figures(metrics);
            println!(
                "  {:<22} pass {:<5}  worst leg RMS {:>9.4} mm  command step {:>6.3} V",
                entry.controller,
                metrics["pass"].as_bool().unwrap_or(false),
                f[0].unwrap_or(f64::NAN),
                f[4].unwrap_or(f64::NAN)
            );
        }
    }
    Ok(())
}
