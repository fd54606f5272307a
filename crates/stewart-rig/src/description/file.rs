//! The rig file's TOML shape and its checks: every card named once, every
//! signal on a card of the right direction with a channel it has and no
//! other signal uses, a range the card can be set to, the unit the signal
//! is measured in, a finite calibration.

use serde::Deserialize;

use super::{
    ActuatorRating, Card, CardKind, DeflectionChannels, DescriptionError, Direction,
    PressureChannels, RigDescription,
};
use crate::channels::{AnalogChannel, Unit};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    rig: RigSection,
    rating: RatingSection,
    card: Vec<CardSection>,
    leg_length: Signal,
    leg_rate: Signal,
    #[serde(default)]
    chamber_a_pressure: Option<Signal>,
    #[serde(default)]
    chamber_b_pressure: Option<Signal>,
    #[serde(default)]
    supply_pressure: Option<Signal>,
    #[serde(default)]
    leg_deflection: Option<Signal>,
    #[serde(default)]
    leg_deflection_rate: Option<Signal>,
    valve: Signal,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RigSection {
    name: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RatingSection {
    leg_stiffness_n_per_m: f64,
    actuator_inertia_kg: f64,
    actuator_damping_n_s_per_m: f64,
    #[serde(default)]
    cylinder_bore_m: Option<f64>,
    #[serde(default)]
    cylinder_rod_m: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CardSection {
    name: String,
    kind: String,
    base_address: i64,
}

/// One number for every channel, or one per channel.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum PerChannel {
    One(f64),
    Each(Vec<f64>),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Signal {
    card: String,
    channels: Vec<i64>,
    volts: [f64; 2],
    unit: String,
    offset: PerChannel,
    per_volt: PerChannel,
}

/// Builds errors for one file.
struct Checker<'a> {
    file: &'a str,
}

impl Checker<'_> {
    fn bad(&self, field: &str, value: impl ToString, why: impl ToString) -> DescriptionError {
        DescriptionError::Bad {
            file: self.file.to_owned(),
            field: field.to_owned(),
            value: value.to_string(),
            why: why.to_string(),
        }
    }

    fn positive(&self, field: &str, value: f64) -> Result<f64, DescriptionError> {
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(self.bad(field, value, "must be finite and positive"))
        }
    }
}

pub(super) fn parse(text: &str, file: &str) -> Result<RigDescription, DescriptionError> {
    let f: File = toml::from_str(text).map_err(|e| DescriptionError::Parse {
        file: file.to_owned(),
        message: e.to_string(),
    })?;
    let check = Checker { file };
    if f.rig.name.trim().is_empty() {
        return Err(check.bad("rig.name", "\"\"", "must name the rig"));
    }
    let rating = ActuatorRating {
        leg_stiffness: check.positive(
            "rating.leg_stiffness_n_per_m",
            f.rating.leg_stiffness_n_per_m,
        )?,
        actuator_inertia: check
            .positive("rating.actuator_inertia_kg", f.rating.actuator_inertia_kg)?,
        actuator_damping: check.positive(
            "rating.actuator_damping_n_s_per_m",
            f.rating.actuator_damping_n_s_per_m,
        )?,
        cylinder: match (f.rating.cylinder_bore_m, f.rating.cylinder_rod_m) {
            (None, None) => None,
            (Some(bore), Some(rod)) => {
                let bore = check.positive("rating.cylinder_bore_m", bore)?;
                let rod = check.positive("rating.cylinder_rod_m", rod)?;
                if rod >= bore {
                    return Err(check.bad(
                        "rating.cylinder_rod_m",
                        rod,
                        format!("must be below the bore, {bore} m"),
                    ));
                }
                Some((bore, rod))
            }
            _ => {
                return Err(check.bad(
                    "rating.cylinder_bore_m, rating.cylinder_rod_m",
                    "one given",
                    "give both or neither",
                ));
            }
        },
    };
    let cards = cards(&check, &f.card)?;
    let mut used = Vec::new();
    let mut signal = |name: &str, s: &Signal, unit: Unit, direction: Direction, count: usize| {
        channels(&check, &cards, &mut used, name, s, unit, direction, count)
    };
    let leg_length = six(signal(
        "leg_length",
        &f.leg_length,
        Unit::Metre,
        Direction::Input,
        6,
    )?);
    let leg_rate = six(signal(
        "leg_rate",
        &f.leg_rate,
        Unit::MetrePerSecond,
        Direction::Input,
        6,
    )?);
    // Valve current on a hydraulic rig, actuator force on a paper-model one.
    let valve_unit = match f.valve.unit.as_str() {
        "N" => Unit::Newton,
        _ => Unit::Ampere,
    };
    let valve = six(signal("valve", &f.valve, valve_unit, Direction::Output, 6)?);
    let pressure = match (
        &f.chamber_a_pressure,
        &f.chamber_b_pressure,
        &f.supply_pressure,
    ) {
        (None, None, None) => None,
        (Some(a), Some(b), Some(s)) => Some(PressureChannels {
            chamber_a: six(signal(
                "chamber_a_pressure",
                a,
                Unit::Pascal,
                Direction::Input,
                6,
            )?),
            chamber_b: six(signal(
                "chamber_b_pressure",
                b,
                Unit::Pascal,
                Direction::Input,
                6,
            )?),
            supply: signal("supply_pressure", s, Unit::Pascal, Direction::Input, 1)?[0],
        }),
        _ => {
            return Err(check.bad(
                "chamber_a_pressure, chamber_b_pressure, supply_pressure",
                "some given",
                "give all three sections or none",
            ));
        }
    };
    let deflection = match (&f.leg_deflection, &f.leg_deflection_rate) {
        (None, None) => None,
        (Some(d), Some(r)) => Some(DeflectionChannels {
            deflection: six(signal(
                "leg_deflection",
                d,
                Unit::Metre,
                Direction::Input,
                6,
            )?),
            rate: six(signal(
                "leg_deflection_rate",
                r,
                Unit::MetrePerSecond,
                Direction::Input,
                6,
            )?),
        }),
        _ => {
            return Err(check.bad(
                "leg_deflection, leg_deflection_rate",
                "one given",
                "give both sections or neither",
            ));
        }
    };
    for (i, v) in valve.iter().enumerate() {
        // Zero volts must centre the valve: the safe output on every exit.
        if v.volts_min != -v.volts_max {
            return Err(check.bad(
                "valve.volts",
                format!("[{}, {}]", v.volts_min, v.volts_max),
                format!("leg {}: a valve needs a range symmetric about 0 V", i + 1),
            ));
        }
    }
    Ok(RigDescription {
        source: file.to_owned(),
        name: f.rig.name,
        cards,
        rating,
        leg_length,
        leg_rate,
        pressure,
        deflection,
        valve,
    })
}

fn six(channels: Vec<AnalogChannel>) -> [AnalogChannel; 6] {
    channels.try_into().expect("counted by `channels`")
}

fn cards(check: &Checker, sections: &[CardSection]) -> Result<Vec<Card>, DescriptionError> {
    let mut cards: Vec<Card> = Vec::new();
    for (i, c) in sections.iter().enumerate() {
        let field = |key: &str| format!("card[{i}].{key}");
        let kind = CardKind::from_name(&c.kind).ok_or_else(|| {
            check.bad(
                &field("kind"),
                format!("{:?}", c.kind),
                "expected \"pcl726\" or \"pcl818h\"",
            )
        })?;
        if cards.iter().any(|d| d.name == c.name) {
            return Err(check.bad(&field("name"), format!("{:?}", c.name), "named twice"));
        }
        // An ISA card sits on a 16-port boundary below 0x400.
        let base = u16::try_from(c.base_address)
            .ok()
            .filter(|b| *b < 0x400 && b % 16 == 0)
            .ok_or_else(|| {
                check.bad(
                    &field("base_address"),
                    format!("{:#x}", c.base_address),
                    "must be a multiple of 0x10 below 0x400",
                )
            })?;
        if let Some(other) = cards.iter().find(|d| {
            base < d.base_address + d.kind.port_count() && d.base_address < base + kind.port_count()
        }) {
            return Err(check.bad(
                &field("base_address"),
                format!("{base:#x}"),
                format!(
                    "overlaps card {:?} at {:#x}",
                    other.name, other.base_address
                ),
            ));
        }
        cards.push(Card {
            name: c.name.clone(),
            kind,
            base_address: base,
        });
    }
    Ok(cards)
}

/// The channels of one signal, checked against the cards and the channels
/// already `used` by other signals.
#[allow(clippy::too_many_arguments)]
fn channels(
    check: &Checker,
    cards: &[Card],
    used: &mut Vec<(usize, u8, String)>,
    name: &str,
    s: &Signal,
    unit: Unit,
    direction: Direction,
    count: usize,
) -> Result<Vec<AnalogChannel>, DescriptionError> {
    let field = |key: &str| format!("{name}.{key}");
    let card = cards.iter().position(|c| c.name == s.card).ok_or_else(|| {
        check.bad(
            &field("card"),
            format!("{:?}", s.card),
            "no card of that name",
        )
    })?;
    let kind = cards[card].kind;
    if kind.direction() != direction {
        let want = match direction {
            Direction::Input => "an A/D (input) card",
            Direction::Output => "a D/A (output) card",
        };
        return Err(check.bad(
            &field("card"),
            format!("{:?}", s.card),
            format!("must be {want}"),
        ));
    }
    if s.channels.len() != count {
        return Err(check.bad(
            &field("channels"),
            format!("{:?}", s.channels),
            format!("needs {count} channel(s)"),
        ));
    }
    let [volts_min, volts_max] = s.volts;
    if kind.range_code(volts_min, volts_max).is_none() {
        return Err(check.bad(
            &field("volts"),
            format!("[{volts_min}, {volts_max}]"),
            format!("not a range of the {}: {:?}", kind.name(), kind.ranges()),
        ));
    }
    if Unit::from_symbol(&s.unit) != Some(unit) {
        return Err(check.bad(
            &field("unit"),
            format!("{:?}", s.unit),
            if name == "valve" {
                "valve is calibrated in \"A\" (valve current) or \"N\" (a paper-model actuator's force)".to_owned()
            } else {
                format!("{name} is calibrated in {:?}", unit.symbol())
            },
        ));
    }
    let each = |key: &str, values: &PerChannel| -> Result<Vec<f64>, DescriptionError> {
        let v = match values {
            PerChannel::One(x) => vec![*x; count],
            PerChannel::Each(v) if v.len() == count => v.clone(),
            PerChannel::Each(v) => {
                return Err(check.bad(
                    &field(key),
                    format!("{v:?}"),
                    format!("give 1 or {count} values"),
                ));
            }
        };
        match v.iter().find(|x| !x.is_finite()) {
            Some(x) => Err(check.bad(&field(key), x, "must be finite")),
            None => Ok(v),
        }
    };
    let offset = each("offset", &s.offset)?;
    let per_volt = each("per_volt", &s.per_volt)?;
    let mut out = Vec::with_capacity(count);
    for (k, &ch) in s.channels.iter().enumerate() {
        let channel = u8::try_from(ch)
            .ok()
            .filter(|c| *c < kind.channels())
            .ok_or_else(|| {
                check.bad(
                    &field("channels"),
                    ch,
                    format!("the {} has channels 0…{}", kind.name(), kind.channels() - 1),
                )
            })?;
        if let Some((_, _, other)) = used.iter().find(|(c, n, _)| *c == card && *n == channel) {
            return Err(check.bad(
                &field("channels"),
                ch,
                format!("card {:?} channel {channel} is already {other}", s.card),
            ));
        }
        used.push((card, channel, name.to_owned()));
        if per_volt[k] == 0.0 {
            return Err(check.bad(&field("per_volt"), 0, "must not be zero"));
        }
        out.push(AnalogChannel {
            card,
            channel,
            bits: kind.bits(),
            volts_min,
            volts_max,
            offset: offset[k],
            si_per_volt: per_volt[k],
            unit,
        });
    }
    Ok(out)
}
