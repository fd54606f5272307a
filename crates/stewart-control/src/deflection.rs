//! The deflection `z1` and its rate a hydraulic rig implies, from what it
//! measures: the chamber pressures give the oil force on each piston,
//! `F = p_A A_A − p_B A_B − p_atm A_rod`, and the rated hydraulic stiffness
//! turns it into the compliance's stretch `z1 = F / K` (eq. 1's leg force
//! `K z1`). Its rate is the force's, differenced and low-passed: the 12-bit
//! pressures (7.8 kPa a count) differenced at 1 kHz alone would be noise.

use nalgebra::Vector6;
use stewart_rig::sample::SensorSample;

/// Atmospheric pressure on the rod end [Pa].
pub const ATMOSPHERE: f64 = 101_325.0;

/// The rated cylinder and stiffness a [`DeflectionEstimator`] works with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CylinderRating {
    /// Piston area, chamber A [m²].
    pub area_a: f64,
    /// Annulus area, chamber B [m²].
    pub area_b: f64,
    /// Rated hydraulic stiffness `K` [N/m].
    pub stiffness: f64,
}

impl CylinderRating {
    /// A cylinder of `bore` and `rod` diameters [m] with the rated
    /// `stiffness` [N/m].
    pub fn from_diameters(bore: f64, rod: f64, stiffness: f64) -> Self {
        let disc = |d: f64| std::f64::consts::PI * d * d / 4.0;
        Self {
            area_a: disc(bore),
            area_b: disc(bore) - disc(rod),
            stiffness,
        }
    }

    /// The oil force on each piston [N] at chamber pressures `[A, B]`,
    /// absolute [Pa].
    pub fn oil_force(&self, pressures: &[Vector6<f64>; 2]) -> Vector6<f64> {
        let rod = self.area_a - self.area_b;
        pressures[0] * self.area_a - pressures[1] * self.area_b - Vector6::repeat(ATMOSPHERE * rod)
    }
}

/// `z1` [m] and `ż1` [m/s] per leg from the chamber pressures.
#[derive(Debug, Clone)]
pub struct DeflectionEstimator {
    rating: CylinderRating,
    /// Corner of the rate's low-pass [rad/s].
    rate_corner: f64,
    last: Option<(f64, Vector6<f64>)>,
    rate: Vector6<f64>,
}

impl DeflectionEstimator {
    /// An estimator on `rating` whose rate is low-passed at `rate_corner`
    /// [rad/s].
    pub fn new(rating: CylinderRating, rate_corner: f64) -> Self {
        Self {
            rating,
            rate_corner,
            last: None,
            rate: Vector6::zeros(),
        }
    }

    /// Back to no history.
    pub fn reset(&mut self) {
        self.last = None;
        self.rate = Vector6::zeros();
    }

    /// `(z1, ż1)` from `sample`'s pressures; `None` when it has none.
    pub fn update(&mut self, sample: &SensorSample) -> Option<(Vector6<f64>, Vector6<f64>)> {
        let pressures = sample.chamber_pressure?;
        let z1 = self.rating.oil_force(&pressures) / self.rating.stiffness;
        if let Some((time, previous)) = self.last {
            let dt = sample.time - time;
            if dt > 0.0 {
                let alpha = dt * self.rate_corner / (1.0 + dt * self.rate_corner);
                self.rate += ((z1 - previous) / dt - self.rate) * alpha;
            }
        }
        self.last = Some((sample.time, z1));
        Some((z1, self.rate))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(time: f64, p_a: f64, p_b: f64) -> SensorSample {
        SensorSample {
            time,
            leg_length: Vector6::repeat(0.64),
            leg_rate: Vector6::zeros(),
            dropped: [false; 6],
            deflection: None,
            deflection_rate: None,
            chamber_pressure: Some([Vector6::repeat(p_a), Vector6::repeat(p_b)]),
            supply_pressure: Some(4.6e6),
        }
    }

    #[test]
    fn force_and_rate_follow_the_pressures() {
        let rating = CylinderRating::from_diameters(0.063, 0.036, 4e7);
        assert!((rating.area_a - 3.117e-3).abs() < 1e-6);
        let mut e = DeflectionEstimator::new(rating, 200.0);
        // A force ramp of 1 kN/s: ż1 settles at 1000 / K.
        let mut last = (Vector6::zeros(), Vector6::zeros());
        for k in 0..2000 {
            let t = k as f64 * 1e-3;
            let p_a = 1e6 + 1000.0 * t / rating.area_a;
            last = e.update(&sample(t, p_a, 5e5)).unwrap();
        }
        let force = rating.oil_force(&[
            Vector6::repeat(1e6 + 1999.0 / rating.area_a),
            Vector6::repeat(5e5),
        ]);
        assert!((last.0[0] - force[0] / 4e7).abs() < 1e-15);
        assert!((last.1[0] - 1000.0 / 4e7).abs() < 1e-9, "{}", last.1[0]);
        let mut bare = sample(0.0, 1e6, 5e5);
        bare.chamber_pressure = None;
        assert!(e.update(&bare).is_none());
    }
}
