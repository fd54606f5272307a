//! What a run logs as it goes, decimated to the display rate of simulated
//! time: the truth after each period (scene, lengths, forces, pressures,
//! true parameters) and the control side (references, errors, commands,
//! controller signals, supervisor events).

use std::sync::{Arc, Mutex};

use anyhow::Result;
use nalgebra::Vector6;
use rerun::RecordingStream;
use stewart_control::trajectory::Trajectory;
use stewart_model::dynamics::{InertialParameters, PARAMETER_COUNT, Theta};
use stewart_model::geometry::Geometry;
use stewart_rig::offload::{Decimator, Record};
use stewart_rig::prelude::*;
use stewart_sim::plant::PlantTruth;
use stewart_sim::rig::TruthObserver;

use super::TIMELINE;
use super::scene::Scene;

/// The first logging error, kept for the runner to report after the run
/// (the recorders log on threads of their own and cannot return one).
pub type FirstError = Arc<Mutex<Option<String>>>;

fn keep(first: &FirstError, result: Result<()>) {
    if let Err(e) = result
        && let Ok(mut slot) = first.lock()
    {
        slot.get_or_insert_with(|| format!("{e:#}"));
    }
}

fn six(stream: &RecordingStream, entity: &str, values: &Vector6<f64>) -> Result<()> {
    stream.log(entity, &rerun::Scalars::new(values.iter().copied()))?;
    Ok(())
}

/// Names the six series of each per-leg entity once.
fn name_series(stream: &RecordingStream, entities: &[&str]) -> Result<()> {
    let names: Vec<String> = (1..=6).map(|i| format!("leg {i}")).collect();
    for e in entities {
        stream.log_static(*e, &rerun::SeriesLines::new().with_names(names.clone()))?;
    }
    Ok(())
}

/// The plant side: called with the truth after every period.
pub struct TruthRecorder {
    stream: RecordingStream,
    scene: Scene,
    trajectory: Trajectory,
    geometry: Geometry,
    decimator: Decimator,
    true_mass: f64,
    true_theta: Theta,
    errors: FirstError,
    /// Simulated time of the last flush [s].
    flushed_at: f64,
}

/// Simulated time between two flushes of the recording [s]: a killed run
/// leaves a file readable up to its last second.
pub const FLUSH_INTERVAL: f64 = 1.0;

/// Names of θ's entries, in the order of `InertialParameters`.
fn theta_names() -> Vec<String> {
    let mut names: Vec<String> = [
        "m", "m·c_x", "m·c_y", "m·c_z", "I_xx", "I_yy", "I_zz", "I_xy", "I_xz", "I_yz",
    ]
    .iter()
    .map(|n| format!("platform {n}"))
    .collect();
    for leg in 1..=6 {
        for n in ["m_rod", "A", "B", "E"] {
            names.push(format!("leg {leg} {n}"));
        }
    }
    names
}

impl TruthRecorder {
    /// A recorder at `rate` [Hz] of simulated time; `true_mass` [kg] is the
    /// platform with its payload, the figure the adaptive controller's mass
    /// estimate aims at.
    ///
    /// # Errors
    /// When the scene cannot be logged.
    pub fn new(
        stream: &RecordingStream,
        urdf: &str,
        geometry: &Geometry,
        trajectory: &Trajectory,
        rate: f64,
        errors: FirstError,
    ) -> Result<Self> {
        let scene = Scene::new(stream, urdf, geometry)?;
        name_series(
            stream,
            &[
                "legs/length/actual",
                "legs/force",
                "hydraulics/pressure_a",
                "hydraulics/pressure_b",
                "truth/stiffness",
            ],
        )?;
        stream.log_static(
            "truth/theta",
            &rerun::SeriesLines::new().with_names(theta_names()),
        )?;
        Ok(Self {
            stream: stream.clone(),
            scene,
            trajectory: trajectory.clone(),
            geometry: geometry.clone(),
            decimator: Decimator::new(rate),
            true_mass: geometry.platform.mass + geometry.payload.mass,
            true_theta: InertialParameters::from_geometry(geometry).theta,
            errors,
            flushed_at: 0.0,
        })
    }

    fn log(&self, truth: &PlantTruth) -> Result<()> {
        let s = &self.stream;
        s.set_duration_secs(TIMELINE, truth.time);
        let desired = self.trajectory.pose(&self.geometry, truth.time);
        self.scene.log(s, truth, &desired)?;
        six(s, "legs/length/actual", &truth.legs.length)?;
        six(s, "legs/force", &truth.leg_forces)?;
        six(s, "truth/stiffness", &truth.leg_stiffness)?;
        s.log(
            "truth/payload_mass_estimate_kg",
            &rerun::Scalars::single(self.true_mass),
        )?;
        s.log(
            "truth/theta",
            &rerun::Scalars::new(self.true_theta.iter().copied()),
        )?;
        if let Some(h) = &truth.hydraulics {
            six(s, "hydraulics/pressure_a", &h.pressure_a)?;
            six(s, "hydraulics/pressure_b", &h.pressure_b)?;
            s.log(
                "hydraulics/supply",
                &rerun::Scalars::single(h.supply_pressure),
            )?;
        }
        Ok(())
    }
}

/// The truth side: an observer of the simulated rig, every period that is
/// due, parking included.
impl TruthObserver for TruthRecorder {
    fn on_truth(&mut self, truth: &PlantTruth, _phase: Lifecycle) {
        if !self.decimator.due(truth.time) {
            return;
        }
        let result = self.log(truth);
        keep(&self.errors, result);
        if truth.time >= self.flushed_at + FLUSH_INTERVAL {
            // Without waiting: the sink's own thread writes it to the file.
            self.flushed_at = truth.time;
            let flushed = self.stream.flush_async().map_err(anyhow::Error::from);
            keep(&self.errors, flushed);
        }
    }
}

/// The control side: the step loop's calls as [`Record`]s, on the
/// recorder's thread.
pub struct ControlRecorder {
    stream: RecordingStream,
    decimator: Decimator,
    errors: FirstError,
    parked: bool,
}

impl ControlRecorder {
    /// A recorder at `rate` [Hz] of simulated time.
    ///
    /// # Errors
    /// When the series names cannot be logged.
    pub fn new(stream: &RecordingStream, rate: f64, errors: FirstError) -> Result<Self> {
        name_series(
            stream,
            &[
                "legs/length/desired",
                "legs/error",
                "legs/command",
                "controller/stiffness_estimate",
            ],
        )?;
        stream.log_static(
            "controller/theta",
            &rerun::SeriesLines::new().with_names(theta_names()),
        )?;
        Ok(Self {
            stream: stream.clone(),
            decimator: Decimator::new(rate),
            errors,
            parked: false,
        })
    }

    fn log_period(
        &self,
        sample: &SensorSample,
        reference: &Reference,
        command: &ValveCommand,
        signals: Option<&Signals>,
    ) -> Result<()> {
        let s = &self.stream;
        s.set_duration_secs(TIMELINE, sample.time);
        six(s, "legs/length/desired", &reference.leg[0])?;
        six(s, "legs/error", &(reference.leg[0] - sample.leg_length))?;
        six(s, "legs/command", &command.volts)?;
        let mut stiffness = Vec::new();
        let mut theta = Vec::new();
        for (name, value) in signals.map_or(&[][..], |s| &s.values[..]).iter().cloned() {
            if name.ends_with("stiffness_estimate_n_per_m") {
                stiffness.push(value);
            } else if name.starts_with("theta_estimate/") {
                theta.push(value);
            } else if !name.ends_with("error_m") {
                s.log(format!("controller/{name}"), &rerun::Scalars::single(value))?;
            }
        }
        if stiffness.len() == 6 {
            s.log(
                "controller/stiffness_estimate",
                &rerun::Scalars::new(stiffness),
            )?;
        }
        if theta.len() == PARAMETER_COUNT {
            s.log("controller/theta", &rerun::Scalars::new(theta))?;
        }
        Ok(())
    }
}

impl ControlRecorder {
    /// Logs `record` where it is due.
    pub fn record(&mut self, record: Record) {
        match record {
            Record::Period {
                sample,
                reference,
                command,
                signals,
            } => {
                if self.decimator.due(sample.time) {
                    let result = self.log_period(&sample, &reference, &command, signals.as_ref());
                    keep(&self.errors, result);
                }
            }
            Record::Parking { sample, command } => self.parking(&sample, &command),
            Record::Event(event) => self.event(&event),
        }
    }

    fn parking(&mut self, sample: &SensorSample, command: &ValveCommand) {
        let s = &self.stream;
        if !std::mem::replace(&mut self.parked, true) {
            s.set_duration_secs(TIMELINE, sample.time);
            let result = s
                .log(
                    "supervisor/events",
                    &rerun::TextLog::new("parking").with_level(rerun::TextLogLevel::WARN),
                )
                .map_err(Into::into);
            keep(&self.errors, result);
        }
        if self.decimator.due(sample.time) {
            s.set_duration_secs(TIMELINE, sample.time);
            keep(&self.errors, six(s, "legs/command", &command.volts));
        }
    }

    fn event(&self, event: &SafetyEvent) {
        let s = &self.stream;
        s.set_duration_secs(TIMELINE, event.time);
        let result = s
            .log(
                "supervisor/events",
                &rerun::TextLog::new(event.to_string()).with_level(rerun::TextLogLevel::ERROR),
            )
            .map_err(Into::into);
        keep(&self.errors, result);
    }
}
