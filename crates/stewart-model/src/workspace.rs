//! Workspace queries: is a pose reachable, which limit binds, how far each axis goes.

use std::fmt;

use nalgebra::Vector6;

use crate::error::KinematicsError;
use crate::geometry::{Geometry, LEG_COUNT};
use crate::kinematics::{ForwardKinematics, leg_vectors};
use crate::pose::Pose;

/// One limit of the rig's workspace. Legs are numbered 1 to 6.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Limit {
    /// The leg at its shortest (rod fully retracted).
    LegShortest {
        /// Leg number.
        leg: usize,
    },
    /// The leg at its longest (rod fully extended).
    LegLongest {
        /// Leg number.
        leg: usize,
    },
    /// The base universal joint's first axis at its range end.
    BaseJointAxis1 {
        /// Leg number.
        leg: usize,
    },
    /// The base universal joint's second axis at its range end.
    BaseJointAxis2 {
        /// Leg number.
        leg: usize,
    },
}

impl Limit {
    /// True for leg-length limits, whose margins are in [m]; joint-angle
    /// limits' margins are in [rad].
    pub fn is_length(&self) -> bool {
        matches!(self, Limit::LegShortest { .. } | Limit::LegLongest { .. })
    }

    /// An amount of this limit's quantity, with its unit (mm or degrees).
    pub fn format_amount(&self, amount: f64) -> String {
        if self.is_length() {
            format!("{:.3} mm", amount * 1e3)
        } else {
            format!("{:.3}°", amount.to_degrees())
        }
    }

    /// The kind of limit without the leg, e.g. `stroke (shortest)`.
    pub fn kind(&self) -> &'static str {
        match self {
            Limit::LegShortest { .. } => "stroke (shortest)",
            Limit::LegLongest { .. } => "stroke (longest)",
            Limit::BaseJointAxis1 { .. } => "base joint axis 1",
            Limit::BaseJointAxis2 { .. } => "base joint axis 2",
        }
    }

    /// The leg number, 1 to 6.
    pub fn leg(&self) -> usize {
        match *self {
            Limit::LegShortest { leg }
            | Limit::LegLongest { leg }
            | Limit::BaseJointAxis1 { leg }
            | Limit::BaseJointAxis2 { leg } => leg,
        }
    }
}

impl fmt::Display for Limit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "leg {} {}", self.leg(), self.kind())
    }
}

/// Margins of every limit at a pose: positive inside, negative outside,
/// in [m] for leg lengths and [rad] for joint angles.
pub fn margins(geometry: &Geometry, pose: &Pose) -> Vec<(Limit, f64)> {
    let vectors = leg_vectors(geometry, pose);
    let mut out = Vec::with_capacity(4 * LEG_COUNT);
    for (i, (leg, v)) in geometry.legs.iter().zip(vectors.iter()).enumerate() {
        let n = i + 1;
        let length = v.norm();
        out.push((Limit::LegShortest { leg: n }, length - leg.length_min));
        out.push((Limit::LegLongest { leg: n }, leg.length_max - length));
        let (a1, a2) = leg.base_joint.angles(&(v / length));
        let [lo1, hi1] = leg.base_joint.range_axis1;
        let [lo2, hi2] = leg.base_joint.range_axis2;
        out.push((Limit::BaseJointAxis1 { leg: n }, (a1 - lo1).min(hi1 - a1)));
        out.push((Limit::BaseJointAxis2 { leg: n }, (a2 - lo2).min(hi2 - a2)));
    }
    out
}

/// The limit closest to binding at `pose` and its margin ([m] or [rad]),
/// ranked by margin relative to the limit's range (stroke or joint range).
pub fn binding_limit(geometry: &Geometry, pose: &Pose) -> (Limit, f64) {
    margins(geometry, pose)
        .into_iter()
        .map(|(limit, margin)| {
            let leg = &geometry.legs[limit.leg() - 1];
            let range = match limit {
                Limit::LegShortest { .. } | Limit::LegLongest { .. } => leg.stroke(),
                Limit::BaseJointAxis1 { .. } => {
                    leg.base_joint.range_axis1[1] - leg.base_joint.range_axis1[0]
                }
                _ => leg.base_joint.range_axis2[1] - leg.base_joint.range_axis2[0],
            };
            (limit, margin, margin / range)
        })
        .min_by(|a, b| a.2.total_cmp(&b.2))
        .map(|(limit, margin, _)| (limit, margin))
        .expect("a rig has limits")
}

/// Checks that `pose` is inside every limit.
///
/// # Errors
/// [`KinematicsError::Unreachable`] listing every violated limit, or
/// [`KinematicsError::NotFinite`] for a non-finite pose.
pub fn check_reachable(geometry: &Geometry, pose: &Pose) -> Result<(), KinematicsError> {
    if !pose
        .position
        .iter()
        .chain(pose.orientation.coords.iter())
        .all(|c| c.is_finite())
    {
        return Err(KinematicsError::NotFinite {
            what: "pose".to_string(),
        });
    }
    let violations: Vec<_> = margins(geometry, pose)
        .into_iter()
        .filter(|(_, m)| *m < 0.0)
        .collect();
    if violations.is_empty() {
        Ok(())
    } else {
        Err(KinematicsError::Unreachable { violations })
    }
}

/// True when `pose` is inside every limit.
pub fn is_reachable(geometry: &Geometry, pose: &Pose) -> bool {
    margins(geometry, pose).iter().all(|(_, m)| *m >= 0.0)
}

/// A single degree of freedom of the platform, in the order of
/// [`Pose::coordinates`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    /// Translation along x [m].
    Surge,
    /// Translation along y [m].
    Sway,
    /// Translation along z [m].
    Heave,
    /// Rotation about x [rad].
    Roll,
    /// Rotation about y [rad].
    Pitch,
    /// Rotation about z [rad].
    Yaw,
}

impl Axis {
    /// All six axes in coordinate order.
    pub const ALL: [Axis; 6] = [
        Axis::Surge,
        Axis::Sway,
        Axis::Heave,
        Axis::Roll,
        Axis::Pitch,
        Axis::Yaw,
    ];

    /// Index into `[x, y, z, roll, pitch, yaw]`.
    pub fn index(self) -> usize {
        self as usize
    }

    /// True for roll, pitch and yaw.
    pub fn is_rotation(self) -> bool {
        self.index() >= 3
    }

    /// Lower-case name, as in the CLI's JSON keys.
    pub fn name(self) -> &'static str {
        ["surge", "sway", "heave", "roll", "pitch", "yaw"][self.index()]
    }
}

/// How far the platform moves along one axis from the neutral pose, the other
/// five held at neutral.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Excursion {
    /// The axis.
    pub axis: Axis,
    /// Most negative reachable offset from neutral ([m] or [rad]).
    pub min: f64,
    /// Most positive reachable offset from neutral ([m] or [rad]).
    pub max: f64,
    /// The limit that stops the negative excursion.
    pub binding_min: Limit,
    /// The limit that stops the positive excursion.
    pub binding_max: Limit,
}

/// The reachable extent from the neutral pose along `axis`.
///
/// Scans outward in steps of 1 mm or 0.1° until a limit is crossed, then
/// bisects to 1e-12 of the bracket. The neutral pose must be reachable.
pub fn single_axis_excursion(geometry: &Geometry, axis: Axis) -> Excursion {
    let (min, binding_min) = extent(geometry, axis, -1.0);
    let (max, binding_max) = extent(geometry, axis, 1.0);
    Excursion {
        axis,
        min,
        max,
        binding_min,
        binding_max,
    }
}

/// All six single-axis excursions, in [`Axis::ALL`] order.
pub fn single_axis_excursions(geometry: &Geometry) -> [Excursion; 6] {
    Axis::ALL.map(|axis| single_axis_excursion(geometry, axis))
}

/// How far the platform can move from the neutral pose along the offset
/// direction `direction = [x, y, z, roll, pitch, yaw]` ([m], [rad]; see
/// [`Pose::offset_by`]): the largest `t` with `neutral.offset_by(t·direction)`
/// reachable, and the limit that stops it.
///
/// Scans outward in steps of 1 mm (or 0.1° for a pure rotation) of the
/// offset's largest component until a limit is crossed, then bisects to 1e-12
/// of the bracket. The neutral pose must be reachable.
pub fn boundary_along(geometry: &Geometry, direction: &Vector6<f64>) -> (f64, Limit) {
    let translation = direction.fixed_rows::<3>(0).amax();
    let rotation = direction.fixed_rows::<3>(3).amax();
    let unit = if translation > 0.0 {
        1e-3 / translation
    } else {
        0.1f64.to_radians() / rotation
    };
    let reach = 2000.0 * unit;
    let pose_at = |t: f64| geometry.neutral_pose.offset_by(&(direction * t));
    let inside = |t: f64| is_reachable(geometry, &pose_at(t));
    let mut lo = 0.0;
    let mut hi = unit;
    while inside(hi) && hi < reach {
        lo = hi;
        hi += unit;
    }
    while hi - lo > 1e-12 * hi {
        let mid = 0.5 * (lo + hi);
        if inside(mid) { lo = mid } else { hi = mid }
    }
    (lo, binding_limit(geometry, &pose_at(lo)).0)
}

fn extent(geometry: &Geometry, axis: Axis, sign: f64) -> (f64, Limit) {
    let mut direction = Vector6::zeros();
    direction[axis.index()] = sign;
    let (t, limit) = boundary_along(geometry, &direction);
    (sign * t, limit)
}

/// The settled pose: every leg at its shortest, found from the neutral pose.
///
/// # Errors
/// As [`ForwardKinematics::solve`].
pub fn settled_pose(geometry: &Geometry) -> Result<Pose, KinematicsError> {
    let lengths = Vector6::from_row_slice(&geometry.lengths_min());
    Ok(ForwardKinematics::default()
        .solve(geometry, &lengths, &geometry.neutral_pose)?
        .pose)
}

/// The single-axis excursions with heave counted as Table 1 counts it: from
/// the settled pose (every leg at its shortest) rather than from neutral.
///
/// # Errors
/// As [`settled_pose`].
pub fn table1_excursions(geometry: &Geometry) -> Result<[Excursion; 6], KinematicsError> {
    let settled = settled_pose(geometry)?;
    let heave_offset = geometry.neutral_pose.position.z - settled.position.z;
    let mut ex = single_axis_excursions(geometry);
    let heave = &mut ex[Axis::Heave.index()];
    heave.min += heave_offset;
    heave.max += heave_offset;
    Ok(ex)
}
