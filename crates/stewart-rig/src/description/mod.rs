//! The rig description: which card channel carries which leg's length, rate,
//! pressures and valve, each channel's range and calibration, and the rated
//! actuator figures a controller may assume. One file (`models/*.toml`) read
//! by the simulated rig and by a card driver alike, so both quantise and
//! scale with the same numbers.

mod cards;
mod file;
#[cfg(test)]
mod tests;

pub use cards::{Card, CardKind, Direction};

use std::path::Path;
use std::sync::OnceLock;

use crate::channels::AnalogChannel;

/// How far a length channel's range may fall short of a stroke end before
/// the description is refused [m]: rounding in the file's decimals only.
const STROKE_TOLERANCE: f64 = 1e-9;

/// The rated figures of the paper's actuator model, eq. (1b), per leg: what
/// a controller may assume of the rig, from its data sheet, never from a
/// simulated plant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuatorRating {
    /// Leg stiffness `K` [N/m].
    pub leg_stiffness: f64,
    /// Actuator-side inertia `Jm` [kg].
    pub actuator_inertia: f64,
    /// Actuator-side damping `Bm` [N·s/m].
    pub actuator_damping: f64,
    /// The cylinders' bore and rod diameters [m], where the rig is
    /// hydraulic: what a controller needs to turn chamber pressures into
    /// leg force.
    pub cylinder: Option<(f64, f64)>,
}

/// The chamber and supply pressure channels of a rig that has them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PressureChannels {
    /// Cap-side (A) chamber per leg, absolute [Pa].
    pub chamber_a: [AnalogChannel; 6],
    /// Rod-side (B) chamber per leg, absolute [Pa].
    pub chamber_b: [AnalogChannel; 6],
    /// The supply, absolute [Pa].
    pub supply: AnalogChannel,
}

/// The deflection transducers of a paper-model rig: across each leg's
/// compliance, `z1 = qm − q` (eq. 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeflectionChannels {
    /// Deflection per leg [m].
    pub deflection: [AnalogChannel; 6],
    /// Deflection rate per leg [m/s].
    pub rate: [AnalogChannel; 6],
}

/// A rig's cards, channels, calibration and rating.
#[derive(Debug, Clone, PartialEq)]
pub struct RigDescription {
    /// Where it was read from, for messages.
    pub source: String,
    /// The rig's name.
    pub name: String,
    /// The cards, in file order ([`AnalogChannel::card`] indexes this).
    pub cards: Vec<Card>,
    /// The rated actuator figures.
    pub rating: ActuatorRating,
    /// Leg length transducers [m], legs 1…6.
    pub leg_length: [AnalogChannel; 6],
    /// Leg rate transducers [m/s], legs 1…6.
    pub leg_rate: [AnalogChannel; 6],
    /// Pressure transducers, where the rig has them.
    pub pressure: Option<PressureChannels>,
    /// Deflection transducers, where the rig has them (a paper-model rig).
    pub deflection: Option<DeflectionChannels>,
    /// The outputs through the amplifiers, legs 1…6: valve current [A] on
    /// a hydraulic rig, actuator force `τ` [N] on a paper-model one.
    pub valve: [AnalogChannel; 6],
}

/// A rig description that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum DescriptionError {
    /// The file cannot be read.
    #[error("{file}: {reason}")]
    Read {
        /// The file.
        file: String,
        /// Why.
        reason: std::io::Error,
    },
    /// Not valid TOML, a key unknown, a type wrong.
    #[error("{file}: {message}")]
    Parse {
        /// The file.
        file: String,
        /// The parser's message (it names the key and line).
        message: String,
    },
    /// A value out of its range.
    #[error("{file}: {field} = {value}: {why}")]
    Bad {
        /// The file.
        file: String,
        /// The field, dotted.
        field: String,
        /// The value given.
        value: String,
        /// What it must be.
        why: String,
    },
}

/// Largest rig file read [bytes]: a description is a few kilobytes.
const MAX_FILE_BYTES: u64 = 1 << 20;

impl RigDescription {
    /// Reads and checks a rig file.
    ///
    /// # Errors
    /// [`DescriptionError`] naming the file, and the field and value where
    /// one is wrong.
    pub fn load(path: &Path) -> Result<Self, DescriptionError> {
        use std::io::Read;
        let file = path.display().to_string();
        let read = |reason| DescriptionError::Read {
            file: file.clone(),
            reason,
        };
        let mut text = String::new();
        std::fs::File::open(path)
            .map_err(read)?
            .take(MAX_FILE_BYTES + 1)
            .read_to_string(&mut text)
            .map_err(read)?;
        if text.len() as u64 > MAX_FILE_BYTES {
            return Err(DescriptionError::Bad {
                file,
                field: "size".into(),
                value: format!("over {MAX_FILE_BYTES} bytes"),
                why: "a rig file is a few kilobytes".into(),
            });
        }
        Self::parse(&text, &file)
    }

    /// The reference rig (`models/reference-rig.toml`, built in): the
    /// hydraulic legs' cards, with pressure transducers.
    pub fn reference() -> Self {
        static PARSED: OnceLock<RigDescription> = OnceLock::new();
        PARSED
            .get_or_init(|| {
                Self::parse(
                    include_str!("../../../../models/reference-rig.toml"),
                    "models/reference-rig.toml",
                )
                .expect("the shipped rig file is valid")
            })
            .clone()
    }

    /// The reference rig as the paper's model has it
    /// (`models/paper-model-rig.toml`, built in): force amplifiers and
    /// deflection transducers in place of valves and pressures.
    pub fn paper_model() -> Self {
        static PARSED: OnceLock<RigDescription> = OnceLock::new();
        PARSED
            .get_or_init(|| {
                Self::parse(
                    include_str!("../../../../models/paper-model-rig.toml"),
                    "models/paper-model-rig.toml",
                )
                .expect("the shipped rig file is valid")
            })
            .clone()
    }

    /// Parses the text of a rig file called `file` (for messages).
    ///
    /// # Errors
    /// As [`RigDescription::load`].
    pub fn parse(text: &str, file: &str) -> Result<Self, DescriptionError> {
        file::parse(text, file)
    }

    /// The largest valve command the D/A puts out [V].
    pub fn max_valve_volts(&self) -> f64 {
        crate::channels::common_top(&self.valve)
    }

    /// Checks that every length channel spans its leg's stroke
    /// `[length_min, length_max]` [m], so the end stops can be seen.
    ///
    /// # Errors
    /// [`DescriptionError::Bad`] naming the leg and both ranges.
    pub fn check_stroke(
        &self,
        length_min: &[f64; 6],
        length_max: &[f64; 6],
    ) -> Result<(), DescriptionError> {
        for (i, channel) in self.leg_length.iter().enumerate() {
            let (lo, hi) = channel.si_range();
            if lo > length_min[i] + STROKE_TOLERANCE || hi < length_max[i] - STROKE_TOLERANCE {
                return Err(DescriptionError::Bad {
                    file: self.source.clone(),
                    field: format!("leg_length (leg {})", i + 1),
                    value: format!("{:.6} … {:.6} m", lo, hi),
                    why: format!(
                        "must span the model's stroke {:.6} … {:.6} m",
                        length_min[i], length_max[i]
                    ),
                });
            }
        }
        Ok(())
    }
}
