//! End-stop contacts over the whole run, parking included: where a leg went
//! beyond its stroke and how fast. Arriving at either end faster than
//! [`LANDING_SPEED`] is a hit; slower is a landing on the cylinder's end
//! cushion, which is how a dumped platform comes to rest (onto the short
//! ends, or, where a jammed valve leaves a leg free, with that leg on
//! whichever cushion the platform's weight pulls it to).

use stewart_model::geometry::Geometry;
use stewart_sim::plant::PlantTruth;

/// Fastest arrival at an end that is a landing on the cylinder's end
/// cushion, not a hit [m/s]: 50 mm/s, about six times the speed the
/// reference cylinders' cushion bleed lets a loaded leg sink at (2 L/min at
/// 1 MPa, `models/hydraulics.toml`, at the 0.64 MPa a 63 mm bore carries
/// under 500 kg of payload: 9 mm/s).
pub const LANDING_SPEED: f64 = 0.05;

/// One hit: a leg arriving at an end stop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Leg number 1…6.
    pub leg: usize,
    /// Time of the arrival [s].
    pub time: f64,
    /// Speed of the arrival [m/s]: the larger of the last rate inside the
    /// stroke and the first beyond it.
    pub speed: f64,
    /// True at the long end.
    pub long_end: bool,
}

/// The contacts of a run so far.
#[derive(Debug, Clone)]
pub struct EndStops {
    length_min: [f64; 6],
    length_max: [f64; 6],
    inside: [bool; 6],
    last_rate: [f64; 6],
    /// Arrivals at an end stop, landings included.
    pub contacts: usize,
    /// The hits, in order.
    pub hits: Vec<Hit>,
    /// Fastest arrival at either end [m/s].
    pub fastest: f64,
}

impl EndStops {
    /// Contacts of the legs of `geometry`.
    pub fn new(geometry: &Geometry) -> Self {
        Self {
            length_min: geometry.lengths_min(),
            length_max: geometry.lengths_max(),
            inside: [true; 6],
            last_rate: [0.0; 6],
            contacts: 0,
            hits: Vec::new(),
            fastest: 0.0,
        }
    }

    /// Adds one period's truth.
    pub fn push(&mut self, t: &PlantTruth) {
        for i in 0..6 {
            let (q, rate) = (t.legs.length[i], t.legs.rate[i]);
            let long_end = q > self.length_max[i];
            let inside = !long_end && q >= self.length_min[i];
            if self.inside[i] && !inside {
                let speed = rate.abs().max(self.last_rate[i].abs());
                self.contacts += 1;
                self.fastest = self.fastest.max(speed);
                if speed > LANDING_SPEED {
                    self.hits.push(Hit {
                        leg: i + 1,
                        time: t.time,
                        speed,
                        long_end,
                    });
                }
            }
            self.inside[i] = inside;
            self.last_rate[i] = rate;
        }
    }
}
