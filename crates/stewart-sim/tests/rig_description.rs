//! The simulated rig takes its channels from the rig description: the
//! sensors quantise on the file's ranges, the D/A span and the valve
//! amplifiers are the file's, a rig without pressure transducers reports
//! none, and a length range short of the stroke is refused (issue 17).

mod common;

use stewart_rig::description::RigDescription;
use stewart_rig::rig::Rig;
use stewart_sim::actuator::hydraulic::HydraulicParameters;
use stewart_sim::rig::{ActuatorChoice, SimRigBuilder, SimulatedRig};

fn reference() -> &'static str {
    include_str!("../../../models/reference-rig.toml")
}

fn paper_model() -> &'static str {
    include_str!("../../../models/paper-model-rig.toml")
}

fn rig_from(text: &str) -> RigDescription {
    RigDescription::parse(text, "test-rig.toml").unwrap()
}

fn hydraulic() -> ActuatorChoice {
    ActuatorChoice::Hydraulic(Box::new(HydraulicParameters::reference()))
}

fn started(mut rig: SimulatedRig) -> SimulatedRig {
    rig.configure().unwrap();
    rig.activate().unwrap();
    rig
}

#[test]
fn lengths_are_quantised_on_the_files_channels() {
    let g = common::rig();
    // Twice the span: codes twice as wide, centred on the same 0 V.
    let coarse =
        rig_from(&paper_model().replace("per_volt = 0.0112773835", "per_volt = 0.022554767"));
    for description in [RigDescription::paper_model(), coarse] {
        let channel = description.leg_length[0];
        let mut rig = started(
            SimRigBuilder::new(&g)
                .rig(description)
                .with_sensors(|s| s.noise_volts = 0.0)
                .build_unsupervised()
                .unwrap(),
        );
        let read = rig.read().unwrap();
        let truth = rig.truth().legs.length;
        for i in 0..6 {
            let l = read.leg_length[i];
            // A code centre of this channel, within half a code of the truth.
            let code = channel.volts_to_counts(channel.volts_of_si(l));
            assert!(
                (channel.si_of_counts(code) - l).abs() < 1e-12,
                "leg {i}: {l}"
            );
            assert!((l - truth[i]).abs() <= 0.5 * channel.resolution() + 1e-12);
        }
    }
}

#[test]
fn the_d_a_span_and_the_valve_amplifiers_are_the_files() {
    let g = common::rig();
    let build = |description: RigDescription| {
        SimRigBuilder::new(&g)
            .rig(description)
            .actuators(hydraulic())
            .build_unsupervised()
            .unwrap()
    };
    let reference_rig = build(RigDescription::reference());
    assert_eq!(reference_rig.info().max_volts, 10.0);
    let hold = reference_rig.hold_command().volts;
    // A 5 V range and an amplifier of twice the gain: the same holding
    // current is half the volts.
    let text = reference()
        .replace(
            "volts = [-10.0, 10.0]\nunit = \"A\"",
            "volts = [-5.0, 5.0]\nunit = \"A\"",
        )
        .replace("per_volt = 1.5e-3", "per_volt = 3.0e-3");
    let other = build(rig_from(&text));
    assert_eq!(other.info().max_volts, 5.0);
    let halved = other.hold_command().volts;
    for i in 0..6 {
        assert!(
            (halved[i] - 0.5 * hold[i]).abs() < 1e-12,
            "{halved} vs {hold}"
        );
    }
}

#[test]
fn a_rig_without_pressure_transducers_reads_none() {
    let g = common::rig();
    let text = reference();
    let cut = text.find("# Pressure transducers").unwrap();
    let end = text.find("# Servo valves").unwrap();
    let bare = rig_from(&format!("{}{}", &text[..cut], &text[end..]));
    let mut rig = started(
        SimRigBuilder::new(&g)
            .rig(bare)
            .actuators(hydraulic())
            .build_unsupervised()
            .unwrap(),
    );
    let read = rig.read().unwrap();
    assert!(read.chamber_pressure.is_none() && read.supply_pressure.is_none());
    let mut rig = started(
        SimRigBuilder::new(&g)
            .actuators(hydraulic())
            .build_unsupervised()
            .unwrap(),
    );
    let supply = rig.read().unwrap().supply_pressure.unwrap();
    assert!((supply - rig.truth().hydraulics.unwrap().supply_pressure).abs() < 50e3);
}

#[test]
fn a_length_range_short_of_the_stroke_is_refused() {
    let g = common::rig();
    let short = rig_from(&reference().replace("per_volt = 0.0112773835", "per_volt = 0.011"));
    let e = SimRigBuilder::new(&g)
        .rig(short)
        .build_unsupervised()
        .err()
        .expect("refused")
        .to_string();
    assert!(
        e.contains("test-rig.toml: leg_length (leg 1)") && e.contains("stroke"),
        "{e}"
    );
}

#[test]
fn commands_go_out_on_the_d_a_codes() {
    let g = common::rig();
    let channel = RigDescription::paper_model().valve[0];
    let step = channel.span_volts() / channel.codes() as f64;
    // The truth after one period with `volts` written on leg 1.
    let after = |volts: f64| {
        let mut rig = started(SimRigBuilder::new(&g).build_unsupervised().unwrap());
        let mut command = rig.hold_command();
        command.volts[0] = volts;
        rig.write(&command).unwrap();
        rig.wait().unwrap();
        rig.truth().actuator_position
    };
    let code = channel.output_counts(1.0);
    let exact = channel.output_volts(code);
    // Anything within the code's half step puts out the same voltage ...
    assert_eq!(after(exact - 0.4 * step), after(exact + 0.4 * step));
    // ... the next code does not, and beyond the range the output saturates.
    assert_ne!(after(exact), after(exact + step));
    assert_eq!(
        after(25.0),
        after(channel.output_volts(channel.codes() as u16 - 1))
    );
}

#[test]
fn deflection_is_read_through_its_a_d_on_the_paper_rig_and_absent_on_the_hydraulic() {
    let g = common::rig();
    let mut paper = started(
        SimRigBuilder::new(&g)
            .with_sensors(|s| s.noise_volts = 0.0)
            .build_unsupervised()
            .unwrap(),
    );
    let read = paper.read().unwrap();
    let truth = paper.truth();
    let channels = RigDescription::paper_model().deflection.unwrap();
    let (z1, z1_rate) = (read.deflection.unwrap(), read.deflection_rate.unwrap());
    for i in 0..6 {
        let c = channels.deflection[i];
        let exact = truth.actuator_position[i] - truth.legs.length[i];
        // A code centre, within half a code of the true deflection.
        let code = c.volts_to_counts(c.volts_of_si(z1[i]));
        assert!((c.si_of_counts(code) - z1[i]).abs() < 1e-15, "leg {i}");
        assert!((z1[i] - exact).abs() <= 0.5 * c.resolution() + 1e-15);
        assert!(exact.abs() > 10.0 * c.resolution(), "the static load shows");
        assert!(z1_rate[i].abs() <= 0.5 * channels.rate[i].resolution() + 1e-15);
    }
    let mut hydraulic = started(
        SimRigBuilder::new(&g)
            .actuators(hydraulic())
            .build_unsupervised()
            .unwrap(),
    );
    let read = hydraulic.read().unwrap();
    assert!(read.deflection.is_none() && read.deflection_rate.is_none());
    // The reference (hydraulic) rig's file cannot drive paper-model actuators.
    let e = SimRigBuilder::new(&g)
        .rig(RigDescription::reference())
        .build_unsupervised()
        .err()
        .expect("refused")
        .to_string();
    assert!(e.contains("valve.unit = \"A\""), "{e}");
}

#[test]
fn a_frozen_deflection_channel_repeats_its_reading() {
    use stewart_sim::rig::PlantFault;
    use stewart_sim::sensors::SensorFault;
    let g = common::rig();
    let mut rig = started(SimRigBuilder::new(&g).build_unsupervised().unwrap());
    rig.schedule_fault(
        0.0,
        PlantFault::DeflectionSensor(SensorFault::Freeze { leg: 2 }),
    )
    .unwrap();
    let mut command = rig.hold_command();
    let mut readings = Vec::new();
    for k in 0..20 {
        // A swinging command moves every deflection.
        command.volts[2] += if k % 2 == 0 { 0.5 } else { -0.5 };
        rig.write(&command).unwrap();
        rig.wait().unwrap();
        readings.push(rig.read().unwrap().deflection.unwrap());
    }
    assert!(readings.iter().all(|d| d[2] == readings[0][2]));
    assert!(readings.iter().any(|d| d[1] != readings[0][1]));
    let mut hydraulic = SimRigBuilder::new(&g)
        .actuators(hydraulic())
        .build_unsupervised()
        .unwrap();
    assert!(
        hydraulic
            .schedule_fault(
                0.0,
                PlantFault::DeflectionSensor(SensorFault::Freeze { leg: 2 })
            )
            .is_err()
    );
}
