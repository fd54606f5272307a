//! The paper's actuator side, eq. (1b): `Jm q̈m + Bm q̇m + K (qm − q) = τ`,
//! with the leg force `K z1`, `z1 = qm − q` (eq. 1a's right-hand side).

use nalgebra::{Matrix2, Vector2, Vector6};
use stewart_rig::description::ActuatorRating;

use super::Actuators;
use super::hydraulic::{HydraulicFault, HydraulicTruth};
use crate::error::SimError;
use crate::mechanics::{LegDrive, LegMotion};

/// Per-leg parameters of eq. (1b), the simulated plant's truth. A plant
/// built to its rig's rating takes them from [`PaperActuatorParameters::rated`];
/// the reference rig's rating (4.0e7 N/m, 20 kg, 4000 N·s/m) is derived in
/// `models/README.md` from the hydraulic leg at mid-stroke.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperActuatorParameters {
    /// Leg stiffness `K` [N/m].
    pub stiffness: f64,
    /// Actuator-side inertia `Jm` [kg].
    pub inertia: f64,
    /// Actuator-side damping `Bm` [N·s/m].
    pub damping: f64,
}

impl PaperActuatorParameters {
    /// An actuator exactly as `rating` says.
    pub fn rated(rating: &ActuatorRating) -> Self {
        Self {
            stiffness: rating.leg_stiffness,
            inertia: rating.actuator_inertia,
            damping: rating.actuator_damping,
        }
    }

    /// Checks every field is finite and positive.
    ///
    /// # Errors
    /// [`SimError::BadParameter`] naming the field.
    pub fn validate(&self) -> Result<(), SimError> {
        for (field, value) in [
            ("stiffness", self.stiffness),
            ("inertia", self.inertia),
            ("damping", self.damping),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(SimError::BadParameter {
                    field,
                    value,
                    why: "must be finite and positive",
                });
            }
        }
        Ok(())
    }
}

/// The exact one-step map `(Φ, Γ)` of one actuator for one step length.
type StepMap = (Matrix2<f64>, Vector2<f64>);

/// Six legs' actuator sides: state `qm` [m], `q̇m` [m/s].
///
/// Integrated exactly over a step with the leg length `q` and input `τ` held
/// (zero-order hold): the actuator side is linear, so `x ← Φ x + Γ u` with
/// `Φ = exp(A h)` is stable and exact for any step, however stiff `K` is.
#[derive(Debug, Clone)]
pub struct PaperActuator {
    parameters: [PaperActuatorParameters; 6],
    position: Vector6<f64>,
    velocity: Vector6<f64>,
    discretised: Option<(f64, [StepMap; 6])>,
}

impl PaperActuator {
    /// Six actuators at rest holding the legs at `leg_lengths` [m] with the
    /// forces `leg_forces` [N]: `qm = q + f/K`.
    ///
    /// # Errors
    /// [`SimError::BadParameter`] for a non-positive parameter.
    pub fn holding(
        parameters: [PaperActuatorParameters; 6],
        leg_lengths: &Vector6<f64>,
        leg_forces: &Vector6<f64>,
    ) -> Result<Self, SimError> {
        for p in &parameters {
            p.validate()?;
        }
        let position =
            Vector6::from_fn(|i, _| leg_lengths[i] + leg_forces[i] / parameters[i].stiffness);
        Ok(Self {
            parameters,
            position,
            velocity: Vector6::zeros(),
            discretised: None,
        })
    }

    /// The parameters.
    pub fn parameters(&self) -> &[PaperActuatorParameters; 6] {
        &self.parameters
    }

    /// Actuator positions `qm` [m].
    pub fn position(&self) -> &Vector6<f64> {
        &self.position
    }

    /// Actuator velocities `q̇m` [m/s].
    pub fn velocity(&self) -> &Vector6<f64> {
        &self.velocity
    }

    /// The axial leg forces `K (qm − q)` [N] at leg lengths `q` [m].
    pub fn leg_forces(&self, leg_lengths: &Vector6<f64>) -> Vector6<f64> {
        Vector6::from_fn(|i, _| self.parameters[i].stiffness * (self.position[i] - leg_lengths[i]))
    }

    /// `τ` that holds the actuators still at leg forces `f` [N]: `τ = f` (eq. 1b at rest).
    pub fn static_input(leg_forces: &Vector6<f64>) -> Vector6<f64> {
        *leg_forces
    }

    /// Advances by `dt` [s] with inputs `tau` [N] and leg lengths `q` [m] held.
    pub fn step(&mut self, tau: &Vector6<f64>, leg_lengths: &Vector6<f64>, dt: f64) {
        if self.discretised.as_ref().is_none_or(|(h, _)| *h != dt) {
            self.discretised = Some((dt, self.parameters.map(|p| discretise(&p, dt))));
        }
        let (_, maps) = self.discretised.as_ref().expect("just set");
        for i in 0..6 {
            let p = &self.parameters[i];
            let (phi, gamma) = &maps[i];
            let u = (tau[i] + p.stiffness * leg_lengths[i]) / p.inertia;
            let x = phi * Vector2::new(self.position[i], self.velocity[i]) + gamma * u;
            self.position[i] = x[0];
            self.velocity[i] = x[1];
        }
    }
}

/// `Φ = exp(A h)` and `Γ = A⁻¹ (Φ − I) e₂` for `ẋ = A x + e₂ u`,
/// `A = [0 1; −K/Jm −Bm/Jm]`.
fn discretise(p: &PaperActuatorParameters, h: f64) -> StepMap {
    let a = Matrix2::new(0.0, 1.0, -p.stiffness / p.inertia, -p.damping / p.inertia);
    let phi = (a * h).exp();
    let gamma = a.try_inverse().expect("K > 0 makes A invertible")
        * (phi - Matrix2::identity())
        * Vector2::new(0.0, 1.0);
    (phi, gamma)
}

impl Actuators for PaperActuator {
    fn drive(&self, _legs: &LegMotion) -> LegDrive {
        // The anchor `qm` held over the step: extrapolating it with `q̇m`
        // rings the actuator mode (√(K/Jm) ≈ 1400 rad/s, ωh = 1.4), which
        // the step cannot resolve; the exact actuator step then catches up.
        LegDrive::spring(
            Vector6::zeros(),
            Vector6::from_fn(|i, _| self.parameters()[i].stiffness),
            *self.position(),
        )
    }

    fn advance(
        &mut self,
        input: &Vector6<f64>,
        _before: &LegMotion,
        after: &LegMotion,
        dt: f64,
    ) -> Result<(), SimError> {
        self.step(input, &after.length, dt);
        Ok(())
    }

    fn leg_forces(&self, legs: &LegMotion) -> Vector6<f64> {
        PaperActuator::leg_forces(self, &legs.length)
    }

    fn leg_stiffness(&self, _legs: &LegMotion) -> Vector6<f64> {
        Vector6::from_fn(|i, _| self.parameters()[i].stiffness)
    }

    fn actuator_state(&self, _legs: &LegMotion) -> (Vector6<f64>, Vector6<f64>) {
        (*self.position(), *self.velocity())
    }

    fn hydraulics(&self, _legs: &LegMotion) -> Option<HydraulicTruth> {
        None
    }

    fn inject(&mut self, _fault: &HydraulicFault) -> bool {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_step_matches_a_fine_explicit_integration() {
        let p = PaperActuatorParameters::rated(
            &stewart_rig::description::RigDescription::reference().rating,
        );
        let q = Vector6::repeat(0.6);
        let mut exact = PaperActuator::holding([p; 6], &q, &Vector6::repeat(1000.0)).unwrap();
        let mut fine = exact.clone();
        let tau = Vector6::repeat(1500.0);
        for _ in 0..10 {
            exact.step(&tau, &q, 1e-3);
        }
        // Semi-implicit Euler at 1e-7 s: ω h = 1.4e-4, error ~ (ω h)² relative.
        let h = 1e-7;
        for _ in 0..100_000 {
            let (qm, v) = (fine.position[0], fine.velocity[0]);
            let a = (tau[0] - p.damping * v - p.stiffness * (qm - q[0])) / p.inertia;
            fine.velocity[0] = v + a * h;
            fine.position[0] = qm + fine.velocity[0] * h;
        }
        assert!(
            (exact.position[0] - fine.position[0]).abs() < 1e-9,
            "{} vs {}",
            exact.position[0],
            fine.position[0]
        );
        // At rest the input τ = f holds the actuator still.
        let mut still = PaperActuator::holding([p; 6], &q, &Vector6::repeat(1000.0)).unwrap();
        let before = still.position[0];
        still.step(
            &PaperActuator::static_input(&Vector6::repeat(1000.0)),
            &q,
            1e-3,
        );
        assert!((still.position[0] - before).abs() < 1e-15);
    }

    #[test]
    fn non_positive_parameters_are_rejected() {
        let bad = PaperActuatorParameters {
            inertia: 0.0,
            ..PaperActuatorParameters::rated(
                &stewart_rig::description::RigDescription::reference().rating,
            )
        };
        let e = PaperActuator::holding([bad; 6], &Vector6::zeros(), &Vector6::zeros()).unwrap_err();
        assert!(e.to_string().contains("inertia = 0"), "{e}");
    }
}
