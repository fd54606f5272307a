//! Checks of a URDF's structure and numbers before the convention is read:
//! the root element, unique names, one tree, six legs, finite and physical
//! figures. Each error names the link or joint and the value found.

use std::collections::{HashMap, HashSet};
use std::path::Path;

use crate::error::ModelError;
use crate::geometry::LEG_COUNT;

/// Heaviest body the loader accepts [kg]: 100 t, ten times the heaviest
/// payloads motion bases are built for. Above it a figure is a typing error.
pub const MAX_BODY_MASS: f64 = 1e5;

/// Largest radius of gyration of a body [m]: no body of a motion base spans
/// more than this, so a larger one is a typing error in its inertia.
pub const MAX_RADIUS_OF_GYRATION: f64 = 100.0;

fn bad_link(path: &Path, link: &str, problem: String) -> ModelError {
    ModelError::BadLink {
        path: path.to_owned(),
        link: link.to_owned(),
        problem,
    }
}

fn bad_joint(path: &Path, joint: &str, problem: String) -> ModelError {
    ModelError::BadJoint {
        path: path.to_owned(),
        joint: joint.to_owned(),
        problem,
    }
}

/// The name of the document's root element, past the XML declaration,
/// comments, processing instructions and a doctype.
fn root_element(text: &str) -> Option<&str> {
    let mut rest = text;
    loop {
        rest = rest.trim_start();
        if let Some(after) = rest.strip_prefix("<!--") {
            rest = &after[after.find("-->")? + 3..];
        } else if rest.starts_with("<?") || rest.starts_with("<!") {
            rest = &rest[rest.find('>')? + 1..];
        } else {
            let name = rest.strip_prefix('<')?;
            let end = name
                .find(|c: char| c.is_whitespace() || c == '>' || c == '/')
                .unwrap_or(name.len());
            return Some(&name[..end]);
        }
    }
}

/// The root element must be `<robot>`; other roots parse into an empty robot.
pub(super) fn check_root(text: &str, path: &Path) -> Result<(), ModelError> {
    match root_element(text) {
        Some("robot") => Ok(()),
        found => Err(ModelError::Urdf {
            path: path.to_owned(),
            message: format!(
                "the root element is `{}`, a URDF's is `<robot>`",
                found.unwrap_or("(none)")
            ),
        }),
    }
}

/// `v` as written by hand: scientific notation where plain would run to
/// dozens of digits.
pub(crate) fn number(v: f64) -> String {
    if v.is_finite() && v != 0.0 && !(1e-6..1e9).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

fn finite3(values: &[f64; 3]) -> bool {
    values.iter().all(|v| v.is_finite())
}

/// Every link's inertial figures finite and within the bounds above.
fn check_link(link: &urdf_rs::Link, path: &Path) -> Result<(), ModelError> {
    let inertial = &link.inertial;
    let mass = inertial.mass.value;
    if !mass.is_finite() || !(0.0..=MAX_BODY_MASS).contains(&mass) {
        return Err(bad_link(
            path,
            &link.name,
            format!(
                "mass {} kg must be finite and within 0…{MAX_BODY_MASS:e} kg",
                number(mass)
            ),
        ));
    }
    let o = &inertial.origin;
    if !finite3(&o.xyz.0) || !finite3(&o.rpy.0) {
        return Err(bad_link(
            path,
            &link.name,
            format!(
                "inertial origin xyz {:?} rpy {:?} must be finite",
                o.xyz.0, o.rpy.0
            ),
        ));
    }
    let i = &inertial.inertia;
    let moments = [i.ixx, i.iyy, i.izz, i.ixy, i.ixz, i.iyz];
    // A massless frame's inertia is ignored, so only its finiteness matters.
    let largest = if mass > 0.0 {
        mass * MAX_RADIUS_OF_GYRATION.powi(2)
    } else {
        f64::INFINITY
    };
    if moments.iter().any(|m| !m.is_finite() || m.abs() > largest) {
        return Err(bad_link(
            path,
            &link.name,
            format!(
                "inertia (ixx, iyy, izz, ixy, ixz, iyz) = {moments:?} kg·m² must be finite and at most mass × ({MAX_RADIUS_OF_GYRATION} m)² = {largest:e} kg·m²"
            ),
        ));
    }
    Ok(())
}

fn check_joint(joint: &urdf_rs::Joint, path: &Path) -> Result<(), ModelError> {
    let o = &joint.origin;
    if !finite3(&o.xyz.0) || !finite3(&o.rpy.0) {
        return Err(bad_joint(
            path,
            &joint.name,
            format!("origin xyz {:?} rpy {:?} must be finite", o.xyz.0, o.rpy.0),
        ));
    }
    let axis = joint.axis.xyz.0;
    let norm = axis.iter().map(|a| a * a).sum::<f64>().sqrt();
    if !(norm.is_finite() && norm > 1e-9) {
        return Err(bad_joint(
            path,
            &joint.name,
            format!("axis {axis:?} must be finite and non-zero"),
        ));
    }
    Ok(())
}

/// Unique names, one tree rooted at `base_link`, six legs, finite figures.
pub(super) fn check_robot(robot: &urdf_rs::Robot, path: &Path) -> Result<(), ModelError> {
    let mut links = HashSet::new();
    for link in &robot.links {
        if !links.insert(link.name.as_str()) {
            return Err(bad_link(
                path,
                &link.name,
                "is defined twice; link names must be unique".into(),
            ));
        }
        check_link(link, path)?;
    }
    let mut joints = HashSet::new();
    let mut parent_of: HashMap<&str, &urdf_rs::Joint> = HashMap::new();
    for joint in &robot.joints {
        if !joints.insert(joint.name.as_str()) {
            return Err(bad_joint(
                path,
                &joint.name,
                "is defined twice; joint names must be unique".into(),
            ));
        }
        check_joint(joint, path)?;
        for end in [&joint.parent.link, &joint.child.link] {
            if !links.contains(end.as_str()) {
                return Err(bad_joint(
                    path,
                    &joint.name,
                    format!("joins link `{end}`, which the file does not define"),
                ));
            }
        }
        if let Some(other) = parent_of.insert(&joint.child.link, joint) {
            return Err(bad_joint(
                path,
                &joint.name,
                format!(
                    "makes `{}` the child of a second joint (`{}` is the first); a URDF is a tree",
                    joint.child.link, other.name
                ),
            ));
        }
    }
    check_acyclic(robot, &parent_of, path)?;
    check_leg_count(robot, path)
}

/// Walks up from every joint's child, in file order; a walk that comes back
/// to a link is a cycle.
fn check_acyclic(
    robot: &urdf_rs::Robot,
    parent_of: &HashMap<&str, &urdf_rs::Joint>,
    path: &Path,
) -> Result<(), ModelError> {
    for start in &robot.joints {
        let mut seen = HashSet::new();
        let mut link = start.child.link.as_str();
        while let Some(joint) = parent_of.get(link) {
            if !seen.insert(link) {
                return Err(bad_joint(
                    path,
                    &joint.name,
                    format!("closes a cycle through link `{link}`; a URDF is a tree"),
                ));
            }
            link = joint.parent.link.as_str();
        }
    }
    Ok(())
}

/// The leg number of a `leg{n}_…` name.
fn leg_number(name: &str) -> Option<usize> {
    let digits = name.strip_prefix("leg")?;
    let end = digits.find('_')?;
    digits[..end].parse().ok()
}

/// Six legs: no `leg{n}_` link or joint outside 1…6, and no more than six
/// prismatic joints (the actuators; fewer is a missing or mistyped
/// `leg{n}_slide`, which the convention names).
fn check_leg_count(robot: &urdf_rs::Robot, path: &Path) -> Result<(), ModelError> {
    let outside = |n: Option<usize>| n.is_some_and(|n| n == 0 || n > LEG_COUNT);
    if let Some(link) = robot.links.iter().find(|l| outside(leg_number(&l.name))) {
        return Err(bad_link(
            path,
            &link.name,
            format!(
                "belongs to a leg outside leg1…leg{LEG_COUNT}; a Stewart platform has six legs"
            ),
        ));
    }
    if let Some(joint) = robot.joints.iter().find(|j| outside(leg_number(&j.name))) {
        return Err(bad_joint(
            path,
            &joint.name,
            format!(
                "belongs to a leg outside leg1…leg{LEG_COUNT}; a Stewart platform has six legs"
            ),
        ));
    }
    let slides: Vec<&str> = robot
        .joints
        .iter()
        .filter(|j| j.joint_type == urdf_rs::JointType::Prismatic)
        .map(|j| j.name.as_str())
        .collect();
    if slides.len() > LEG_COUNT {
        return Err(ModelError::Urdf {
            path: path.to_owned(),
            message: format!(
                "{} prismatic joints ({}), a Stewart platform has {LEG_COUNT} actuators",
                slides.len(),
                slides.join(", ")
            ),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::root_element;

    #[test]
    fn the_root_is_found_past_declaration_and_comments() {
        let text =
            "<?xml version=\"1.0\"?>\n<!-- a <robot> comment -->\n<!DOCTYPE x>\n<robot name=\"r\">";
        assert_eq!(root_element(text), Some("robot"));
        assert_eq!(root_element("<sdf version='1.6'/>"), Some("sdf"));
        assert_eq!(root_element("  "), None);
    }
}
