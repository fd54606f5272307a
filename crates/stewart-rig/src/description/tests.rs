//! The shipped rig file, and one case per rule with the message it must give.

use super::*;
use crate::channels::Unit;

const REFERENCE: &str = include_str!("../../../../models/reference-rig.toml");

/// The reference file with `from` replaced by `to` (which must occur).
fn edited(from: &str, to: &str) -> String {
    assert!(
        REFERENCE.contains(from),
        "{from:?} not in the reference file"
    );
    REFERENCE.replacen(from, to, 1)
}

fn error_of(text: &str) -> String {
    RigDescription::parse(text, "rig.toml")
        .expect_err("must be refused")
        .to_string()
}

#[test]
fn the_reference_rig_reads_as_documented() {
    let r = RigDescription::reference();
    assert_eq!(r.cards.len(), 3);
    assert_eq!(r.rating.leg_stiffness, 4.0e7);
    let l = r.leg_length[3];
    assert_eq!((l.card, l.channel, l.bits, l.unit), (1, 3, 12, Unit::Metre));
    let (lo, hi) = l.si_range();
    assert!((lo - 0.528433522).abs() < 1e-12 && (hi - 0.753981192).abs() < 1e-12);
    // 55 µm a count, as the file's comment says.
    assert!(
        (l.resolution() - 55.07e-6).abs() < 0.01e-6,
        "{}",
        l.resolution()
    );
    let p = r
        .pressure
        .expect("the reference rig has pressure transducers");
    assert_eq!((p.supply.card, p.supply.channel), (2, 12));
    assert_eq!(p.chamber_b[0].si_of_volts(10.0), 101_325.0 + 16e6);
    assert_eq!(r.max_valve_volts(), 10.0);
    assert_eq!(r.valve[5].si_of_volts(10.0), 0.015);
    r.check_stroke(&[0.528433522; 6], &[0.753981192; 6])
        .unwrap();
}

#[test]
fn a_length_range_short_of_the_stroke_is_refused() {
    let r = RigDescription::reference();
    let mut max = [0.753981192; 6];
    max[4] = 0.76;
    let e = r
        .check_stroke(&[0.528433522; 6], &max)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("models/reference-rig.toml: leg_length (leg 5)"),
        "{e}"
    );
    assert!(e.contains("0.760000"), "{e}");
}

#[test]
fn per_channel_calibration_is_read_per_leg() {
    let text = edited(
        "offset = 0.641207357 ",
        "offset = [0.641, 0.642, 0.643, 0.644, 0.645, 0.646] ",
    );
    let r = RigDescription::parse(&text, "rig.toml").unwrap();
    assert_eq!(r.leg_length[2].offset, 0.643);
    let e = error_of(&edited("offset = 0.641207357 ", "offset = [0.641, 0.642] "));
    assert!(
        e.contains("leg_length.offset = [0.641, 0.642]: give 1 or 6 values"),
        "{e}"
    );
}

#[test]
fn a_rig_without_pressure_transducers_is_a_rig() {
    let cut = REFERENCE.find("[chamber_a_pressure]").unwrap();
    let end = REFERENCE.find("# Servo valves").unwrap();
    let text = format!("{}{}", &REFERENCE[..cut], &REFERENCE[end..]);
    assert!(
        RigDescription::parse(&text, "rig.toml")
            .unwrap()
            .pressure
            .is_none()
    );
    let end = REFERENCE.find("[supply_pressure]").unwrap();
    let valve = REFERENCE.find("# Servo valves").unwrap();
    let text = format!("{}{}", &REFERENCE[..end], &REFERENCE[valve..]);
    assert!(error_of(&text).contains("give all three sections or none"));
}

#[test]
fn every_rule_names_the_file_field_and_value() {
    let cases = [
        (
            edited("[rig]\n", "[rig]\ncolour = 1\n"),
            "unknown field `colour`",
        ),
        (
            edited("kind = \"pcl726\"", "kind = \"pcl812\""),
            "rig.toml: card[0].kind = \"pcl812\": expected \"pcl726\" or \"pcl818h\"",
        ),
        (
            edited("name = \"ad2\"", "name = \"ad1\""),
            "card[2].name = \"ad1\": named twice",
        ),
        (
            edited("base_address = 0x310", "base_address = 0x305"),
            "card[2].base_address = 0x305: must be a multiple of 0x10 below 0x400",
        ),
        (
            edited("base_address = 0x310", "base_address = 0x300"),
            "card[2].base_address = 0x300: overlaps card \"ad1\" at 0x300",
        ),
        (
            edited("card = \"da\"", "card = \"ad3\""),
            "valve.card = \"ad3\": no card of that name",
        ),
        (
            edited("card = \"da\"", "card = \"ad2\""),
            "valve.card = \"ad2\": must be a D/A (output) card",
        ),
        (
            edited(
                "channels = [6, 7, 8, 9, 10, 11]",
                "channels = [6, 7, 8, 9, 10, 16]",
            ),
            "leg_rate.channels = 16: the pcl818h has channels 0…15",
        ),
        (
            edited(
                "channels = [6, 7, 8, 9, 10, 11]",
                "channels = [6, 7, 8, 9, 10, 5]",
            ),
            "leg_rate.channels = 5: card \"ad1\" channel 5 is already leg_length",
        ),
        (
            edited("channels = [12]", "channels = [12, 13]"),
            "supply_pressure.channels = [12, 13]: needs 1 channel(s)",
        ),
        (
            edited("unit = \"m/s\"", "unit = \"mm/s\""),
            "leg_rate.unit = \"mm/s\": leg_rate is calibrated in \"m/s\"",
        ),
        (
            edited(
                "volts = [-10.0, 10.0]\nunit = \"m\"",
                "volts = [-3.0, 3.0]\nunit = \"m\"",
            ),
            "leg_length.volts = [-3, 3]: not a range of the pcl818h",
        ),
        (
            edited("per_volt = 0.05", "per_volt = nan"),
            "leg_rate.per_volt = NaN: must be finite",
        ),
        (
            edited("per_volt = 0.05", "per_volt = 0.0"),
            "leg_rate.per_volt = 0: must not be zero",
        ),
        (
            edited(
                "leg_stiffness_n_per_m = 4.0e7",
                "leg_stiffness_n_per_m = -4.0e7",
            ),
            "rating.leg_stiffness_n_per_m = -40000000: must be finite and positive",
        ),
        (
            edited(
                "volts = [-10.0, 10.0]\nunit = \"A\"",
                "volts = [0.0, 10.0]\nunit = \"A\"",
            ),
            "valve.volts = [0, 10]: leg 1: a valve needs a range symmetric about 0 V",
        ),
        (edited("[valve]", "[valves]"), "unknown field `valves`"),
    ];
    for (text, message) in cases {
        let e = error_of(&text);
        assert!(e.starts_with("rig.toml: "), "{e}");
        assert!(e.contains(message), "expected {message:?} in {e:?}");
    }
}

#[test]
fn a_missing_or_huge_file_is_refused_with_its_name() {
    let e = RigDescription::load(Path::new("/nonexistent/rig.toml"))
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("/nonexistent/rig.toml: "), "{e}");
    let e = RigDescription::load(Path::new("/dev/zero"))
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("/dev/zero: "), "{e}");
}
