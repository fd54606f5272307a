//! The controller: state, one update, the estimates' integration.

use nalgebra::{Matrix6, SMatrix, Vector6};
use num_dual::Dual2_64;
use stewart_model::dynamics::{InertialParameters, PARAMETER_COUNT, RigidBodyModel, Theta, lift};
use stewart_model::geometry::Geometry;
use stewart_model::kinematics::{ForwardKinematics, leg_jacobian};
use stewart_model::pose::{Pose, Twist};
use stewart_rig::controller::{Controller, Reference, Signals};
use stewart_rig::sample::{SampleFields, SensorSample, ValveCommand};

use super::bounds::EstimateBounds;
use super::gains::AdaptiveGains;
use super::lift::{jet6, lift2, twist2};
use crate::deflection::DeflectionEstimator;
use crate::length_filter::LengthFilter;
use crate::projection::SmoothProjection;

/// `Y_d = Aᵀ Y_x` and its time derivatives, carried by `Dual2` numbers.
struct DesiredRegressor {
    task: SMatrix<Dual2_64, 6, PARAMETER_COUNT>,
    inverse: Matrix6<Dual2_64>,
}

impl DesiredRegressor {
    /// `(Y_d θ, Ẏ_d θ, Ÿ_d θ)`.
    fn times(&self, theta: &Theta) -> (Vector6<f64>, Vector6<f64>, Vector6<f64>) {
        let t = theta.map(Dual2_64::from);
        let v = self.inverse.transpose() * (self.task * t);
        (v.map(|d| d.re), v.map(|d| d.v1), v.map(|d| d.v2))
    }

    /// `(Y_dᵀ s, Ẏ_dᵀ s)`.
    fn transpose_times(&self, s: &Vector6<f64>) -> (Theta, Theta) {
        let v = self.task.transpose() * (self.inverse * s.map(Dual2_64::from));
        (v.map(|d| d.re), v.map(|d| d.v1))
    }
}

/// The controller's parameter estimates.
#[derive(Debug, Clone, PartialEq)]
pub struct Estimates {
    /// Rigid-body parameters `θ̂_r` (see [`InertialParameters`]).
    pub rigid_body: Theta,
    /// Leg stiffnesses `k̂` of stages 1–2 [N/m].
    pub stiffness: Vector6<f64>,
    /// Leg stiffnesses `k̂₂` of the control law [N/m].
    pub stiffness_control: Vector6<f64>,
    /// Actuator inertias `Ĵm` [kg].
    pub actuator_inertia: Vector6<f64>,
    /// Actuator dampings `B̂m` [N·s/m].
    pub actuator_damping: Vector6<f64>,
}

impl Estimates {
    /// Estimates with rigid-body parameters `rigid_body` and the same
    /// stiffness [N/m], actuator inertia [kg] and damping [N·s/m] on every leg
    /// (both stiffness estimates start equal).
    pub fn uniform(
        rigid_body: Theta,
        stiffness: f64,
        actuator_inertia: f64,
        actuator_damping: f64,
    ) -> Self {
        Self {
            rigid_body,
            stiffness: Vector6::repeat(stiffness),
            stiffness_control: Vector6::repeat(stiffness),
            actuator_inertia: Vector6::repeat(actuator_inertia),
            actuator_damping: Vector6::repeat(actuator_damping),
        }
    }
}

/// The adaptive backstepping controller (see [the module](super)).
pub struct AdaptiveBackstepping {
    gains: AdaptiveGains,
    model: RigidBodyModel,
    initial: Estimates,
    estimates: Estimates,
    scale: Theta,
    projection: SmoothProjection,
    inertia_projection: SmoothProjection,
    desired_pose: Pose,
    fk: ForwardKinematics,
    newtons_per_volt: f64,
    last_time: Option<f64>,
    last: Option<LastUpdate>,
    /// `K_s = κ M̄` [N·s/m].
    damping: Matrix6<f64>,
    length_filter: LengthFilter,
    bounds: EstimateBounds,
    /// The command the last update asked for [V].
    requested: Option<Vector6<f64>>,
    /// The supervisor clipped the last command: the update laws rest.
    clipped: bool,
    /// Where the rig has pressures in place of deflection transducers.
    pressures: Option<DeflectionEstimator>,
}

/// What the last update saw, for [`Controller::signals`].
#[derive(Debug, Clone, Copy)]
struct LastUpdate {
    q: Vector6<f64>,
    q_dot: Vector6<f64>,
    s: Vector6<f64>,
    e: Vector6<f64>,
    z1_err: Vector6<f64>,
    z2_err: Vector6<f64>,
}

fn scalar(p: &SmoothProjection, estimate: f64, update: f64) -> f64 {
    p.project_scalar(estimate, update)
}

/// `d/dt Proj(k̂, ψ)` for a scalar estimate, given `k̂̇` and `ψ̇` (the
/// projection's active branch is smooth, so this is exact inside it).
fn scalar_rate(
    p: &SmoothProjection,
    estimate: f64,
    estimate_rate: f64,
    update: f64,
    update_rate: f64,
) -> f64 {
    let (ell, grad) = p.ell_and_gradient_scalar(estimate);
    if ell <= 0.0 || grad * update <= 0.0 {
        update_rate
    } else {
        (1.0 - ell.min(1.0)) * update_rate - grad * estimate_rate * update
    }
}

impl AdaptiveBackstepping {
    /// A controller for `geometry` whose estimates start at `initial`;
    /// `rated` (e.g. θ with the rated payload) scales the rigid-body
    /// adaptation per parameter and gives `M̄` of `K_s = κ M̄`.
    ///
    /// # Panics
    /// When the gains' projection bounds are inconsistent (lower bound ≤ 0).
    pub fn new(
        geometry: Geometry,
        gains: AdaptiveGains,
        initial: Estimates,
        rated: &Theta,
        newtons_per_volt: f64,
    ) -> Self {
        let scale = Theta::from_fn(|i, _| rated[i].abs().max(initial.rigid_body[i].abs()).max(1.0));
        // Π_ℓ's outer edge θ̲ − δ is the floor no estimate crosses (M2), so
        // the layer δ (a fifth of the floor) sits above the stated bound.
        let layered = |floor: f64| {
            SmoothProjection::scalar(1.2 * floor, 0.2 * floor, gains.projection_exponent)
        };
        let projection = layered(gains.stiffness_lower_bound).expect("stiffness bound > 0");
        let inertia_projection = layered(gains.inertia_lower_bound).expect("inertia bound > 0");
        let desired_pose = geometry.neutral_pose;
        let rated_inertia =
            RigidBodyModel::with_parameters(geometry.clone(), InertialParameters { theta: *rated })
                .leg_space_terms(
                    &geometry.neutral_pose,
                    &Twist::from_vector(&Vector6::zeros()),
                )
                .expect("the neutral pose is regular")
                .mass;
        let bounds = EstimateBounds::new(rated, &scale, &initial, &gains);
        Self {
            bounds,
            requested: None,
            clipped: false,
            pressures: None,
            damping: rated_inertia * gains.damping_rate,
            length_filter: LengthFilter::new(gains.length_filter_crossover),
            gains,
            model: RigidBodyModel::with_parameters(
                geometry.clone(),
                InertialParameters {
                    theta: initial.rigid_body,
                },
            ),
            estimates: initial.clone(),
            initial,
            scale,
            projection,
            inertia_projection,
            desired_pose,
            fk: ForwardKinematics {
                max_condition: f64::INFINITY,
                ..Default::default()
            },
            newtons_per_volt,
            last_time: None,
            last: None,
        }
    }

    /// Takes `z1`, `ż1` from the chamber pressures through `estimator` on
    /// a rig without deflection transducers; the controller then needs the
    /// pressures instead.
    pub fn with_pressure_deflection(mut self, estimator: DeflectionEstimator) -> Self {
        self.pressures = Some(estimator);
        self
    }

    /// The current estimates.
    pub fn estimates(&self) -> &Estimates {
        &self.estimates
    }

    /// The desired regressor and its first two time derivatives as dual
    /// numbers, in the factored form `Y_d = Aᵀ Y_x` (see
    /// [`RigidBodyModel::task_space_regressor`]), from the reference's four
    /// derivatives.
    fn desired_regressor(&mut self, r: &Reference) -> DesiredRegressor {
        if let Ok(sol) = self
            .fk
            .solve(self.model.geometry(), &r.leg[0], &self.desired_pose)
        {
            self.desired_pose = sol.pose;
        }
        let pose = self.desired_pose;
        let g = self.model.geometry();
        let j = leg_jacobian(g, &pose);
        let a = j.try_inverse().unwrap_or_else(Matrix6::zeros);
        let w = a * r.leg[1];
        let tw = Twist::from_vector(&w);
        let j_dot = leg_jacobian(g, &lift(&pose, &tw)).map(|d| d.eps);
        let w_dot = a * (r.leg[2] - j_dot * w);
        let jj = leg_jacobian(g, &lift2(&pose, &w, &w_dot));
        let (j1, j2) = (jj.map(|d| d.v1), jj.map(|d| d.v2));
        let w_ddot = a * (r.leg[3] - j1 * w_dot * 2.0 - j2 * w);
        let (task, inverse) = self
            .model
            .task_space_regressor::<Dual2_64>(
                &lift2(&pose, &w, &w_dot),
                &twist2(&w, &w_dot, &w_ddot),
                &jet6(&r.leg[1], &r.leg[2], &r.leg[3]),
                &jet6(&r.leg[2], &r.leg[3], &r.leg[4]),
            )
            .expect("desired pose is regular");
        DesiredRegressor { task, inverse }
    }
}

impl Controller for AdaptiveBackstepping {
    fn update(&mut self, sample: &SensorSample, r: &Reference) -> ValveCommand {
        let gains = self.gains;
        let measured = match (sample.deflection, sample.deflection_rate) {
            (Some(z1), Some(rate)) => Some((z1, rate)),
            _ => self.pressures.as_mut().and_then(|p| p.update(sample)),
        };
        let Some((z1, z1_dot)) = measured else {
            // Without z1 the design has nothing to stand on: a NaN makes the
            // supervisor park.
            return ValveCommand {
                volts: Vector6::repeat(f64::NAN),
            };
        };
        let dt = self.last_time.map_or(0.0, |t| (sample.time - t).max(0.0));
        self.last_time = Some(sample.time);
        let q_dot = sample.leg_rate;
        let q = self
            .length_filter
            .update(sample.time, &sample.leg_length, &q_dot, &sample.dropped);
        // q̇m, for the damping term of (1b), from the measured ż1 and q̇.
        let qm_dot = z1_dot + q_dot;
        let y_d = self.desired_regressor(r);
        let est = self.estimates.clone();
        let k = est.stiffness;
        // The unmeasured link acceleration: q̇_r = q̈_d − Λė, exact on the
        // manifold s = 0 (deviation D2), and its rate q⃛_d + Λ²ė.
        let lambda = gains.lambda;
        let q_ddot = r.leg[2] - (q_dot - r.leg[1]) * lambda;
        let q_dddot = r.leg[3] + (q_dot - r.leg[1]) * (lambda * lambda);

        // Stage 1: errors, virtual control (3) and the update laws (6a), (6b).
        let e = q - r.leg[0];
        let e1 = q_dot - r.leg[1];
        let e2 = q_ddot - r.leg[2];
        let s = e1 + e * lambda;
        let s1 = e2 + e1 * lambda;
        let k_s = self.damping;
        let scheduled = gains.k_sp * e.norm_squared();
        let (y_theta, y1_theta, y2_theta) = y_d.times(&est.rigid_body);
        let u1 = y_theta - k_s * s - s * scheduled - e * gains.k_p;
        let z1d = u1.component_div(&k);
        let gamma_r = self.scale.map(|v| v * v * gains.gamma_r);
        let (yt_s, y1t_s) = y_d.transpose_times(&s);
        // While the command was clipped the laws rest: the error is the
        // limits', not the parameters' (anti-windup).
        let adapt = if self.clipped { 0.0 } else { 1.0 };
        let theta_dot = -yt_s.component_mul(&gamma_r) * adapt;
        let psi = z1.component_mul(&s) * (gains.gamma_k * adapt);
        let k_dot = Vector6::from_fn(|i, _| scalar(&self.projection, k[i], psi[i]));

        let e3 = q_dddot - r.leg[3];
        let s2 = e3 + e2 * lambda;
        let theta_ddot = -(y1t_s + y_d.transpose_times(&s1).0).component_mul(&gamma_r) * adapt;
        let psi_dot = (z1_dot.component_mul(&s) + z1.component_mul(&s1)) * (gains.gamma_k * adapt);
        let k_ddot = Vector6::from_fn(|i, _| {
            scalar_rate(&self.projection, k[i], k_dot[i], psi[i], psi_dot[i])
        });

        // Exact ż1d and z̈1d (elementwise: K̂ is diagonal).
        let ee1 = e.dot(&e1);
        let (y_theta_dot, y1_theta_dot, _) = y_d.times(&theta_dot);
        let u1_dot = y1_theta + y_theta_dot
            - k_s * s1
            - s * (2.0 * gains.k_sp * ee1)
            - s1 * scheduled
            - e1 * gains.k_p;
        let u1_ddot = y2_theta + y1_theta_dot * 2.0 + y_d.times(&theta_ddot).0
            - s * (2.0 * gains.k_sp * (e1.dot(&e1) + e.dot(&e2)))
            - s1 * (4.0 * gains.k_sp * ee1)
            - k_s * s2
            - s2 * scheduled
            - e2 * gains.k_p;
        let z1d_dot = Vector6::from_fn(|i, _| u1_dot[i] / k[i] - u1[i] * k_dot[i] / (k[i] * k[i]));
        let z1d_ddot = Vector6::from_fn(|i, _| {
            let ki = k[i];
            u1_ddot[i] / ki - 2.0 * u1_dot[i] * k_dot[i] / (ki * ki) - u1[i] * k_ddot[i] / (ki * ki)
                + 2.0 * u1[i] * k_dot[i] * k_dot[i] / (ki * ki * ki)
        });

        // Stage 2 (14) and its exact rate.
        let c = gains.stage_weight;
        let z1_err = z1 - z1d;
        let z2d = z1d_dot - z1_err * gains.k_z1 - k.component_mul(&s) / c;
        let z2d_dot = z1d_ddot
            - (z1_dot - z1d_dot) * gains.k_z1
            - (k_dot.component_mul(&s) + k.component_mul(&s1)) / c;
        let z2_err = z1_dot - z2d;

        // Control law (21) and the third stage's update laws (22).
        let accel = q_ddot + z2d_dot;
        let tau = est.actuator_inertia.component_mul(&accel) - z2_err * gains.k_z2 - z1_err * c
            + est.actuator_damping.component_mul(&qm_dot)
            + est.stiffness_control.component_mul(&z1);
        let j_update = -accel.component_mul(&z2_err) * (gains.gamma_j * adapt);
        let j_dot = Vector6::from_fn(|i, _| {
            scalar(
                &self.inertia_projection,
                est.actuator_inertia[i],
                j_update[i],
            )
        });
        let b_dot = -qm_dot.component_mul(&z2_err) * (gains.gamma_b * adapt);
        let k2_update = -z1.component_mul(&z2_err) * (gains.gamma_k2 * adapt);
        let k2_dot = Vector6::from_fn(|i, _| {
            scalar(&self.projection, est.stiffness_control[i], k2_update[i])
        });

        // Explicit Euler on the estimates, at the control period.
        let next = &mut self.estimates;
        next.rigid_body += theta_dot * dt;
        next.stiffness += k_dot * dt;
        next.stiffness_control += k2_dot * dt;
        next.actuator_inertia += j_dot * dt;
        next.actuator_damping += b_dot * dt;
        self.bounds.clamp(next);

        self.last = Some(LastUpdate {
            q,
            q_dot,
            s,
            e,
            z1_err,
            z2_err,
        });
        let volts = tau / self.newtons_per_volt;
        self.requested = Some(volts);
        ValveCommand { volts }
    }

    fn applied(&mut self, command: &ValveCommand) {
        // Clipped where the valves got other than asked, beyond rounding.
        self.clipped = self
            .requested
            .is_some_and(|asked| (asked - command.volts).amax() > 1e-9);
    }

    /// `z1` and `ż1` are the design's second state (eq. 1): measured by the
    /// rig, or estimated from its pressures.
    fn needs(&self) -> SampleFields {
        let pressures = self.pressures.is_some();
        SampleFields {
            deflection: !pressures,
            pressure: pressures,
        }
    }

    fn reset(&mut self) {
        self.estimates = self.initial.clone();
        self.requested = None;
        self.clipped = false;
        if let Some(p) = &mut self.pressures {
            p.reset();
        }
        self.last_time = None;
        self.last = None;
        self.length_filter.reset();
        self.desired_pose = self.model.geometry().neutral_pose;
    }

    /// Computed on request (the recorder's), not every period: `V`'s
    /// measurable part `½ sᵀM̂s + ½ K_p‖e‖² + ½ c‖z̃1‖² + ½ z̃2ᵀĴm z̃2` (the
    /// parameter-error terms need the true parameters), the estimates and
    /// the leg errors.
    fn signals(&self) -> Signals {
        let mut sig = Signals::default();
        let Some(l) = &self.last else { return sig };
        let mut model = self.model.clone();
        model.set_parameters(InertialParameters {
            theta: self.estimates.rigid_body,
        });
        // The measured pose, solved here rather than every period: only the
        // recorder asks for V.
        let g = model.geometry();
        let kinetic = self
            .fk
            .solve(g, &l.q, &self.desired_pose)
            .ok()
            .and_then(|sol| {
                let w = leg_jacobian(g, &sol.pose).lu().solve(&l.q_dot)?;
                model
                    .leg_space_terms(&sol.pose, &Twist::from_vector(&w))
                    .ok()
            })
            .map_or(f64::NAN, |t| 0.5 * l.s.dot(&(t.mass * l.s)));
        let g = &self.gains;
        let lyapunov = kinetic
            + 0.5 * g.k_p * l.e.norm_squared()
            + 0.5 * g.stage_weight * l.z1_err.norm_squared()
            + 0.5
                * l.z2_err
                    .dot(&self.estimates.actuator_inertia.component_mul(&l.z2_err));
        sig.push("lyapunov_measurable", lyapunov);
        sig.push("payload_mass_estimate_kg", self.estimates.rigid_body[0]);
        for (k, v) in self.estimates.rigid_body.iter().enumerate() {
            sig.push(format!("theta_estimate/{k:02}"), *v);
        }
        for i in 0..6 {
            sig.push(format!("leg{}/error_m", i + 1), -l.e[i]);
            sig.push(
                format!("leg{}/stiffness_estimate_n_per_m", i + 1),
                self.estimates.stiffness[i],
            );
        }
        sig
    }
}
