//! The servo-hydraulic legs in both plants (issue 5): static hold, the
//! hydraulic natural frequencies, flow-limited leg speed, positive pressures,
//! oil conservation, the integrator's accuracy, and the mapping to (1b).

use nalgebra::{SymmetricEigen, Vector6};
use stewart_model::dynamics::RigidBodyModel;
use stewart_model::geometry::Geometry;
use stewart_model::kinematics::ForwardKinematics;
use stewart_model::pose::Pose;
use stewart_rig::description::RigDescription;
use stewart_sim::actuator::hydraulic::oil::ATMOSPHERIC_PRESSURE;
use stewart_sim::actuator::hydraulic::paper::paper_equivalent;
use stewart_sim::actuator::hydraulic::{HydraulicActuators, HydraulicParameters};
use stewart_sim::analytic::{AnalyticMechanics, AnalyticSettings};
use stewart_sim::mechanics::{LegMotion, Mechanics};
use stewart_sim::plant::{HydraulicPlant, PlantTruth};
use stewart_sim::rapier::{RapierMechanics, RapierSettings};
use stewart_sim::sensors::SensorSettings;

mod common;
use common::{rig, still};

const PERIOD: f64 = 1e-3;

fn plant<M: Mechanics>(
    mechanics: M,
    g: &Geometry,
    parameters: HydraulicParameters,
) -> (HydraulicPlant<M>, Vector6<f64>) {
    let sensors = SensorSettings::for_rig(&RigDescription::reference());
    HydraulicPlant::settled_hydraulic(mechanics, g, parameters, sensors, PERIOD).unwrap()
}

fn analytic(g: &Geometry) -> AnalyticMechanics {
    AnalyticMechanics::new(g, AnalyticSettings::default())
}

/// The pose with every leg at mid-stroke.
fn mid_stroke(g: &Geometry) -> (Pose, Vector6<f64>) {
    let mid = Vector6::from_fn(|i, _| 0.5 * (g.legs[i].length_min + g.legs[i].length_max));
    let pose = ForwardKinematics::default()
        .solve(g, &mid, &g.neutral_pose)
        .unwrap()
        .pose;
    (pose, mid)
}

/// A position loop about `target` [m]: 1 mA per mm, what a rig's
/// commissioning loop would be (crossover near 8 Hz on this valve and bore).
fn position_loop(hold: &Vector6<f64>, truth: &PlantTruth, target: &Vector6<f64>) -> Vector6<f64> {
    hold + (target - truth.legs.length) * 1.0
}

#[test]
fn static_hold_pressures_carry_the_gravity_load_well_inside_the_supply() {
    // Held still by a position loop, each leg's oil force (p_A − p_atm) A_A
    // − (p_B − p_atm) A_B must equal the static leg force G(q) of the
    // rigid-body model. At rest friction is zero (the Stribeck curve passes
    // through zero), so on the analytic plant the only difference is the
    // position loop's residual motion: bound 0.5 N, 0.03% of the 1432 N
    // load. Rapier's joint solver leaves a standing error in the closed
    // loops, measured at 0.34% with its default 4 × 4 iterations: bound 0.5%.
    let g = rig();
    let model = RigidBodyModel::new(g.clone());
    let p = HydraulicParameters::reference();
    let (a_a, a_b) = (p.cylinder.area_a(), p.cylinder.area_b());
    for rapier in [false, true] {
        let tolerance = if rapier { 0.005 * 1432.0 } else { 0.5 };
        let check = |truth: PlantTruth| {
            let h = truth.hydraulics.unwrap();
            let load = model
                .inverse_dynamics(&truth.pose, &still(), &Vector6::zeros())
                .unwrap();
            for i in 0..6 {
                let oil = (h.pressure_a[i] - ATMOSPHERIC_PRESSURE) * a_a
                    - (h.pressure_b[i] - ATMOSPHERIC_PRESSURE) * a_b;
                assert!(
                    (oil - load[i]).abs() < tolerance,
                    "rapier {rapier}, leg {i}: oil {oil} N vs load {} N",
                    load[i]
                );
                // The load needs (G / A_A) ≈ 0.46 MPa of differential
                // pressure, a tenth of the 4.5 MPa supply.
                assert!(load[i] / a_a < 0.15 * (h.supply_pressure - ATMOSPHERIC_PRESSURE));
                assert!(h.pressure_a[i] < h.supply_pressure && h.pressure_b[i] < h.supply_pressure);
            }
        };
        if rapier {
            let (mut plant, hold) =
                plant(RapierMechanics::new(&g, RapierSettings::default()), &g, p);
            let target = plant.truth().legs.length;
            for _ in 0..2000 {
                let u = position_loop(&hold, &plant.truth(), &target);
                plant.step(&u).unwrap();
            }
            check(plant.truth());
        } else {
            let (mut plant, hold) = plant(analytic(&g), &g, p);
            let target = plant.truth().legs.length;
            for _ in 0..2000 {
                let u = position_loop(&hold, &plant.truth(), &target);
                plant.step(&u).unwrap();
            }
            check(plant.truth());
        }
    }
}

/// Angular frequency [rad/s] of the oscillation in `signal` sampled at
/// `PERIOD`, from its zero crossings.
fn frequency(signal: &[f64]) -> f64 {
    let mut crossings = Vec::new();
    for (n, w) in signal.windows(2).enumerate() {
        if w[0].signum() != w[1].signum() {
            crossings.push((n as f64 + w[0].abs() / (w[0].abs() + w[1].abs())) * PERIOD);
        }
    }
    assert!(crossings.len() >= 6, "{} crossings", crossings.len());
    let half = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    std::f64::consts::PI / half
}

fn ring_modes<M: Mechanics>(make: impl Fn(&Pose) -> M, label: &str) {
    // At mid-stroke every leg has the same hydraulic stiffness K_h, so in
    // leg space M q̈ = −K_h δq: the modes are M's eigenvectors and
    // ω_k = √(K_h / m_k). Friction is switched off (it would hold a small
    // oscillation still); each mode is started by a 2 ms current pulse along
    // its shape, which excites that mode alone, and its frequency read from
    // the zero crossings of the modal leg rate.
    let g = rig();
    let (pose, mid) = mid_stroke(&g);
    let mut p = HydraulicParameters::reference();
    p.friction.coulomb = 0.0;
    p.friction.breakaway = 0.0;
    p.friction.viscous = 0.0;
    let c = p.cylinder;
    let (va, vb) = c.volumes(
        0.5 * (g.legs[0].length_max - g.legs[0].length_min),
        g.legs[0].length_max - g.legs[0].length_min,
    );
    let stiffness = p.oil.bulk_modulus * (c.area_a().powi(2) / va + c.area_b().powi(2) / vb);
    let mass = RigidBodyModel::new(g.clone())
        .leg_space_terms(&pose, &still())
        .unwrap()
        .mass;
    let modes = SymmetricEigen::new(mass);
    for k in 0..6 {
        let (mut plant, hold) = plant(make(&pose), &g, p);
        assert!((plant.truth().legs.length - mid).amax() < 1e-9);
        assert!((plant.truth().hydraulics.unwrap().stiffness[0] / stiffness - 1.0).abs() < 1e-9);
        let shape = modes.eigenvectors.column(k).into_owned();
        let mut rate = Vec::new();
        for n in 0..400 {
            let pulse = if n < 2 {
                shape * 2e-3
            } else {
                Vector6::zeros()
            };
            plant.step(&(hold + pulse)).unwrap();
            rate.push(shape.dot(&plant.truth().legs.rate));
        }
        let measured = frequency(&rate[5..]);
        let predicted = (stiffness / modes.eigenvalues[k]).sqrt();
        println!("{label} mode {k}: predicted {predicted:.1} rad/s, measured {measured:.1} rad/s");
        assert!(
            (measured / predicted - 1.0).abs() <= 0.10,
            "{label} mode {k}: {measured} vs {predicted} rad/s"
        );
    }
}

#[test]
fn hydraulic_natural_frequencies_at_mid_stroke_match_the_oil_stiffness() {
    let g = rig();
    ring_modes(
        |pose| AnalyticMechanics::at_pose(&g, pose, AnalyticSettings::default()),
        "analytic",
    );
    ring_modes(
        |pose| RapierMechanics::at_pose(&g, pose, RapierSettings::default()),
        "rapier",
    );
}

#[test]
fn full_valve_opening_moves_a_leg_at_the_valve_flow_limit() {
    // One leg's valve fully open, the others holding: the supply (~35 L/min
    // asked of a 65 L/min pump) stays up, so the valve binds. Continuity
    // then fixes the speed: the metering land P→A passes k √(p_s − p_A),
    // which with the leakage of the closed lands and across the piston
    // fills chamber A at A_A q̇; the return land B→T passes k √(p_B − p_t)
    // out of chamber B, emptied at A_B q̇, less what the chambers' own
    // compression takes (V/β · ṗ, from the pressures' change over the step).
    // What is left is the step's discretisation: bound 0.2%.
    let g = rig();
    let p = HydraulicParameters::reference();
    let (mut plant, hold) = plant(analytic(&g), &g, p);
    let mut current = hold;
    current[0] = p.valve.rated_current;
    let k = p.valve.land_coefficient();
    let g0 = p.valve.land_leakage();
    let pt = ATMOSPHERIC_PRESSURE;
    let mut checked = 0;
    for n in 0..400 {
        let before = plant.truth().hydraulics.unwrap();
        plant.step(&current).unwrap();
        let t = plant.truth();
        let h = t.hydraulics.unwrap();
        if n >= 100 && n % 50 == 0 {
            let speed = t.legs.rate[0];
            let (ps, pa, pb) = (h.supply_pressure, h.pressure_a[0], h.pressure_b[0]);
            let piston = p.cylinder.internal_leakage * (pa - pb);
            let (va, vb) = p.cylinder.volumes(
                t.legs.length[0] - g.legs[0].length_min,
                g.legs[0].length_max - g.legs[0].length_min,
            );
            let beta = p.oil.bulk_modulus;
            let compress_a = va / beta * (pa - before.pressure_a[0]) / PERIOD;
            let compress_b = vb / beta * (pb - before.pressure_b[0]) / PERIOD;
            let supply_side =
                (k * (ps - pa).sqrt() + g0 * (ps - pa) - g0 * (pa - pt) - piston - compress_a)
                    / p.cylinder.area_a();
            let return_side = (k * (pb - pt).sqrt() + g0 * (pb - pt) - g0 * (ps - pb) - piston
                + p.cylinder.external_leakage * (pb - pt)
                + compress_b)
                / p.cylinder.area_b();
            println!(
                "{n}: {speed:.4} m/s, valve P→A {supply_side:.4}, B→T {return_side:.4}, supply {:.3} MPa",
                h.supply_pressure * 1e-6
            );
            assert!((speed / supply_side - 1.0).abs() < 0.002);
            assert!((speed / return_side - 1.0).abs() < 0.002);
            // The single leg's flow is well under the pump's.
            assert!(speed * p.cylinder.area_a() < 0.7 * p.supply.pump_flow);
            checked += 1;
        }
    }
    assert!(checked >= 5);
}

#[test]
fn six_valves_fully_open_move_the_legs_at_the_pump_flow_limit() {
    // All six valves open ask 6 × ~35 L/min of a 65 L/min pump: the
    // accumulator gives out (here made small, 0.2 L, to reach that within
    // the stroke) and the supply pressure sags until the valves pass what
    // the pump delivers. Then Σ A_A q̇ = Q_pump − pilot flow (6 pilot stages
    // from supply to tank) − valve null leakage and piston leakage. The
    // last two are ≤ 0.3 L/min together (0.5% of the pump): bound 1%
    // against the pump less the pilot flow computed at the measured supply
    // pressure.
    let g = rig();
    let mut p = HydraulicParameters::reference();
    p.supply.accumulator_volume = 0.2e-3;
    let (mut plant, _) = plant(analytic(&g), &g, p);
    let current = Vector6::repeat(p.valve.rated_current);
    let mut checked = 0;
    let mut peak_heave_acceleration: f64 = 0.0;
    let mut previous = plant.truth();
    let mut previous_supply = 0.0;
    for n in 0..1500 {
        plant.step(&current).unwrap();
        let t = plant.truth();
        let h = t.hydraulics.unwrap();
        peak_heave_acceleration =
            peak_heave_acceleration.max((t.twist.linear.z - previous.twist.linear.z) / PERIOD);
        previous = t;
        let to_cushion = g.legs[0].length_max - p.cylinder.cushion_length - t.legs.length.max();
        let pilot =
            6.0 * p.valve.pilot_coefficient() * (h.supply_pressure - ATMOSPHERIC_PRESSURE).sqrt();
        // Steady once the supply stops falling (the line's 2 µL/MPa hold
        // nothing back).
        let steady = (h.supply_pressure - previous_supply).abs() < 1e3;
        previous_supply = h.supply_pressure;
        if h.supply_pressure < p.supply.accumulator_precharge
            && steady
            && to_cushion > 0.005
            && n % 20 == 0
        {
            assert_eq!(h.pump_flow, p.supply.pump_flow, "pump at full flow");
            checked += 1;
            if checked % 10 != 1 {
                continue;
            }
            let delivered = t.legs.rate.sum() * p.cylinder.area_a();
            let available = p.supply.pump_flow - pilot;
            println!(
                "{n}: Σ A q̇ {:.2} L/min, pump − pilot {:.2} L/min, supply {:.3} MPa",
                delivered * 60e3,
                available * 60e3,
                h.supply_pressure * 1e-6
            );
            assert!((delivered / available - 1.0).abs() < 0.01);
        }
    }
    assert!(checked >= 10, "{checked} samples in the pump-limited phase");
    // Table 1 asks ±1 g; with the flow to hand the rig gets well past it.
    println!("peak heave acceleration {peak_heave_acceleration:.1} m/s²");
    assert!(peak_heave_acceleration > 9.81);
}

/// Oil [m³ at atmospheric pressure] the plant holds by its pressures and
/// volumes, plus what went to tank, less what the pump delivered: constant.
fn oil_account<M: Mechanics>(
    plant: &HydraulicPlant<M>,
    g: &Geometry,
    p: &HydraulicParameters,
) -> (f64, f64) {
    let t = plant.truth();
    let h = t.hydraulics.unwrap();
    let mut held = p.supply.oil_at(&p.oil, h.supply_pressure).0;
    for i in 0..6 {
        let stroke = g.legs[i].length_max - g.legs[i].length_min;
        let (va, vb) = p
            .cylinder
            .volumes(t.legs.length[i] - g.legs[i].length_min, stroke);
        held += p.oil.oil_at(h.pressure_a[i], va) + p.oil.oil_at(h.pressure_b[i], vb);
    }
    let books = plant.actuators().inventory();
    (held + books.tank - books.pumped, held)
}

#[test]
fn violent_valve_reversals_keep_pressures_positive_and_conserve_oil() {
    // Full current reversed every 20 ms on all legs, out of phase, for 3 s:
    // the decelerating legs stretch their inflow chambers towards cavitation
    // and the supply is drawn down. Pressures must stay positive, and the oil
    // held (by each volume's pressure through the equation of state) plus
    // what went to tank less what the pump gave must stay what it was.
    // Every flow leaves one volume as it enters another, so only rounding
    // remains: bound 1e-6 of the oil in the circuit, as the issue asks
    // (measured 4e-16).
    let g = rig();
    let p = HydraulicParameters::reference();
    let (mut plant, hold) = plant(analytic(&g), &g, p);
    let (start, held) = oil_account(&plant, &g, &p);
    let mut lowest = f64::INFINITY;
    for n in 0..3000 {
        let current = Vector6::from_fn(|i, _| {
            let phase = (n / 20 + i) % 2;
            let sign = if phase == 0 { 1.0 } else { -1.0 };
            // Keep away from the end stops: centre on the hold, reverse fast.
            hold[i] + sign * p.valve.rated_current
        });
        plant.step(&current).unwrap();
        let h = plant.truth().hydraulics.unwrap();
        for x in h.pressure_a.iter().chain(h.pressure_b.iter()) {
            assert!(x.is_finite() && *x > 0.0, "step {n}: pressure {x}");
            lowest = lowest.min(*x);
        }
    }
    let (end, _) = oil_account(&plant, &g, &p);
    println!(
        "lowest pressure {lowest:.0} Pa abs; oil error {:.3e} of {:.3} L",
        (end - start) / held,
        held * 1e3
    );
    assert!(((end - start) / held).abs() < 1e-6);
    // The test reaches the cavitation branch of the equation of state.
    assert!(lowest < p.oil.cavitation_pressure, "lowest {lowest} Pa");
}

/// The six legs' hydraulics alone, pistons blocked at `lengths`.
fn blocked(
    p: HydraulicParameters,
    g: &Geometry,
    lengths: &Vector6<f64>,
) -> (HydraulicActuators, Vector6<f64>, LegMotion) {
    let forces = Vector6::repeat(1432.0);
    let (actuators, hold) =
        HydraulicActuators::holding(p, g.lengths_min(), g.lengths_max(), lengths, &forces).unwrap();
    let legs = LegMotion {
        length: *lengths,
        rate: Vector6::zeros(),
    };
    (actuators, hold, legs)
}

#[test]
fn integration_converges_at_first_order_and_is_stable_in_the_smallest_chamber() {
    // Method: linearly implicit Euler on the 13 volumes, 4 substeps per
    // 1 ms step (h = 0.25 ms); spools exact. Pistons blocked, valves stepped
    // to ±30%, the chambers fill from supply and drain to tank. Against a
    // reference at 256 substeps the error is first order: halving h halves
    // it (ratio 2 ± 0.3). Leg 1 sits at full retraction, its chamber A down
    // to the 50 cm³ dead volume, where the chamber's pole C/(∂Q/∂p) is
    // fastest (≈ 0.1 ms, h/τ ≈ 2.5).
    let g = rig();
    let mut lengths = mid_stroke(&g).1;
    lengths[1] = g.legs[1].length_min;
    let run = |substeps: usize| {
        let mut p = HydraulicParameters::reference();
        p.substeps = substeps;
        let (mut a, hold, legs) = blocked(p, &g, &lengths);
        let mut current = hold;
        current[0] += 0.3 * p.valve.rated_current;
        current[1] += 0.3 * p.valve.rated_current;
        current[2] -= 0.3 * p.valve.rated_current;
        let mut trace = Vec::new();
        for _ in 0..60 {
            a.advance(&current, &legs, &legs, PERIOD).unwrap();
            let h = a.truth(&legs);
            trace.push((h.pressure_a, h.pressure_b, h.supply_pressure));
        }
        trace
    };
    let reference = run(256);
    let error = |trace: &[(Vector6<f64>, Vector6<f64>, f64)]| {
        trace
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a.0 - b.0).amax().max((a.1 - b.1).amax()))
            .fold(0.0, f64::max)
    };
    let excursion = reference
        .iter()
        .map(|r| (r.0 - reference[0].0).amax())
        .fold(0.0, f64::max);
    let (e4, e8) = (error(&run(4)), error(&run(8)));
    let settled = |trace: &[(Vector6<f64>, Vector6<f64>, f64)]| {
        let (a, b) = (&trace[trace.len() - 1], &reference[reference.len() - 1]);
        (a.0 - b.0).amax().max((a.1 - b.1).amax())
    };
    let final4 = settled(&run(4));
    println!(
        "peak error at h = 0.25 ms {e4:.0} Pa, at 0.125 ms {e8:.0} Pa, excursion {excursion:.0} Pa, after 60 ms {final4:.1} Pa"
    );
    // The steepest transient (fastest pole τ ≈ 1 ms at 30% opening) is
    // resolved to h/(2τ) ≈ 12%, seen as 4.4% at its peak; once the
    // transient has passed the error is gone.
    assert!(e4 < 0.05 * excursion);
    assert!(final4 < 1e-3 * excursion);
    // The dead-volume chamber follows its reference as closely as the rest
    // and never rises past the supply that fills it (an explicit step of
    // h/τ ≈ 2.5 would overshoot and ring).
    let default = run(4);
    for (a, r) in default.iter().zip(&reference) {
        assert!((a.0[1] - r.0[1]).abs() < 0.05 * excursion);
        assert!(a.0[1] <= a.2 + 1e3, "chamber above supply");
    }
}

#[test]
fn the_paper_model_equivalent_predicts_the_blocked_force_and_the_stiffness() {
    // Mapping to (1b): at a blocked piston, (1b) in steady state says
    // K z1 = τ, so a small current step δi changes the leg force by
    // (force per ampere) × δi once the chambers settle (time constant
    // Bm/K). The step must keep the spool on the side it holds on (the hold
    // opening is −5.6e-4 of full: the lands' leakage feeds through it):
    // 2e-4 of full opening, which moves the chamber pressures by ~0.1 MPa
    // against ~2 MPa across the lands, so the square-root law bends by ~3%:
    // bound 10%. K must be the hydraulic stiffness β (A_A²/V_A + A_B²/V_B).
    let g = rig();
    let p = HydraulicParameters::reference();
    let lengths = mid_stroke(&g).1;
    let (mut a, hold, legs) = blocked(p, &g, &lengths);
    let equivalent = paper_equivalent(&a, 0, lengths[0]);
    let (va, vb) = a.volumes(0, lengths[0]);
    let c = p.cylinder;
    let k = p.oil.bulk_modulus * (c.area_a().powi(2) / va + c.area_b().powi(2) / vb);
    assert!((equivalent.stiffness / k - 1.0).abs() < 1e-9);
    let settle = equivalent.damping / equivalent.stiffness;
    println!(
        "K {:.3e} N/m, Bm {:.3e} N·s/m, Jm {:.3e} kg, τ per mA {:.1} N, settling {settle:.3} s",
        equivalent.stiffness,
        equivalent.damping,
        equivalent.inertia,
        equivalent.force_per_ampere * 1e-3
    );
    let before = a.oil_force(0);
    let step = 2e-4 * p.valve.rated_current;
    assert!(hold[0] + step < 0.0, "the step stays on the hold side");
    let mut current = hold;
    current[0] += step;
    let steps = (10.0 * settle / PERIOD).ceil() as usize;
    for _ in 0..steps.max(100) {
        a.advance(&current, &legs, &legs, PERIOD).unwrap();
    }
    let measured = a.oil_force(0) - before;
    let predicted = equivalent.force_per_ampere * step;
    println!("blocked force change {measured:.1} N, predicted {predicted:.1} N");
    assert!((measured / predicted - 1.0).abs() < 0.10);
    // Stiffer towards either end of stroke than at mid-stroke.
    let near_end = paper_equivalent(&a, 0, g.legs[0].length_min + 0.02).stiffness;
    assert!(near_end > equivalent.stiffness);
}

#[test]
fn rapier_and_analytic_plants_agree_with_the_hydraulic_legs() {
    // Both plants under the same position loop, tracking 5 mm leg sines at
    // 0.5…1.5 Hz for 3 s. They differ in their mechanics only (Rapier's legs
    // carry the U-joint spin the analytic model neglects, and its joints a
    // 0.3% standing error). Measured: 1 µm and 3 kPa apart at worst; bounds
    // 10 µm (a fifth of an A/D count) and 0.5% of the supply pressure.
    let g = rig();
    let p = HydraulicParameters::reference();
    let (mut fast, hold) = plant(analytic(&g), &g, p);
    let (mut full, _) = plant(RapierMechanics::new(&g, RapierSettings::default()), &g, p);
    let q0 = fast.truth().legs.length;
    let (mut worst_length, mut worst_pressure): (f64, f64) = (0.0, 0.0);
    for n in 0..3000 {
        let t = n as f64 * PERIOD;
        let target = q0
            + Vector6::from_fn(|i, _| {
                5e-3 * (2.0 * std::f64::consts::PI * (0.5 + 0.2 * i as f64) * t).sin()
            });
        let u = position_loop(&hold, &fast.truth(), &target);
        fast.step(&u).unwrap();
        let u = position_loop(&hold, &full.truth(), &target);
        full.step(&u).unwrap();
        let (a, b) = (fast.truth(), full.truth());
        let (ha, hb) = (a.hydraulics.unwrap(), b.hydraulics.unwrap());
        worst_length = worst_length.max((a.legs.length - b.legs.length).amax());
        worst_pressure = worst_pressure
            .max((ha.pressure_a - hb.pressure_a).amax())
            .max((ha.pressure_b - hb.pressure_b).amax());
    }
    println!("worst leg length difference {worst_length:.2e} m, pressure {worst_pressure:.0} Pa");
    assert!(worst_length < 1e-5);
    assert!(worst_pressure < 0.005 * p.supply.pressure);
}

#[test]
fn cold_oil_leaks_less() {
    // Leakage is laminar, inversely proportional to viscosity: at the same
    // pressures, 10 °C oil (261 cSt) leaks 46/261 of what 40 °C oil does.
    let g = rig();
    let lengths = mid_stroke(&g).1;
    let (mut a, _, legs) = blocked(HydraulicParameters::reference(), &g, &lengths);
    let warm = a.truth(&legs).leakage;
    a.set_temperature(10.0);
    let cold = a.truth(&legs).leakage;
    let p = HydraulicParameters::reference();
    let ratio = p.oil.kinematic_viscosity(40.0) / p.oil.kinematic_viscosity(10.0);
    for i in 0..6 {
        assert!((cold[i] / warm[i] / ratio - 1.0).abs() < 1e-12);
    }
    assert!((0.15..0.2).contains(&ratio), "{ratio}");
}
