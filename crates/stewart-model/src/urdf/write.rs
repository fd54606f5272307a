//! Writing a rig geometry as a URDF that follows the loop-closure convention.

use std::fmt::Write;

use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use crate::geometry::Geometry;
use crate::inertia::MassProperties;

/// The URDF text of `geometry`, named `name`, with simple visuals (plates,
/// barrels, rods); `header` goes into a comment at the top. Loading it with
/// [`super::load_str`] gives `geometry` back. XML forbids `--` inside a
/// comment, so any in `header` is written as `- -`.
pub fn to_urdf(geometry: &Geometry, name: &str, header: &str) -> String {
    let mut out = String::new();
    let w = &mut out;
    let _ = writeln!(w, "<?xml version=\"1.0\"?>");
    let _ = writeln!(w, "<!--\n{}\n-->", header.trim_end().replace("--", "- -"));
    let _ = writeln!(w, "<robot name=\"{name}\">");
    let half_base = geometry
        .legs
        .iter()
        .map(|l| l.base_anchor.norm())
        .fold(0.0, f64::max)
        + 0.08;
    link(
        w,
        "base_link",
        Some(&geometry.base),
        &[Visual::Box(
            Vector3::new(2.0 * half_base, 2.0 * half_base, 0.1),
            Vector3::new(0.0, 0.0, -0.05),
        )],
    );
    link(
        w,
        "platform",
        Some(&geometry.platform),
        &[Visual::Box(
            box_size(&geometry.platform),
            geometry.platform.center_of_mass,
        )],
    );
    link(
        w,
        "payload",
        Some(&geometry.payload),
        &[Visual::Box(
            box_size(&geometry.payload),
            geometry.payload.center_of_mass,
        )],
    );
    let n = &geometry.neutral_pose;
    joint(
        w,
        "platform_float",
        "floating",
        "base_link",
        "platform",
        &n.position,
        &n.orientation,
        None,
        None,
    );
    joint(
        w,
        "payload_mount",
        "fixed",
        "platform",
        "payload",
        &Vector3::zeros(),
        &UnitQuaternion::identity(),
        None,
        None,
    );
    for (i, leg) in geometry.legs.iter().enumerate() {
        let k = i + 1;
        let cyl_len = 2.0 * leg.cylinder.center_of_mass.z;
        let cyl_r = (2.0 * leg.cylinder.inertia_at_com[(2, 2)] / leg.cylinder.mass).sqrt();
        let rod_r = (2.0 * leg.rod.inertia_at_com[(2, 2)] / leg.rod.mass).sqrt();
        let rod_len = 2.0 * (leg.neutral_length - leg.rod.center_of_mass.z);
        link(w, &format!("leg{k}_cross"), None, &[]);
        link(
            w,
            &format!("leg{k}_cylinder"),
            Some(&leg.cylinder),
            &[Visual::Cylinder(
                cyl_r,
                cyl_len,
                leg.cylinder.center_of_mass,
            )],
        );
        link(
            w,
            &format!("leg{k}_rod"),
            Some(&leg.rod),
            &[Visual::Cylinder(rod_r, rod_len, leg.rod.center_of_mass)],
        );
        link(w, &format!("leg{k}_rod_tip"), None, &[]);
        link(w, &format!("leg{k}_platform_anchor"), None, &[]);
        let id = UnitQuaternion::identity();
        let [lo1, hi1] = leg.base_joint.range_axis1;
        let [lo2, hi2] = leg.base_joint.range_axis2;
        joint(
            w,
            &format!("leg{k}_u1"),
            "revolute",
            "base_link",
            &format!("leg{k}_cross"),
            &leg.base_anchor,
            &leg.base_joint.frame_in_base,
            Some(Vector3::x()),
            Some((lo1, hi1)),
        );
        joint(
            w,
            &format!("leg{k}_u2"),
            "revolute",
            &format!("leg{k}_cross"),
            &format!("leg{k}_cylinder"),
            &Vector3::zeros(),
            &id,
            Some(Vector3::y()),
            Some((lo2, hi2)),
        );
        let slide = (
            leg.length_min - leg.neutral_length,
            leg.length_max - leg.neutral_length,
        );
        joint(
            w,
            &format!("leg{k}_slide"),
            "prismatic",
            &format!("leg{k}_cylinder"),
            &format!("leg{k}_rod"),
            &Vector3::zeros(),
            &id,
            Some(Vector3::z()),
            Some(slide),
        );
        joint(
            w,
            &format!("leg{k}_tip"),
            "fixed",
            &format!("leg{k}_rod"),
            &format!("leg{k}_rod_tip"),
            &Vector3::new(0.0, 0.0, leg.neutral_length),
            &id,
            None,
            None,
        );
        joint(
            w,
            &format!("leg{k}_platform_joint"),
            "fixed",
            "platform",
            &format!("leg{k}_platform_anchor"),
            &leg.platform_anchor,
            &id,
            None,
            None,
        );
    }
    let _ = writeln!(w, "</robot>");
    out
}

enum Visual {
    Box(Vector3<f64>, Vector3<f64>),
    Cylinder(f64, f64, Vector3<f64>),
}

/// Edge lengths of the uniform box with these principal moments.
fn box_size(body: &MassProperties) -> Vector3<f64> {
    let d = body.inertia_at_com.diagonal() * (12.0 / body.mass);
    // d = (y²+z², x²+z², x²+y²)
    let s = 0.5 * (d.x + d.y + d.z);
    Vector3::new(
        (s - d.x).max(0.0).sqrt(),
        (s - d.y).max(0.0).sqrt(),
        (s - d.z).max(0.0).sqrt(),
    )
}

fn xyz(v: &Vector3<f64>) -> String {
    format!("{:.9} {:.9} {:.9}", v.x, v.y, v.z)
}

fn link(w: &mut String, name: &str, mass: Option<&MassProperties>, visuals: &[Visual]) {
    let _ = writeln!(w, "  <link name=\"{name}\">");
    if let Some(m) = mass {
        let i: &Matrix3<f64> = &m.inertia_at_com;
        let _ = writeln!(w, "    <inertial>");
        let _ = writeln!(
            w,
            "      <origin xyz=\"{}\" rpy=\"0 0 0\"/>",
            xyz(&m.center_of_mass)
        );
        let _ = writeln!(w, "      <mass value=\"{:.6}\"/>", m.mass);
        let _ = writeln!(
            w,
            "      <inertia ixx=\"{:.9}\" ixy=\"{:.9}\" ixz=\"{:.9}\" iyy=\"{:.9}\" iyz=\"{:.9}\" izz=\"{:.9}\"/>",
            i[(0, 0)],
            i[(0, 1)],
            i[(0, 2)],
            i[(1, 1)],
            i[(1, 2)],
            i[(2, 2)]
        );
        let _ = writeln!(w, "    </inertial>");
    }
    for v in visuals {
        let (origin, geometry) = match v {
            Visual::Box(size, centre) => (centre, format!("<box size=\"{}\"/>", xyz(size))),
            Visual::Cylinder(r, l, centre) => (
                centre,
                format!("<cylinder radius=\"{r:.6}\" length=\"{l:.6}\"/>"),
            ),
        };
        let _ = writeln!(
            w,
            "    <visual>\n      <origin xyz=\"{}\" rpy=\"0 0 0\"/>\n      <geometry>{geometry}</geometry>\n    </visual>",
            xyz(origin)
        );
    }
    let _ = writeln!(w, "  </link>");
}

#[allow(clippy::too_many_arguments)]
fn joint(
    w: &mut String,
    name: &str,
    kind: &str,
    parent: &str,
    child: &str,
    position: &Vector3<f64>,
    rotation: &UnitQuaternion<f64>,
    axis: Option<Vector3<f64>>,
    limit: Option<(f64, f64)>,
) {
    let (r, p, y) = rotation.euler_angles();
    let _ = writeln!(w, "  <joint name=\"{name}\" type=\"{kind}\">");
    let _ = writeln!(
        w,
        "    <origin xyz=\"{}\" rpy=\"{r:.12} {p:.12} {y:.12}\"/>",
        xyz(position)
    );
    let _ = writeln!(
        w,
        "    <parent link=\"{parent}\"/>\n    <child link=\"{child}\"/>"
    );
    if let Some(a) = axis {
        let _ = writeln!(
            w,
            "    <axis xyz=\"{}\"/>",
            format_args!("{} {} {}", a.x, a.y, a.z)
        );
    }
    if let Some((lo, hi)) = limit {
        let _ = writeln!(
            w,
            "    <limit lower=\"{lo:.9}\" upper=\"{hi:.9}\" effort=\"100000\" velocity=\"10\"/>"
        );
    }
    let _ = writeln!(w, "  </joint>");
}
