//! The reference rig's URDF: loading, convention errors, masses, workspace.

mod common;

use std::path::Path;

use stewart_model::error::{KinematicsError, ModelError};
use stewart_model::reference::{
    MOTION_PLATFORM_MASS, PAYLOAD_MASS, TABLE1_EXCURSIONS, relative_deviation,
};
use stewart_model::urdf::{load_str, to_urdf};
use stewart_model::workspace::{Limit, check_reachable, table1_excursions};

fn load_edited(from: &str, to: &str) -> Result<stewart_model::geometry::Geometry, ModelError> {
    let text = common::reference_rig_text();
    assert!(text.contains(from), "fixture text `{from}` not in the URDF");
    load_str(&text.replacen(from, to, 1), Path::new("edited.urdf"))
}

#[test]
fn masses_add_up_to_table1() {
    let g = common::reference_rig();
    assert!(
        (g.motion_platform_mass() - MOTION_PLATFORM_MASS).abs() < 1e-9,
        "{}",
        g.motion_platform_mass()
    );
    assert!((g.payload.mass - PAYLOAD_MASS).abs() < 1e-9);
}

#[test]
fn written_urdf_loads_back_to_the_same_geometry() {
    let g = common::reference_rig();
    let again = load_str(&to_urdf(&g, "again", "round trip"), Path::new("again.urdf")).unwrap();
    for (a, b) in g.legs.iter().zip(again.legs.iter()) {
        assert!((a.base_anchor - b.base_anchor).norm() < 1e-8);
        assert!((a.platform_anchor - b.platform_anchor).norm() < 1e-8);
        assert!((a.length_min - b.length_min).abs() < 1e-8);
        assert!((a.length_max - b.length_max).abs() < 1e-8);
        assert!(
            a.base_joint
                .frame_in_base
                .angle_to(&b.base_joint.frame_in_base)
                < 1e-9
        );
    }
    assert!((g.payload.inertia_at_com - again.payload.inertia_at_com).amax() < 1e-6);
}

#[test]
fn workspace_reproduces_table1_within_ten_percent() {
    let g = common::reference_rig();
    let ex = table1_excursions(&g).unwrap();
    for (e, (axis, lo, hi)) in ex.iter().zip(TABLE1_EXCURSIONS.iter()) {
        assert_eq!(e.axis, *axis);
        for (model, table) in [(e.min, *lo), (e.max, *hi)] {
            let dev = relative_deviation(*axis, model, table);
            assert!(
                dev.abs() <= 0.10,
                "{}: model {model} vs Table 1 {table} ({:+.1}%)",
                axis.name(),
                dev * 100.0
            );
        }
    }
}

#[test]
fn footprint_holds_the_joints() {
    let g = common::reference_rig();
    let [length, width] = stewart_model::reference::FOOTPRINT;
    for leg in &g.legs {
        for a in [leg.base_anchor, leg.platform_anchor] {
            assert!(
                a.x.abs() <= length / 2.0 && a.y.abs() <= width / 2.0,
                "{a:?}"
            );
        }
    }
}

#[test]
fn malformed_urdf_is_rejected_with_the_file_name() {
    let e = load_str("<robot name=\"x\"><link name=", Path::new("broken.urdf")).unwrap_err();
    assert!(matches!(e, ModelError::Urdf { .. }));
    assert!(e.to_string().starts_with("broken.urdf"), "{e}");
}

#[test]
fn missing_closure_anchor_names_the_link() {
    let e = load_edited(
        "<link name=\"leg3_platform_anchor\">",
        "<link name=\"leg3_platform_anchr\">",
    )
    .unwrap_err();
    // The joint that names it is refused first: it joins a link the file
    // does not define.
    assert!(e.to_string().contains("leg3_platform_anchor"), "{e}");
    assert!(
        matches!(&e, ModelError::BadJoint { joint, .. } if joint == "leg3_platform_joint"),
        "{e:?}"
    );
}

/// The URDF with joint `joint`'s origin moved by `dx` [m] along x.
fn shift_joint_origin(text: &str, joint: &str, dx: f64) -> String {
    let start = text
        .find(&format!("<joint name=\"{joint}\""))
        .expect("joint in URDF");
    let from = start + text[start..].find("xyz=\"").unwrap() + 5;
    let to = from + text[from..].find('"').unwrap();
    let xyz: Vec<f64> = text[from..to]
        .split_whitespace()
        .map(|v| v.parse().unwrap())
        .collect();
    format!(
        "{}{} {} {}{}",
        &text[..from],
        xyz[0] + dx,
        xyz[1],
        xyz[2],
        &text[to..]
    )
}

#[test]
fn closure_gap_names_both_links() {
    let edited = shift_joint_origin(&common::reference_rig_text(), "leg2_platform_joint", 0.01);
    let e = load_str(&edited, Path::new("gap.urdf")).unwrap_err();
    match &e {
        ModelError::ClosureGap { leg: 2, gap_m, .. } => assert!((gap_m - 0.01).abs() < 1e-9, "{e}"),
        other => panic!("expected a closure gap on leg 2, got {other:?}"),
    }
    let message = e.to_string();
    assert!(
        message.contains("gap.urdf")
            && message.contains("leg2_rod_tip")
            && message.contains("leg2_platform_anchor"),
        "{message}"
    );
}

#[test]
fn wrong_joint_type_names_the_joint() {
    let e = load_edited(
        "<joint name=\"leg5_slide\" type=\"prismatic\">",
        "<joint name=\"leg5_slide\" type=\"fixed\">",
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("leg5_slide") && e.to_string().contains("Prismatic"),
        "{e}"
    );
}

#[test]
fn massive_convention_frame_is_rejected() {
    let e = load_edited(
        "<link name=\"leg4_rod_tip\">",
        "<link name=\"leg4_rod_tip\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>",
    )
    .unwrap_err();
    assert!(e.to_string().contains("leg4_rod_tip"), "{e}");
}

#[test]
fn unreachable_pose_names_the_violated_limit() {
    let g = common::reference_rig();
    let mut pose = g.neutral_pose;
    pose.position.z += 0.5;
    match check_reachable(&g, &pose) {
        Err(KinematicsError::Unreachable { violations }) => {
            assert!(
                violations
                    .iter()
                    .any(|(l, m)| matches!(l, Limit::LegLongest { .. }) && *m < -0.1),
                "{violations:?}"
            );
            let text = KinematicsError::Unreachable { violations }.to_string();
            assert!(
                text.contains("stroke (longest)") && text.contains("mm"),
                "{text}"
            );
        }
        other => panic!("expected Unreachable, got {other:?}"),
    }
}

/// Issue 16: one payload rule, which refuses what cannot be scaled.
#[test]
fn payload_scales_its_inertia_keeps_its_centre_and_refuses_a_model_without_one() {
    let g = common::reference_rig();
    let half = g.payload_scaled_to(0.5 * g.payload.mass).unwrap();
    assert_eq!(half.mass, 0.5 * g.payload.mass);
    assert_eq!(half.center_of_mass, g.payload.center_of_mass);
    assert!((half.inertia_at_com * 2.0 - g.payload.inertia_at_com).norm() < 1e-12);
    assert_eq!(g.payload_scaled_to(0.0).unwrap().inertia_at_com.norm(), 0.0);
    for bad in [-1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            g.payload_scaled_to(bad),
            Err(stewart_model::error::PayloadError::NotAMass { .. })
        ));
    }
    let mut bare = g.clone();
    bare.payload = stewart_model::inertia::MassProperties::zero();
    let e = bare.payload_scaled_to(300.0).unwrap_err();
    assert_eq!(
        e.to_string(),
        "the model has no payload body to scale to 300 kg"
    );
    assert_eq!(bare.payload_scaled_to(0.0).unwrap().mass, 0.0);
}
