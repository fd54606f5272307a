//! Tests of the supervisor's checks, limits and parking.

use nalgebra::Vector6;

use super::supervisor_rig::*;
use super::{FaultReason, SafetyConfig};
use crate::dummy::DummyRig;
use crate::rig::Rig;
use crate::sample::ValveCommand;

fn dummy() -> Supervisor<DummyRig> {
    let mut s = Supervisor::new(DummyRig::example(), SafetyConfig::default());
    s.configure().unwrap();
    s.activate().unwrap();
    s
}

#[test]
fn the_supervisor_follows_the_lifecycle_of_its_rig() {
    crate::lifecycle::check_conformance(|| {
        Supervisor::new(DummyRig::example(), SafetyConfig::default())
    });
}

#[test]
fn commands_are_saturated_and_slew_limited() {
    let mut s = dummy();
    for _ in 0..20 {
        s.write(&ValveCommand {
            volts: Vector6::repeat(25.0),
        })
        .unwrap();
    }
    let written: Vec<f64> = s.inner().written.iter().map(|c| c.volts[0]).collect();
    // 2000 V/s at 1 ms: 2 V per period, then the ±10 V full scale.
    assert_eq!(&written[..6], &[2.0, 4.0, 6.0, 8.0, 10.0, 10.0]);
    // Every command was clipped to ±10 V; the first four also slewed.
    let limits = s.command_limits();
    assert_eq!(
        (
            limits.periods,
            limits.saturated,
            limits.slew_limited,
            limits.limited
        ),
        (20, 20, 4, 20)
    );
    // Within the range, a step larger than the slew limit counts as slew only.
    s.write(&ValveCommand {
        volts: Vector6::repeat(5.0),
    })
    .unwrap();
    let limits = s.command_limits();
    assert_eq!(
        (limits.saturated, limits.slew_limited, limits.limited),
        (20, 5, 21)
    );
    assert!(s.fault().is_none(), "saturation alone is no fault");
    // Parking's commands are not the controller's: not counted.
    s.park().unwrap();
    s.write(&ValveCommand {
        volts: Vector6::repeat(-25.0),
    })
    .unwrap();
    assert_eq!(s.inner().written.last().unwrap().volts[0], 6.0);
    assert_eq!(s.command_limits().periods, 21);
}

#[test]
fn sample_checks_name_leg_and_reason() {
    let mut s = dummy();
    s.read().unwrap();
    s.inner_mut().sample.leg_length[2] = 0.80;
    s.read().unwrap();
    let f = s.fault().unwrap();
    assert_eq!(f.leg, Some(3));
    assert!(
        matches!(f.reason, FaultReason::SensorOutOfRange { length } if length == 0.80),
        "{f}"
    );

    let mut s = dummy();
    s.inner_mut().sample.leg_rate[4] = 0.5;
    s.read().unwrap();
    assert!(
        s.events()
            .iter()
            .any(|e| e.leg == Some(5) && matches!(e.reason, FaultReason::LegSpeed { .. }))
    );
    // 0.5 m/s towards the long end from 125 mm away: braking at 5 m/s²
    // takes 25 mm, well short of the soft limit 10 mm before the end.
    assert!(
        !s.events()
            .iter()
            .any(|e| matches!(e.reason, FaultReason::StrokeSoftLimit { .. }))
    );

    let mut s = dummy();
    s.inner_mut().sample.leg_length[0] = 0.735;
    s.inner_mut().sample.leg_rate[0] = 0.25;
    s.read().unwrap();
    // Stops at 0.735 + 0.25²/10 = 0.74125, past the soft limit 0.75 − 0.01.
    let f = s.fault().unwrap();
    assert!(
        matches!(f.reason, FaultReason::StrokeSoftLimit { stopping_length } if (stopping_length - 0.74125).abs() < 1e-12),
        "{f}"
    );
}

#[test]
fn dropouts_are_tolerated_up_to_the_limit() {
    let mut s = dummy();
    s.inner_mut().sample.dropped[1] = true;
    for _ in 0..SafetyConfig::default().max_dropped {
        s.read().unwrap();
    }
    assert!(s.fault().is_none());
    s.read().unwrap();
    assert!(matches!(
        s.fault().unwrap().reason,
        FaultReason::SensorDropout { samples: 11 }
    ));
}

#[test]
fn a_frozen_reading_trips_the_rate_consistency_check() {
    // Length and rate both frozen, the rate at 0.1 m/s: over 20 samples the
    // rate integrates to 2 mm while the length stays put.
    let mut s = dummy();
    s.inner_mut().sample.leg_rate[2] = 0.1;
    for _ in 0..20 {
        s.read().unwrap();
        s.wait().unwrap();
    }
    assert!(
        s.fault().is_none(),
        "the window is not full before 21 samples"
    );
    s.read().unwrap();
    let f = s.fault().expect("tripped on the 21st sample");
    assert_eq!(f.leg, Some(3));
    assert!(
        matches!(f.reason, FaultReason::SensorRateMismatch { moved, integrated }
            if moved == 0.0 && (integrated - 0.002).abs() < 1e-12),
        "{f}"
    );
}

#[test]
fn a_reading_that_moves_as_its_rate_says_passes_the_consistency_check() {
    let mut s = dummy();
    s.inner_mut().sample.leg_rate[0] = 0.1;
    for _ in 0..200 {
        s.read().unwrap();
        s.wait().unwrap();
        s.inner_mut().sample.leg_length[0] += 0.1e-3;
    }
    assert!(s.fault().is_none(), "{:?}", s.events());
}

#[test]
fn the_following_error_trips_past_its_limit_and_names_the_leg() {
    let mut s = dummy();
    s.read().unwrap();
    let mut desired = Vector6::repeat(0.625);
    desired[4] += 0.049;
    s.follow(&desired);
    assert!(s.fault().is_none(), "49 mm is within the 50 mm limit");
    desired[4] += 0.002;
    s.follow(&desired);
    let f = s.fault().unwrap();
    assert_eq!(f.leg, Some(5));
    assert!(
        matches!(f.reason, FaultReason::FollowingError { error } if (error - 0.051).abs() < 1e-12),
        "{f}"
    );
}

/// Parks `s` after a following-error fault with leg 2 never moving, and
/// runs the parking until done (at most 5 s); the commands written.
fn park_with_a_leg_that_does_not_move(s: &mut Supervisor<DummyRig>) -> Vec<ValveCommand> {
    s.read().unwrap();
    s.raise(0.0, Some(2), FaultReason::FollowingError { error: 0.051 });
    s.park().unwrap();
    let mut commands = Vec::new();
    for _ in 0..5_000 {
        let sample = s.read().unwrap();
        let (command, done) = s.parking_command(&sample);
        s.write(&command).unwrap();
        commands.push(command);
        if done {
            break;
        }
        // Every leg follows the parking move but leg 2, which stays put.
        let target = 0.505;
        for i in [0, 2, 3, 4, 5] {
            let q = &mut s.inner_mut().sample.leg_length[i];
            *q = (*q - 0.02e-3).max(target);
        }
        s.wait().unwrap();
    }
    commands
}

#[test]
fn a_leg_that_does_not_follow_the_parking_move_dumps_the_supply() {
    let mut s = Supervisor::new(DummyRig::with_supply_dump(), SafetyConfig::default());
    s.configure().unwrap();
    s.activate().unwrap();
    let commands = park_with_a_leg_that_does_not_move(&mut s);
    assert!(s.inner().dumped);
    let reasons: Vec<_> = s
        .events()
        .iter()
        .map(|e| (e.leg, e.reason.clone()))
        .collect();
    let not_driven = reasons
        .iter()
        .position(|(leg, r)| *leg == Some(2) && matches!(r, FaultReason::LegNotDriven { .. }))
        .expect("leg 2 found not driven");
    assert_eq!(reasons[not_driven + 1].1, FaultReason::SupplyDumped);
    // 60 mm behind a 20 mm/s ramp: found after about 3 s of parking.
    let found = s.events()[not_driven].time;
    assert!((2.99..3.02).contains(&found), "{found}");
    // Settling: every valve centred from the dump on.
    let dumped = (found / 1e-3).round() as usize;
    assert!(
        commands[dumped..]
            .iter()
            .all(|c| c.volts == Vector6::zeros())
    );
}

#[test]
fn without_a_dump_valve_an_undriven_leg_stops_the_rig_at_zero() {
    let mut s = dummy();
    let commands = park_with_a_leg_that_does_not_move(&mut s);
    assert!(!s.inner().dumped);
    assert_eq!(commands.last().unwrap().volts, Vector6::zeros());
    assert!(
        s.events()
            .iter()
            .any(|e| matches!(e.reason, FaultReason::LegNotDriven { .. }))
    );
}

#[test]
fn a_sensor_fault_holds_that_leg_and_brakes_the_others() {
    let mut s = dummy();
    s.read().unwrap();
    s.raise(0.0, Some(3), FaultReason::SensorStuck { samples: 100 });
    s.park().unwrap();
    let sample = s.read().unwrap();
    let (command, done) = s.parking_command(&sample);
    assert!(!done);
    // At rest where it stands, every healthy leg gets the hold command; so
    // does the faulted one, open loop.
    assert_eq!(command.volts, Vector6::zeros());
    // A healthy leg that moves is braked against; the faulted one is not.
    s.inner_mut().sample.leg_rate[0] = 0.01;
    s.inner_mut().sample.leg_rate[2] = 0.01;
    let sample = s.read().unwrap();
    let (command, _) = s.parking_command(&sample);
    assert!(command.volts[0] < -0.5, "{command:?}");
    assert_eq!(command.volts[2], 0.0);
}
