//! Analog channels as plain data: which card and channel a signal is on, the
//! converter's resolution and span, and the linear calibration from volts
//! to SI. A driver turns counts into SI with these; a simulated rig turns SI
//! into counts with the same numbers, so both quantise alike.

/// The SI unit a channel's calibration yields.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// Metres (leg length, deflection).
    Metre,
    /// Metres per second (leg rate).
    MetrePerSecond,
    /// Pascals, absolute (chamber and supply pressure).
    Pascal,
    /// Amperes (valve current through the servo amplifier).
    Ampere,
    /// Newtons (the actuator force `τ` a paper-model rig's amplifier
    /// delivers, eq. 1b).
    Newton,
    /// Volts (an output used as plain volts).
    Volt,
}

impl Unit {
    /// The unit's symbol, as rig files write it.
    pub fn symbol(self) -> &'static str {
        match self {
            Unit::Metre => "m",
            Unit::MetrePerSecond => "m/s",
            Unit::Pascal => "Pa",
            Unit::Ampere => "A",
            Unit::Newton => "N",
            Unit::Volt => "V",
        }
    }

    /// The unit of `symbol`, if it is one of [`Unit::symbol`]'s.
    pub fn from_symbol(symbol: &str) -> Option<Self> {
        [
            Unit::Metre,
            Unit::MetrePerSecond,
            Unit::Pascal,
            Unit::Ampere,
            Unit::Newton,
            Unit::Volt,
        ]
        .into_iter()
        .find(|u| u.symbol() == symbol)
    }
}

/// One A/D input or D/A output of a card, with its calibration
/// `SI = offset + si_per_volt · volts`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AnalogChannel {
    /// Index of the card in the rig description's card list.
    pub card: usize,
    /// Channel number on that card (0-based).
    pub channel: u8,
    /// Converter resolution [bits].
    pub bits: u8,
    /// Lowest voltage the converter spans [V].
    pub volts_min: f64,
    /// Highest voltage the converter spans [V].
    pub volts_max: f64,
    /// The SI value at 0 V [unit].
    pub offset: f64,
    /// The SI change per volt [unit/V].
    pub si_per_volt: f64,
    /// The unit of `offset` and of `si_per_volt · V`.
    pub unit: Unit,
}

impl AnalogChannel {
    /// Number of codes: `2^bits`.
    pub fn codes(&self) -> u32 {
        1u32 << self.bits
    }

    /// The converter's span `volts_max − volts_min` [V].
    pub fn span_volts(&self) -> f64 {
        self.volts_max - self.volts_min
    }

    /// The code an A/D reads at `volts`, saturating at both ends.
    pub fn volts_to_counts(&self, volts: f64) -> u16 {
        let codes = self.codes() as f64;
        let x = ((volts - self.volts_min) / self.span_volts() * codes).floor();
        x.clamp(0.0, codes - 1.0) as u16
    }

    /// The voltage at the centre of code `counts`'s interval [V].
    pub fn counts_to_volts(&self, counts: u16) -> f64 {
        (counts as f64 + 0.5) / self.codes() as f64 * self.span_volts() + self.volts_min
    }

    /// The SI value at `volts` [unit].
    pub fn si_of_volts(&self, volts: f64) -> f64 {
        self.offset + self.si_per_volt * volts
    }

    /// The voltage that reads `si` [V], unclamped.
    pub fn volts_of_si(&self, si: f64) -> f64 {
        (si - self.offset) / self.si_per_volt
    }

    /// The SI value a reading of `counts` stands for [unit].
    pub fn si_of_counts(&self, counts: u16) -> f64 {
        self.si_of_volts(self.counts_to_volts(counts))
    }

    /// The SI values at the span's two ends, lowest first [unit].
    pub fn si_range(&self) -> (f64, f64) {
        let (a, b) = (
            self.si_of_volts(self.volts_min),
            self.si_of_volts(self.volts_max),
        );
        (a.min(b), a.max(b))
    }

    /// One code's width in SI [unit].
    pub fn resolution(&self) -> f64 {
        (self.span_volts() / self.codes() as f64 * self.si_per_volt).abs()
    }

    /// The D/A code that puts out the voltage nearest `volts`, saturating.
    /// Offset binary, as the PCL-726 has it: code `2^(bits−1)` is the
    /// range's middle (0 V on a bipolar range), the top code one step short
    /// of `volts_max`.
    pub fn output_counts(&self, volts: f64) -> u16 {
        let codes = self.codes() as f64;
        let x = ((volts - self.volts_min) / self.span_volts() * codes).round();
        x.clamp(0.0, codes - 1.0) as u16
    }

    /// The voltage a D/A puts out for code `counts` [V].
    pub fn output_volts(&self, counts: u16) -> f64 {
        counts as f64 / self.codes() as f64 * self.span_volts() + self.volts_min
    }
}

/// The highest voltage every one of `channels` can put out [V].
pub fn common_top(channels: &[AnalogChannel]) -> f64 {
    channels
        .iter()
        .map(|c| c.volts_max)
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn length() -> AnalogChannel {
        AnalogChannel {
            card: 0,
            channel: 0,
            bits: 12,
            volts_min: -10.0,
            volts_max: 10.0,
            offset: 0.625,
            si_per_volt: 0.0125,
            unit: Unit::Metre,
        }
    }

    #[test]
    fn input_quantisation_is_within_half_a_code() {
        let c = length();
        assert_eq!(c.si_range(), (0.5, 0.75));
        assert!((c.resolution() - 0.25 / 4096.0).abs() < 1e-18);
        for k in 0..1000 {
            let l = 0.5 + 0.25 * k as f64 / 1000.0;
            let read = c.si_of_counts(c.volts_to_counts(c.volts_of_si(l)));
            assert!(
                (read - l).abs() <= 0.5 * c.resolution() + 1e-15,
                "{l}: {read}"
            );
        }
        assert_eq!(c.volts_to_counts(-20.0), 0);
        assert_eq!(c.volts_to_counts(20.0), 4095);
    }

    #[test]
    fn outputs_reach_both_ends_and_zero_is_near_centre() {
        let c = AnalogChannel {
            unit: Unit::Volt,
            offset: 0.0,
            si_per_volt: 1.0,
            ..length()
        };
        let step = 20.0 / 4096.0;
        assert_eq!(c.output_counts(-10.0), 0);
        assert_eq!(c.output_counts(10.0), 4095);
        assert_eq!(c.output_counts(99.0), 4095);
        assert_eq!(c.output_volts(4095), 10.0 - step);
        // Zero volts, the safe output, is a code of its own.
        assert_eq!(c.output_counts(0.0), 2048);
        assert_eq!(c.output_volts(2048), 0.0);
        for v in [-7.3, -0.01, 0.0, 2.5, 9.99] {
            let back = c.output_volts(c.output_counts(v));
            assert!((back - v).abs() <= 0.5 * step + 1e-15, "{v}: {back}");
        }
    }

    #[test]
    fn units_round_trip_their_symbols() {
        for u in [
            Unit::Metre,
            Unit::MetrePerSecond,
            Unit::Pascal,
            Unit::Ampere,
        ] {
            assert_eq!(Unit::from_symbol(u.symbol()), Some(u));
        }
        assert_eq!(Unit::from_symbol("mm"), None);
    }
}
