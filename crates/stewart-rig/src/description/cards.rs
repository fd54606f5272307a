//! The card types a rig description may name, with what the hardware offers:
//! direction, channel count, resolution, the voltage ranges it can be set to
//! (with the code the card takes for each), and the I/O ports it occupies.

/// A data-acquisition card the bench knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CardKind {
    /// Advantech PCL-726: six 12-bit D/A outputs, ranges set by jumpers.
    Pcl726,
    /// Advantech PCL-818H: sixteen single-ended 12-bit A/D inputs, the range
    /// programmable per channel.
    Pcl818h,
}

/// Which way a card's analog channels go.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// A/D inputs.
    Input,
    /// D/A outputs.
    Output,
}

/// PCL-818H input ranges [V] in the order of the card's range codes
/// (its range register takes the index).
const PCL818H_RANGES: [(f64, f64); 9] = [
    (-5.0, 5.0),
    (-2.5, 2.5),
    (-1.25, 1.25),
    (-0.625, 0.625),
    (0.0, 10.0),
    (0.0, 5.0),
    (0.0, 2.5),
    (0.0, 1.25),
    (-10.0, 10.0),
];

/// PCL-726 output ranges [V] in the order of the card's jumper settings.
const PCL726_RANGES: [(f64, f64); 4] = [(0.0, 5.0), (0.0, 10.0), (-5.0, 5.0), (-10.0, 10.0)];

impl CardKind {
    /// The kind a rig file names, if the bench knows it.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "pcl726" => Some(CardKind::Pcl726),
            "pcl818h" => Some(CardKind::Pcl818h),
            _ => None,
        }
    }

    /// The name rig files use.
    pub fn name(self) -> &'static str {
        match self {
            CardKind::Pcl726 => "pcl726",
            CardKind::Pcl818h => "pcl818h",
        }
    }

    /// Inputs or outputs.
    pub fn direction(self) -> Direction {
        match self {
            CardKind::Pcl726 => Direction::Output,
            CardKind::Pcl818h => Direction::Input,
        }
    }

    /// Analog channels on the card.
    pub fn channels(self) -> u8 {
        match self {
            CardKind::Pcl726 => 6,
            CardKind::Pcl818h => 16,
        }
    }

    /// Converter resolution [bits].
    pub fn bits(self) -> u8 {
        12
    }

    /// I/O ports the card occupies from its base address.
    pub fn port_count(self) -> u16 {
        16
    }

    /// The voltage ranges [V] the card can be set to, in the card's code order.
    pub fn ranges(self) -> &'static [(f64, f64)] {
        match self {
            CardKind::Pcl726 => &PCL726_RANGES,
            CardKind::Pcl818h => &PCL818H_RANGES,
        }
    }

    /// The card's code for the range `[min, max]` [V], if it has that range.
    pub fn range_code(self, min: f64, max: f64) -> Option<u8> {
        self.ranges()
            .iter()
            .position(|&(lo, hi)| lo == min && hi == max)
            .map(|i| i as u8)
    }
}

/// One card in the rig: its kind and where it sits on the I/O bus.
#[derive(Debug, Clone, PartialEq)]
pub struct Card {
    /// The name the rig file's signals refer to it by.
    pub name: String,
    /// The card type.
    pub kind: CardKind,
    /// First I/O port (ISA base address).
    pub base_address: u16,
}
