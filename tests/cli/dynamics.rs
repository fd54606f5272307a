//! `dynamics`: leg forces of a motion, payload, errors.

use crate::util::{json, stderr, stewart};
fn leg_forces(args: &[&str]) -> Vec<f64> {
    let out = json(&stewart(args));
    out["leg_forces_n"]
        .as_array()
        .expect("leg_forces_n")
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect()
}

#[test]
fn dynamics_prints_the_static_leg_forces_and_follows_the_payload() {
    let loaded = leg_forces(&[
        "dynamics",
        "--pose",
        "0,0,0,0,0,0",
        "--payload-kg",
        "500",
        "--json",
    ]);
    let empty = leg_forces(&[
        "dynamics",
        "--pose",
        "0,0,0,0,0,0",
        "--payload-kg",
        "0",
        "--json",
    ]);
    assert_eq!(loaded.len(), 6);
    // Symmetric rig, payload on the axis: six equal forces.
    for f in &loaded {
        assert!((f - loaded[0]).abs() < 1e-6 * loaded[0], "{loaded:?}");
    }
    // 500 kg more shared by six legs inclined at most 25° from vertical.
    let added = 6.0 * (loaded[0] - empty[0]);
    let weight = 500.0 * 9.80665;
    assert!(
        added > weight && added < weight / 25f64.to_radians().cos(),
        "{added} N"
    );
    let accelerating = leg_forces(&[
        "dynamics",
        "--pose",
        "0,0,0,0,0,0",
        "--acceleration",
        "0,0,1000,0,0,0",
        "--json",
    ]);
    assert!(
        accelerating[0] > loaded[0],
        "upward acceleration needs more force"
    );
}

#[test]
fn dynamics_rejects_a_negative_payload_and_an_unreachable_pose() {
    let out = stewart(&["dynamics", "--pose", "0,0,0,0,0,0", "--payload-kg", "-3"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--payload-kg: -3 kg"),
        "{}",
        stderr(&out)
    );
    let out = stewart(&["dynamics", "--pose", "0,0,0,0,30,0"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--pose 0,0,0,0,30,0"),
        "{}",
        stderr(&out)
    );
    let out = stewart(&["dynamics", "--pose", "0,0,0,0,0,0", "--velocity", "1,2"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--velocity: expected 6"),
        "{}",
        stderr(&out)
    );
}
