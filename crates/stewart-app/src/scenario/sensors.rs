//! `[sensors]`: noise, delay and dropout of the A/D channels.

use std::path::Path;

use anyhow::Result;

use super::checks::bad;
use super::file::SensorSection;

/// `[sensors]` checked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct SensorChoice {
    /// Noise [V rms].
    pub noise: f64,
    /// Delay [samples].
    pub delay: usize,
    /// Probability that a sample is lost.
    pub dropout: f64,
}

/// `[sensors]` checked; the defaults where the file has no section.
pub(super) fn parse(p: &Path, sensors: Option<&SensorSection>) -> Result<SensorChoice> {
    let noise = sensors.and_then(|s| s.noise_v).unwrap_or(0.005);
    if !(noise.is_finite() && (0.0..=1.0).contains(&noise)) {
        return Err(bad(p, "sensors.noise_v", noise, "must be within 0…1 V"));
    }
    let dropout = sensors.and_then(|s| s.dropout_probability).unwrap_or(0.0);
    if !(0.0..=1.0).contains(&dropout) {
        return Err(bad(
            p,
            "sensors.dropout_probability",
            dropout,
            "must be within 0…1",
        ));
    }
    let delay = sensors.and_then(|s| s.delay_samples).unwrap_or(0);
    if delay > 1000 {
        return Err(bad(
            p,
            "sensors.delay_samples",
            delay,
            "must be at most 1000 (a second at 1 kHz)",
        ));
    }
    Ok(SensorChoice {
        noise,
        delay,
        dropout,
    })
}
