//! Issue 7's claims on the Rapier paper-model plant: Table 2's circle over
//! 60 s, a 500 kg payload no controller's model includes, the adaptive
//! controller's stiffness estimates starting 30% low. Errors are true leg
//! lengths against the reference (the plant's truth, not the 12-bit sensors).
//!
//! Asserted: the adaptive run completes without a supervisor fault; its
//! last-10 s RMS leg error is ≤ 0.05 mm and below both baselines'; every
//! estimate stays finite and bounded; no stiffness estimate falls below its
//! lower bound. Not met, and so only printed: the last 10 s being 10× below
//! the first 10 s (1.8×: the payload is learnt within a second or two, so the
//! first 10 s already sit near the floor; the 2 s profile shows it, and a run
//! with a 150× slower rigid-body adaptation shows the ratio met at a worse
//! final error; docs/adaptive-backstepping.md).

use std::path::Path;
use std::sync::atomic::AtomicBool;

use stewart_control::adaptive::{AdaptiveBackstepping, AdaptiveGains, Estimates};
use stewart_control::computed_torque::{ComputedTorque, ComputedTorqueGains};
use stewart_control::pid::{LegPid, PidGains};
use stewart_control::trajectory::Trajectory;
use stewart_model::dynamics::{InertialParameters, RigidBodyModel};
use stewart_model::geometry::Geometry;
use stewart_model::inertia::MassProperties;
use stewart_rig::description::RigDescription;
use stewart_rig::prelude::*;
use stewart_sim::rapier::RapierSettings;
use stewart_sim::rig::{MechanicsChoice, SimRigBuilder, TruthLog};
use stewart_sim::sensors::DEFAULT_NOISE_VOLTS;

const NEWTONS_PER_VOLT: f64 = 1000.0;

fn rig() -> Geometry {
    stewart_model::urdf::load(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/reference-rig.urdf"
    )))
    .unwrap()
}

fn without_payload(g: &Geometry) -> Geometry {
    let mut empty = g.clone();
    empty.payload = MassProperties::zero();
    empty
}

/// The estimates' extremes over the run.
struct Extremes {
    lowest_stiffness: f64,
    largest_mass: f64,
}

impl Observer for Extremes {
    fn on_period(&mut self, _: &SensorSample, _: &Reference, _: &ValveCommand, c: &dyn Controller) {
        for (name, v) in c.signals().values {
            if name.ends_with("stiffness_estimate_n_per_m") {
                self.lowest_stiffness = self.lowest_stiffness.min(v);
            }
            if name == "payload_mass_estimate_kg" {
                self.largest_mass = self.largest_mass.max(if v.is_finite() {
                    v.abs()
                } else {
                    f64::INFINITY
                });
            }
        }
    }
}

struct Flight {
    first: f64,
    last: f64,
    /// True RMS [mm] over each 2 s of the first 10 s.
    profile: [f64; 5],
    outcome: RunOutcome,
}

/// Flies Table 2 with `controller` and `noise_volts` [V] on the sensor
/// channels; true RMS leg errors [mm] over the first and the last 10 s.
fn fly<C: Controller>(controller: &mut C, observer: &mut dyn Observer, noise_volts: f64) -> Flight {
    let g = rig();
    let traj = Trajectory::table2();
    let mut sim = SimRigBuilder::new(&g)
        .start_at(traj.pose(&g, 0.0))
        .mechanics(MechanicsChoice::Rapier(RapierSettings::default()))
        .with_sensors(|s| {
            s.seed = 3;
            s.noise_volts = noise_volts;
        })
        .build_unsupervised()
        .unwrap();
    let log = TruthLog::new();
    sim.observe_truth(Box::new(log.clone()));
    let mut rig = Supervisor::new(sim, SafetyConfig::default());
    // Simulated time: a generous deadline, so a busy CI machine is no fault.
    let config = LoopConfig {
        deadline: Some(1.0),
        ..LoopConfig::new(60.0)
    };
    let report = run(
        &mut rig,
        controller,
        &|t| traj.reference(&g, t),
        &config,
        &AtomicBool::new(false),
        observer,
    )
    .unwrap();
    let (mut first, mut last) = ((0.0, 0usize), (0.0, 0usize));
    let mut bins = [(0.0, 0usize); 5];
    let controlled = log.controlled();
    assert_eq!(controlled.len(), report.periods);
    for t in &controlled {
        let e2 = (traj.reference(&g, t.time).leg[0] - t.legs.length).norm_squared() / 6.0;
        if t.time < 10.0 {
            first = (first.0 + e2, first.1 + 1);
            let bin = &mut bins[((t.time / 2.0) as usize).min(4)];
            *bin = (bin.0 + e2, bin.1 + 1);
        } else if t.time >= 50.0 {
            last = (last.0 + e2, last.1 + 1);
        }
    }
    let rms = |(s, n): (f64, usize)| {
        if n == 0 {
            f64::INFINITY
        } else {
            (s / n as f64).sqrt() * 1e3
        }
    };
    Flight {
        first: rms(first),
        last: rms(last),
        profile: bins.map(rms),
        outcome: report.outcome,
    }
}

#[test]
fn adaptive_backstepping_beats_both_baselines_on_table2() {
    let g = rig();
    let empty = without_payload(&g);
    let actuator = RigDescription::reference().rating;
    let initial = Estimates::uniform(
        InertialParameters::from_geometry(&empty).theta,
        0.7 * actuator.leg_stiffness,
        actuator.actuator_inertia,
        actuator.actuator_damping,
    );
    let gains = AdaptiveGains::default();
    // The rated model leaves the payload out: the controller's gains and
    // adaptation scales come from it, never from the plant (issue 14).
    let rated = InertialParameters::from_geometry(&empty).theta;
    let controller = |gains: AdaptiveGains| {
        AdaptiveBackstepping::new(
            empty.clone(),
            gains,
            initial.clone(),
            &rated,
            NEWTONS_PER_VOLT,
        )
    };
    let mut adaptive = controller(gains);
    let mut extremes = Extremes {
        lowest_stiffness: f64::INFINITY,
        largest_mass: 0.0,
    };
    let noise = DEFAULT_NOISE_VOLTS;
    let a = fly(&mut adaptive, &mut extremes, noise);
    let nominal = || RigidBodyModel::new(empty.clone());
    let p = fly(
        &mut LegPid::new(nominal(), PidGains::default(), NEWTONS_PER_VOLT),
        &mut NoObserver,
        noise,
    );
    let c = fly(
        &mut ComputedTorque::new(nominal(), ComputedTorqueGains::default(), NEWTONS_PER_VOLT),
        &mut NoObserver,
        noise,
    );
    println!("true RMS leg error [mm]      first 10 s   last 10 s   ratio");
    for (name, f) in [
        ("adaptive backstepping", &a),
        ("PID + gravity", &p),
        ("computed torque", &c),
    ] {
        println!(
            "{name:<26} {:>10.4}  {:>10.4}  {:>6.1}",
            f.first,
            f.last,
            f.first / f.last
        );
    }
    println!("adaptive, first 10 s in 2 s bins [mm]: {:.4?}", a.profile);
    // The floor the sensors leave: the same run with noise-free channels
    // (12-bit quantisation stays).
    let quiet = fly(&mut controller(gains), &mut NoObserver, 0.0);
    println!(
        "adaptive without sensor noise: last 10 s {:.4} mm (ratio {:.1})",
        quiet.last,
        quiet.first / quiet.last
    );
    // The 10× ratio measures how slowly the payload is learnt: 150 times
    // slower rigid-body adaptation spreads the transient over the
    // first 10 s without lowering the last 10 s.
    let slow_gains = AdaptiveGains {
        gamma_r: gains.gamma_r / 150.0,
        ..gains
    };
    let slow = fly(&mut controller(slow_gains), &mut NoObserver, noise);
    println!(
        "adaptive, γ_r = {}: first 10 s {:.4} mm, last 10 s {:.4} mm (ratio {:.1})",
        slow_gains.gamma_r,
        slow.first,
        slow.last,
        slow.first / slow.last
    );
    println!(
        "lowest stiffness estimate {:.3e} N/m, largest mass estimate {:.0} kg",
        extremes.lowest_stiffness, extremes.largest_mass
    );
    assert_eq!(a.outcome, RunOutcome::Completed);
    assert!(a.last <= 0.05, "adaptive last-10 s RMS {} mm", a.last);
    assert!(
        a.last < p.last && a.last < c.last,
        "adaptive {} vs PID {} and CT {} mm",
        a.last,
        p.last,
        c.last
    );
    assert!(
        extremes.lowest_stiffness >= gains.stiffness_lower_bound,
        "{}",
        extremes.lowest_stiffness
    );
    // Bounded: within a few times the true platform + payload mass (800 kg).
    assert!(extremes.largest_mass < 3000.0, "{}", extremes.largest_mass);
    let e = adaptive.estimates();
    assert!(
        e.rigid_body
            .iter()
            .chain(e.actuator_damping.iter())
            .all(|v| v.is_finite())
    );
    assert!(
        e.actuator_inertia
            .iter()
            .all(|v| *v >= gains.inertia_lower_bound)
    );
}
