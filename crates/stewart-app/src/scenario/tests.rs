//! The scenario rules, each case a file one edit away from a valid one;
//! the message must name the file, the field and the value. The CLI's own
//! tests keep only what needs the binary (exit codes, nothing written).

use std::path::Path;

use super::Scenario;

/// A 3 s heave sine on the analytic plant with PID, valid as it is.
const SHORT_SINE: &str = include_str!("../../../../tests/fixtures/short-sine.toml");

fn parse(name: &str, text: &str) -> anyhow::Result<Scenario> {
    // A path beside the shipped scenarios, so relative files resolve there.
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios")
        .join(format!("{name}.toml"));
    Scenario::parse(&path, text)
}

#[test]
fn the_base_case_is_valid_and_in_si() {
    let s = parse("short", SHORT_SINE).unwrap();
    assert_eq!(s.duration, 3.0);
    assert_eq!(s.period, 1e-3);
    assert_eq!(s.criteria.rms_leg_error, Some(1e-3));
    // No rated payload declared: the model file's, 500 kg.
    assert_eq!(s.rated_geometry.payload.mass, s.model_geometry.payload.mass);
    assert!(s.faults.is_empty());
    // A deflection fault on the paper-model rig reaches its transducers.
    let text = SHORT_SINE.replace(
        "[criteria]",
        "[[faults]]\nat_s = 1.0\nkind = \"sensor-freeze\"\nleg = 4\nchannel = \"deflection\"\n[criteria]",
    );
    let s = parse("short", &text).unwrap();
    assert_eq!(
        s.faults[0].fault,
        stewart_sim::rig::PlantFault::DeflectionSensor(stewart_sim::sensors::SensorFault::Freeze {
            leg: 3
        })
    );
}

#[test]
fn every_rule_names_file_field_and_value() {
    let cases = [
        (
            "unknown-key",
            SHORT_SINE.replace("[controller]\nkind", "[controller]\ngain = 3\nkind"),
            "unknown field `gain`",
        ),
        (
            "bad-value",
            SHORT_SINE.replace("duration_s = 3.0", "duration_s = -3.0"),
            "field `scenario.duration_s` = -3",
        ),
        (
            "bad-kind",
            SHORT_SINE.replace("mechanics = \"analytic\"", "mechanics = \"mujoco\""),
            "field `plant.mechanics` = \"mujoco\"",
        ),
        (
            "outside",
            SHORT_SINE
                .replace("amplitude_mm = 20.0", "amplitude_mm = 150.0")
                .replace("frequency_hz = 0.5", "frequency_hz = 0.1")
                .replace("blend_s = 1.0", "blend_s = 3.0")
                .replace("duration_s = 3.0", "duration_s = 6.0"),
            "leaves the workspace",
        ),
        (
            "too-fast",
            SHORT_SINE
                .replace("amplitude_mm = 20.0", "amplitude_mm = 5.0")
                .replace("frequency_hz = 0.5", "frequency_hz = 8.0"),
            "beyond Table 1's ±1 g",
        ),
        (
            "too-quick",
            SHORT_SINE
                .replace("amplitude_mm = 20.0", "amplitude_mm = 100.0")
                .replace("frequency_hz = 0.5", "frequency_hz = 0.6"),
            "beyond the supervisor's 0.3 m/s",
        ),
        (
            "bad-inertia",
            SHORT_SINE.replace("[controller]", "[payload]\nmass_kg = 100.0\ninertia_kg_m2 = [1.0, 1.0, 5.0, 0.0, 0.0, 0.0]\n[controller]"),
            "field `payload.inertia_kg_m2`",
        ),
        (
            "missing",
            SHORT_SINE.replace("[controller]\nkind = \"pid\"\n", "[controller]\n"),
            "missing field `kind`",
        ),
        (
            "cold-oil",
            SHORT_SINE.replace(
                "mechanics = \"analytic\"",
                "mechanics = \"analytic\"\nactuator = \"hydraulic\"\noil_temperature_c = -5.0",
            ),
            "field `plant.oil_temperature_c` = -5",
        ),
        (
            "adaptive-on-oil",
            SHORT_SINE
                .replace(
                    "mechanics = \"analytic\"",
                    "mechanics = \"analytic\"\nactuator = \"hydraulic\"",
                )
                .replace("kind = \"pid\"", "kind = \"adaptive-backstepping\""),
            "needs plant.actuator = \"paper\"",
        ),
        (
            "valve-on-paper",
            SHORT_SINE.replace(
                "[criteria]",
                "[[faults]]\nat_s = 1.0\nkind = \"stuck-valve\"\nleg = 2\n[criteria]",
            ),
            "needs plant.actuator = \"hydraulic\"",
        ),
        (
            "long",
            SHORT_SINE.replace("duration_s = 3.0", "duration_s = 1e9"),
            "field `scenario.duration_s` = 1000000000: must be at most 3600 s",
        ),
        (
            "fast",
            SHORT_SINE.replace("mechanics = \"analytic\"", "mechanics = \"analytic\"\nperiod_ms = 1e-6"),
            "field `plant.period_ms` = 0.000001: must be within 0.1…10 ms",
        ),
        (
            "late",
            SHORT_SINE.replace("[criteria]", "[sensors]\ndelay_samples = 1000000000000000000\n[criteria]"),
            "field `sensors.delay_samples` = 1000000000000000000: must be at most 1000",
        ),
        (
            "escaped",
            SHORT_SINE.replace("name = \"short\"", "name = \"../../escaped\""),
            "field `scenario.name` = \"../../escaped\"",
        ),
        (
            "absolute",
            SHORT_SINE.replace("name = \"short\"", "name = \"/tmp/x\""),
            "field `scenario.name` = \"/tmp/x\"",
        ),
        (
            "nan-offset",
            SHORT_SINE.replace(
                "[criteria]",
                "[[faults]]\nat_s = 1.0\nkind = \"sensor-offset\"\nleg = 2\noffset_mm = nan\n[criteria]",
            ),
            "field `faults[0].offset_mm` = NaN",
        ),
        (
            "bad-channel",
            SHORT_SINE.replace(
                "[criteria]",
                "[[faults]]\nat_s = 1.0\nkind = \"sensor-freeze\"\nleg = 2\nchannel = \"pressure\"\n[criteria]",
            ),
            "field `faults[0].channel` = \"pressure\": expected \"length\" or \"deflection\"",
        ),
        (
            "adaptive-rate-on-pid",
            SHORT_SINE.replace("[controller]\nkind = \"pid\"", "[controller]\nkind = \"pid\"\nadaptive_rigid_body_rate = 0.1"),
            "field `controller.adaptive_rigid_body_rate` = 0.1: applies to kind = \"adaptive-backstepping\" only",
        ),
        (
            "negative-rate",
            SHORT_SINE.replace(
                "[controller]\nkind = \"pid\"",
                "[controller]\nkind = \"adaptive-backstepping\"\nadaptive_stiffness_rate_n_per_m3 = -1.0",
            ),
            "field `controller.adaptive_stiffness_rate_n_per_m3` = -1",
        ),
        (
            "bad-fraction",
            SHORT_SINE.replace(
                "rms_leg_error_mm = 1.0",
                "rms_leg_error_mm = 1.0\nslew_limited_fraction = 1.5",
            ),
            "field `criteria.slew_limited_fraction` = 1.5",
        ),
        (
            "missing-hydraulics",
            SHORT_SINE.replace(
                "mechanics = \"analytic\"",
                "mechanics = \"analytic\"\nactuator = \"hydraulic\"\nhydraulics = \"nowhere.toml\"",
            ),
            "nowhere.toml",
        ),
    ];
    for (name, text, expected) in cases {
        let e = format!("{:#}", parse(name, &text).unwrap_err());
        assert!(
            e.contains(&format!("{name}.toml")) && e.contains(expected),
            "{name}: {e}"
        );
    }
}

#[test]
fn a_pose_file_must_cover_the_run_and_be_named() {
    let csv = |file: &str, duration: &str| {
        SHORT_SINE
            .replace("kind = \"axis-sine\"", "kind = \"csv\"")
            .replace("axis = \"heave\"", file)
            .replace("amplitude_mm = 20.0\n", "")
            .replace("frequency_hz = 0.5\n", "")
            .replace("blend_s = 1.0\n", "")
            .replace("duration_s = 3.0", duration)
    };
    // The shipped lane change, beside the scenarios.
    let s = parse(
        "lane",
        &csv("file = \"poses/lane-change.csv\"", "duration_s = 3.0"),
    );
    assert!(s.is_ok(), "{:#}", s.unwrap_err());
    let e = format!(
        "{:#}",
        parse(
            "long",
            &csv("file = \"poses/lane-change.csv\"", "duration_s = 1000.0")
        )
        .unwrap_err()
    );
    assert!(
        e.contains("field `scenario.duration_s` = 1000") && e.contains("ends at"),
        "{e}"
    );
    let e = format!(
        "{:#}",
        parse("nofile", &csv("", "duration_s = 3.0")).unwrap_err()
    );
    assert!(e.contains("field `trajectory.file` = missing"), "{e}");
}

#[test]
fn a_rig_file_is_read_and_must_span_the_stroke() {
    let reference = include_str!("../../../../models/paper-model-rig.toml");
    let dir = std::env::temp_dir().join(format!("stewart-rig-file-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let with_rig = SHORT_SINE.replace(
        "mechanics = \"analytic\"",
        "mechanics = \"analytic\"\nrig = \"rig.toml\"",
    );
    let scenario = dir.join("short.toml");
    let rig = dir.join("rig.toml");
    std::fs::write(
        &rig,
        reference.replace(
            "leg_stiffness_n_per_m = 4.0e7",
            "leg_stiffness_n_per_m = 3.0e7",
        ),
    )
    .unwrap();
    let s = Scenario::parse(&scenario, &with_rig).unwrap();
    assert_eq!(s.rig.rating.leg_stiffness, 3.0e7);
    assert!(s.rig.source.ends_with("rig.toml"));
    // A 2 mm shorter span on each side leaves the end stops unseen.
    std::fs::write(
        &rig,
        reference.replace("per_volt = 0.0112773835", "per_volt = 0.0110773835"),
    )
    .unwrap();
    let e = format!("{:#}", Scenario::parse(&scenario, &with_rig).unwrap_err());
    assert!(
        e.contains("short.toml")
            && e.contains("plant.rig")
            && e.contains("leg_length (leg 1)")
            && e.contains("must span the model's stroke"),
        "{e}"
    );
    std::fs::write(
        &rig,
        reference.replace("kind = \"pcl726\"", "kind = \"pcl727\""),
    )
    .unwrap();
    let e = format!("{:#}", Scenario::parse(&scenario, &with_rig).unwrap_err());
    assert!(e.contains("card[0].kind = \"pcl727\""), "{e}");
    // The hydraulic rig's valve channels cannot drive the paper-model actuators.
    std::fs::write(&rig, include_str!("../../../../models/reference-rig.toml")).unwrap();
    let e = format!("{:#}", Scenario::parse(&scenario, &with_rig).unwrap_err());
    assert!(
        e.contains("plant.rig") && e.contains("paper-model actuators need force channels"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn sweeps_are_bounded_before_anything_is_planned() {
    use crate::scenario::vary::parse_range;
    use crate::sweep::{MAX_RUNS, check_size};
    let grid = |spec: &[&str]| {
        spec.iter()
            .map(|v| parse_range(v).unwrap())
            .collect::<Vec<_>>()
    };
    assert_eq!(
        check_size(&grid(&["payload_kg=0..500:6", "f=0.25..1.5:6"]), None).unwrap(),
        36
    );
    let e = check_size(
        &grid(&["payload_kg=0..500:100000", "f=0.25..1.5:100000"]),
        None,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("payload_kg:100000 × f:100000") && e.contains("more than the 10000"),
        "{e}"
    );
    let huge = grid(&["payload_kg=0..500:18446744073709551615"]);
    assert!(check_size(&huge, None).is_err());
    assert!(
        check_size(&[], Some(0))
            .unwrap_err()
            .to_string()
            .contains("--monte-carlo 0")
    );
    assert!(check_size(&[], Some(MAX_RUNS + 1)).is_err());
    assert_eq!(check_size(&[], Some(MAX_RUNS)).unwrap(), MAX_RUNS);
    // The scenario file itself is read with a cap.
    let e = format!("{:#}", Scenario::load(Path::new("/dev/zero")).unwrap_err());
    assert!(e.contains("/dev/zero") && e.contains("larger than"), "{e}");
}
