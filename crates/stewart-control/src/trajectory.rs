//! Reference trajectories: pose offsets from the neutral pose as smooth
//! functions of time, and their leg-space images with four exact derivatives
//! (order-4 [`Jet`]s through the closed-form inverse kinematics).

use nalgebra::{Matrix3, Vector3, Vector6};
use stewart_model::geometry::Geometry;
use stewart_model::pose::Pose;
use stewart_rig::controller::Reference;

use crate::jet::Jet;
use crate::pose_table::PoseTable;

/// A reference motion, as offsets `[x, y, z, roll, pitch, yaw]` ([m], [rad])
/// from the neutral pose (rotation composed as in [`Pose::offset_by`]:
/// `R = Rz(yaw)·Ry(pitch)·Rx(roll)·R_neutral`).
#[derive(Debug, Clone, PartialEq)]
pub enum Trajectory {
    /// Table 2 of the seed paper: surge `r cos(f t)`, sway `r sin(f t)`, heave
    /// rising by `h` and back as `base + h sin²(π t / duration)`; the motion
    /// about the start pose is multiplied by a C⁴ blend from rest over
    /// `blend` seconds.
    ///
    /// Table 2's "heave 0-10-0 cm" cannot be flown from the neutral pose up
    /// (the rig of Table 1 reaches +110 mm above mid-heave, and a 10 cm
    /// circle there leaves the workspace) nor from the settled pose (no circle
    /// there), so the bench centres the 10 cm rise on the neutral pose:
    /// `base = −h/2` (docs/adaptive-backstepping.md).
    Table2Circle {
        /// Circle radius `r` [m]. Table 2: 0.1.
        radius: f64,
        /// Angular frequency `f` [rad/s]. Issue 7: 0.5.
        frequency: f64,
        /// Heave rise `h` [m]. Table 2: 0.1.
        heave: f64,
        /// Heave at the start and end, from neutral [m]. The bench: −0.05.
        heave_base: f64,
        /// Length of the run [s]; the heave returns to 0 at its end.
        duration: f64,
        /// Blend-in time from rest [s].
        blend: f64,
    },
    /// A step of `amplitude` on one axis starting at `start`, shaped by the
    /// degree-9 smoothstep over `rise` seconds: jerk (and snap) bounded, the
    /// first four derivatives zero at both ends.
    Step {
        /// Axis index into `[x, y, z, roll, pitch, yaw]`.
        axis: usize,
        /// Step size [m] or [rad].
        amplitude: f64,
        /// Start time [s].
        start: f64,
        /// Rise time [s].
        rise: f64,
    },
    /// One axis `amplitude sin(2π frequency t)`, blended in from rest.
    AxisSine {
        /// Axis index into `[x, y, z, roll, pitch, yaw]`.
        axis: usize,
        /// Amplitude [m] or [rad].
        amplitude: f64,
        /// Frequency [Hz].
        frequency: f64,
        /// Blend-in time from rest [s].
        blend: f64,
    },
    /// A recorded motion (a CSV of poses), C⁴ through its samples.
    Table(std::sync::Arc<PoseTable>),
}

/// `0 → 1` over `[0, length]` with its first four derivatives zero at both
/// ends (the degree-9 smoothstep); 1 beyond.
fn blend(t: Jet, length: f64) -> Jet {
    if length <= 0.0 || t.value() >= length {
        return Jet::constant(1.0);
    }
    if t.value() <= 0.0 {
        return Jet::constant(0.0);
    }
    let s = t * (1.0 / length);
    let s2 = s * s;
    let s4 = s2 * s2;
    let poly = Jet::constant(126.0) - s * 420.0 + s2 * 540.0 - s2 * s * 315.0 + s4 * 70.0;
    s4 * s * poly
}

impl Trajectory {
    /// Table 2's circle as the bench flies it over 60 s: r = 0.1 m,
    /// f = 0.5 rad/s, a 0.1 m heave rise from −0.05 m, a 5 s blend.
    pub fn table2() -> Self {
        Trajectory::Table2Circle {
            radius: 0.1,
            frequency: 0.5,
            heave: 0.1,
            heave_base: -0.05,
            duration: 60.0,
            blend: 5.0,
        }
    }

    /// The offset from neutral at time `t`, with its derivatives.
    pub fn offset(&self, t: Jet) -> [Jet; 6] {
        let zero = Jet::constant(0.0);
        match self {
            Trajectory::Table(table) => table.offset(t),
            &Trajectory::Table2Circle {
                radius,
                frequency,
                heave,
                heave_base,
                duration,
                blend: b,
            } => {
                let (sin, cos) = (t * frequency).sin_cos();
                let (bump, _) = (t * (std::f64::consts::PI / duration)).sin_cos();
                let w = blend(t, b);
                let z = Jet::constant(heave_base) + bump * bump * w * heave;
                [cos * w * radius, sin * w * radius, z, zero, zero, zero]
            }
            &Trajectory::Step {
                axis,
                amplitude,
                start,
                rise,
            } => {
                let mut o = [zero; 6];
                o[axis] = blend(t - Jet::constant(start), rise) * amplitude;
                o
            }
            &Trajectory::AxisSine {
                axis,
                amplitude,
                frequency,
                blend: b,
            } => {
                let mut o = [zero; 6];
                let (sin, _) = (t * (2.0 * std::f64::consts::PI * frequency)).sin_cos();
                o[axis] = sin * blend(t, b) * amplitude;
                o
            }
        }
    }

    /// The platform pose at `t` [s].
    pub fn pose(&self, geometry: &Geometry, t: f64) -> Pose {
        let o = self.offset(Jet::constant(t)).map(|j| j.value());
        geometry
            .neutral_pose
            .offset_by(&Vector6::from_row_slice(&o))
    }

    /// The leg-space reference at `t` [s]: lengths and four exact derivatives.
    pub fn reference(&self, geometry: &Geometry, t: f64) -> Reference {
        let o = self.offset(Jet::time(t));
        let (sr, cr) = o[3].sin_cos();
        let (sp, cp) = o[4].sin_cos();
        let (sy, cy) = o[5].sin_cos();
        // R = Rz(yaw) Ry(pitch) Rx(roll), entry by entry.
        let r = [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ];
        let neutral = &geometry.neutral_pose;
        let rn: Matrix3<f64> = neutral.orientation.to_rotation_matrix().into_inner();
        let mut leg = [Vector6::zeros(); 5];
        for (i, l) in geometry.legs.iter().enumerate() {
            let arm: Vector3<f64> = rn * l.platform_anchor;
            let fixed = neutral.position - l.base_anchor;
            let s: [Jet; 3] = std::array::from_fn(|row| {
                o[row]
                    + Jet::constant(fixed[row])
                    + r[row][0] * arm.x
                    + r[row][1] * arm.y
                    + r[row][2] * arm.z
            });
            let length = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
            for (k, d) in leg.iter_mut().enumerate() {
                d[i] = length.derivative(k);
            }
        }
        Reference { time: t, leg }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rig() -> Geometry {
        stewart_model::urdf::load(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../models/reference-rig.urdf"
        )))
        .unwrap()
    }

    #[test]
    fn derivatives_match_finite_differences_of_the_lower_ones() {
        let g = rig();
        let traj = Trajectory::table2();
        let h = 1e-4;
        for t in [0.5, 3.0, 7.0, 20.0, 41.0] {
            let (a, b) = (traj.reference(&g, t - h), traj.reference(&g, t + h));
            let r = traj.reference(&g, t);
            for k in 1..5 {
                let fd = (b.leg[k - 1] - a.leg[k - 1]) / (2.0 * h);
                // Central differences err by h²/6 times the next derivative.
                let scale = r.leg[k].amax().max(1e-3);
                assert!(
                    (fd - r.leg[k]).amax() <= 1e-5 * scale + 1e-8,
                    "t {t}, derivative {k}: {fd} vs {}",
                    r.leg[k]
                );
            }
        }
    }

    #[test]
    fn lengths_match_the_inverse_kinematics_of_the_pose() {
        let g = rig();
        let traj = Trajectory::AxisSine {
            axis: 5,
            amplitude: 0.2,
            frequency: 0.3,
            blend: 1.0,
        };
        for t in [0.3, 2.0, 4.5] {
            let q = stewart_model::kinematics::leg_lengths(&g, &traj.pose(&g, t));
            assert!((traj.reference(&g, t).leg[0] - q).amax() < 1e-14);
        }
    }

    #[test]
    fn step_is_smooth_and_reaches_its_amplitude() {
        let g = rig();
        let step = Trajectory::Step {
            axis: 2,
            amplitude: 0.03,
            start: 1.0,
            rise: 0.5,
        };
        let before = step.offset(Jet::time(0.9));
        let after = step.offset(Jet::time(1.6));
        assert_eq!(before[2].value(), 0.0);
        assert!((after[2].value() - 0.03).abs() < 1e-15);
        for k in 1..5 {
            assert!(after[2].derivative(k).abs() < 1e-12 && before[2].derivative(k).abs() < 1e-12);
        }
        let mid = step.reference(&g, 1.25);
        assert!(
            mid.leg[1].amax() > 0.05,
            "moving at mid-rise: {}",
            mid.leg[1]
        );
    }

    #[test]
    fn the_run_starts_at_rest_at_neutral() {
        let g = rig();
        let traj = Trajectory::table2();
        let r = traj.reference(&g, 0.0);
        let start = g
            .neutral_pose
            .offset_by(&Vector6::new(0.0, 0.0, -0.05, 0.0, 0.0, 0.0));
        let q0 = stewart_model::kinematics::leg_lengths(&g, &start);
        assert!((r.leg[0] - q0).amax() < 1e-15);
        for k in 1..5 {
            assert!(
                r.leg[k].amax() < 1e-12,
                "derivative {k} at t = 0: {}",
                r.leg[k]
            );
        }
    }
}
