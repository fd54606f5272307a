//! `ik`, `fk`, `workspace` and the model file: flags, JSON, errors.

use std::process::Command;

use crate::util::{json, reference_rig, stderr, stewart, temp_dir};
#[test]
fn ik_then_fk_round_trips_through_the_cli() {
    let pose = [12.5, -30.0, 40.0, 2.0, -3.0, 5.0];
    let pose_arg = pose.map(|v| v.to_string()).join(",");
    let ik = json(&stewart(&["ik", "--pose", &pose_arg, "--json"]));
    let lengths: Vec<f64> = ik["leg_lengths_mm"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(lengths.len(), 6);
    let legs_arg = lengths
        .iter()
        .map(|v| format!("{v:.9}"))
        .collect::<Vec<_>>()
        .join(",");
    let fk = json(&stewart(&["fk", "--legs", &legs_arg, "--json"]));
    // Leg lengths printed to 1e-9 mm; the pose comes back to well under 1e-6 mm/deg.
    for (key, want) in ["x", "y", "z", "roll", "pitch", "yaw"].iter().zip(pose) {
        let got = fk["pose"][key].as_f64().unwrap();
        assert!((got - want).abs() < 1e-6, "{key}: {got} vs {want}");
    }
}

#[test]
fn ik_at_neutral_gives_the_neutral_lengths_of_the_model() {
    let ik = json(&stewart(&[
        "ik",
        "--pose",
        "0,0,0,0,0,0",
        "--json",
        "--model",
        reference_rig().to_str().unwrap(),
    ]));
    let text = std::fs::read_to_string(reference_rig()).unwrap();
    // The URDF's first rod tip offset is leg 1's neutral length.
    let at = text.find("<joint name=\"leg1_tip\"").unwrap();
    let origin = &text[at..];
    let xyz = &origin[origin.find("xyz=\"").unwrap() + 5..];
    let z: f64 = xyz[..xyz.find('"').unwrap()]
        .split_whitespace()
        .nth(2)
        .unwrap()
        .parse()
        .unwrap();
    let l1 = ik["leg_lengths_mm"][0].as_f64().unwrap();
    assert!((l1 - z * 1e3).abs() < 1e-6, "{l1} vs {}", z * 1e3);
}

#[test]
fn workspace_json_has_every_axis_with_heave_from_zero() {
    let ws = json(&stewart(&["workspace", "--json"]));
    for axis in ["heave", "sway", "surge", "roll", "pitch", "yaw"] {
        let range = ws[axis]
            .as_array()
            .unwrap_or_else(|| panic!("{axis} missing"));
        assert_eq!(range.len(), 2);
        assert!(range[0].as_f64().unwrap() < range[1].as_f64().unwrap());
    }
    assert!(
        ws["heave"][0].as_f64().unwrap().abs() < 1e-6,
        "heave counts from the settled pose"
    );
}

#[test]
fn unreachable_pose_is_an_error_naming_the_limit() {
    let out = stewart(&["ik", "--pose", "0,0,400,0,0,0"]);
    assert_eq!(out.status.code(), Some(2));
    let e = stderr(&out);
    assert!(
        e.contains("--pose 0,0,400,0,0,0") && e.contains("stroke (longest)"),
        "{e}"
    );
}

#[test]
fn malformed_pose_and_legs_are_errors_naming_the_flag() {
    let out = stewart(&["ik", "--pose", "1,2,3"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("--pose: expected 6"),
        "{}",
        stderr(&out)
    );
    let out = stewart(&["fk", "--legs", "700,700,700,700,700,nan"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("`nan`"), "{}", stderr(&out));
    let out = stewart(&["fk", "--legs", "100,700,700,700,700,700"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("leg 1 length 100 mm is outside its stroke"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn broken_model_file_is_an_error_naming_file_and_link() {
    let dir = temp_dir("broken_model");
    let text = std::fs::read_to_string(reference_rig()).unwrap();
    let broken = dir.join("no-anchor.urdf");
    std::fs::write(&broken, text.replace("leg6_platform_anchor", "leg6_anchor")).unwrap();
    let out = stewart(&["workspace", "--model", broken.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let e = stderr(&out);
    assert!(
        e.contains("no-anchor.urdf") && e.contains("leg6_platform_anchor"),
        "{e}"
    );
    let out = stewart(&[
        "workspace",
        "--model",
        dir.join("absent.urdf").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("absent.urdf"), "{}", stderr(&out));
}

/// The URDF must pass urdfdom's `check_urdf` (Debian package
/// liburdfdom-tools). CI installs it (`.ci/run`) and sets `CI`, so there the
/// test fails when the tool is missing; elsewhere it says so and passes.
#[test]
fn reference_rig_passes_check_urdf() {
    let output = match Command::new("check_urdf").arg(reference_rig()).output() {
        Ok(output) => output,
        Err(e) if std::env::var_os("CI").is_none() => {
            eprintln!("check_urdf not available ({e}); install liburdfdom-tools to run this check");
            return;
        }
        Err(e) => panic!("check_urdf is required in CI: {e}"),
    };
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "check_urdf failed: {text}{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(
        text.contains("robot name is: stewart_reference_rig"),
        "{text}"
    );
    assert!(
        text.contains("root Link: base_link has 7 child(ren)"),
        "{text}"
    );
}
