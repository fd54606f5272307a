//! The workloads behind the bench's performance figures, shared by the
//! criterion benchmarks (`benches/`) and `stewart bench`, so that both time
//! the same thing.

use anyhow::Result;
use nalgebra::Vector6;
use stewart_control::adaptive::{AdaptiveBackstepping, AdaptiveGains, Estimates};
use stewart_control::pid::{LegPid, PidGains};
use stewart_control::trajectory::Trajectory;
use stewart_model::dynamics::{InertialParameters, RigidBodyModel};
use stewart_model::geometry::Geometry;
use stewart_model::kinematics::leg_lengths;
use stewart_rig::description::RigDescription;
use stewart_rig::prelude::*;
use stewart_sim::actuator::hydraulic::HydraulicParameters;
use stewart_sim::analytic::AnalyticSettings;
use stewart_sim::rapier::RapierSettings;
use stewart_sim::rig::{ActuatorChoice, MechanicsChoice, SimRigBuilder, SimulatedRig};

/// Amplifier gain of the paper-model benchmarks [N/V].
const NEWTONS_PER_VOLT: f64 = 1000.0;

/// One controller update's input: Table 2's circle at 12.3 s, the legs
/// 20 µm off the reference, a deflection of 36 µm.
#[derive(Debug, Clone)]
pub struct ControllerCase {
    /// The reference with its four derivatives.
    pub reference: Reference,
    /// The sensor sample.
    pub sample: SensorSample,
    /// The trajectory it comes from.
    pub trajectory: Trajectory,
}

/// The controller benchmarks' input on rig `g`.
pub fn controller_case(g: &Geometry) -> ControllerCase {
    let trajectory = Trajectory::table2();
    let t = 12.3;
    let reference = trajectory.reference(g, t);
    let sample = SensorSample {
        time: t,
        leg_length: leg_lengths(g, &trajectory.pose(g, t)) + Vector6::repeat(2e-5),
        leg_rate: reference.leg[1],
        dropped: [false; 6],
        deflection: Some(Vector6::repeat(3.6e-5)),
        deflection_rate: Some(Vector6::zeros()),
        chamber_pressure: None,
        supply_pressure: None,
    };
    ControllerCase {
        reference,
        sample,
        trajectory,
    }
}

/// The adaptive controller the benchmarks time, its stiffness estimates at
/// 70% of the reference rig's rated 40 MN/m.
pub fn adaptive_controller(g: &Geometry) -> AdaptiveBackstepping {
    let theta = InertialParameters::from_geometry(g).theta;
    let r = RigDescription::reference().rating;
    let initial = Estimates::uniform(
        theta,
        0.7 * r.leg_stiffness,
        r.actuator_inertia,
        r.actuator_damping,
    );
    AdaptiveBackstepping::new(
        g.clone(),
        AdaptiveGains::default(),
        initial,
        &theta,
        NEWTONS_PER_VOLT,
    )
}

/// The PID controller the benchmarks time.
pub fn pid_controller(g: &Geometry) -> LegPid {
    LegPid::new(
        RigidBodyModel::new(g.clone()),
        PidGains::default(),
        NEWTONS_PER_VOLT,
    )
}

/// One plant benchmark: one 1 ms control period of a simulated rig.
#[derive(Debug, Clone)]
pub struct PlantCase {
    /// Benchmark name, as criterion and `stewart bench` print it.
    pub name: &'static str,
    /// What it runs.
    pub description: &'static str,
    /// The rig.
    pub builder: SimRigBuilder,
    /// The real-time factor it should reach, where there is a target.
    pub target_factor: Option<f64>,
}

/// Every plant benchmark on rig `g`: the defaults of both mechanics with
/// both actuators, and the cheaper settings beside them.
pub fn plant_cases(g: &Geometry) -> Vec<PlantCase> {
    let paper = SimRigBuilder::new(g);
    let hydraulic = paper.clone().actuators(ActuatorChoice::Hydraulic(Box::new(
        HydraulicParameters::reference(),
    )));
    let rapier = MechanicsChoice::Rapier(RapierSettings::default());
    let rapier_1 = MechanicsChoice::Rapier(RapierSettings {
        solver_iterations: 1,
        ..Default::default()
    });
    let analytic = MechanicsChoice::Analytic(AnalyticSettings::default());
    let analytic_1 = MechanicsChoice::Analytic(AnalyticSettings { substeps: 1 });
    let case = |name, description, builder: &SimRigBuilder, m, target| PlantCase {
        name,
        description,
        builder: builder.clone().mechanics(m),
        target_factor: target,
    };
    vec![
        case(
            "plant_period/rapier",
            "plant: Rapier, one 1 ms period",
            &paper,
            rapier,
            Some(50.0),
        ),
        case(
            "plant_period/rapier_1_iteration",
            "plant: Rapier, 1 iteration",
            &paper,
            rapier_1,
            None,
        ),
        case(
            "plant_period/analytic",
            "plant: analytic, one 1 ms period",
            &paper,
            analytic,
            Some(2000.0),
        ),
        case(
            "plant_period/analytic_1_substep",
            "plant: analytic, 1 substep",
            &paper,
            analytic_1,
            None,
        ),
        case(
            "hydraulic_period/rapier",
            "plant: Rapier + hydraulic legs, 1 ms",
            &hydraulic,
            rapier,
            Some(20.0),
        ),
        case(
            "hydraulic_period/analytic",
            "plant: analytic + hydraulic legs, 1 ms",
            &hydraulic,
            analytic,
            Some(500.0),
        ),
        case(
            "hydraulic_period/analytic_1_substep",
            "plant: analytic + hydraulic, 1 substep",
            &hydraulic,
            analytic_1,
            None,
        ),
    ]
}

/// A simulated rig being driven period by period for a benchmark: the
/// command holds the settled start and swings gently about it (1 Hz; ±50 N
/// on the paper actuators, ±1% of rated current on the valves), so the rig
/// moves by a few millimetres and meets no end stop.
pub struct PlantPeriod {
    rig: SimulatedRig,
    hold: Vector6<f64>,
    swing: f64,
    period: u64,
}

impl PlantPeriod {
    /// Builds and activates the rig of `case`.
    ///
    /// # Errors
    /// When the rig cannot be built or activated.
    pub fn start(case: &PlantCase) -> Result<Self> {
        let mut rig = case.builder.clone().build_unsupervised()?;
        let hold = rig.hold_command().volts;
        let swing = match &rig {
            SimulatedRig::RapierPaper(_) | SimulatedRig::AnalyticPaper(_) => {
                50.0 / NEWTONS_PER_VOLT
            }
            SimulatedRig::RapierHydraulic(_) | SimulatedRig::AnalyticHydraulic(_) => {
                let valve = HydraulicParameters::reference().valve;
                let amperes_per_volt = RigDescription::reference().valve[0].si_per_volt;
                0.01 * valve.rated_current / amperes_per_volt
            }
        };
        rig.configure()?;
        rig.activate()?;
        Ok(Self {
            rig,
            hold,
            swing,
            period: 0,
        })
    }

    /// One period: write the command, advance, read the sensors.
    ///
    /// # Panics
    /// When the rig fails: a benchmark has no one to report to.
    pub fn run_one(&mut self) -> SensorSample {
        self.period += 1;
        let phase = self.period as f64 * 2e-3 * std::f64::consts::PI;
        let command = ValveCommand {
            volts: self.hold + Vector6::repeat(self.swing * phase.sin()),
        };
        self.rig.write(&command).expect("the rig takes commands");
        self.rig.wait().expect("the plant steps");
        self.rig.read().expect("the sensors read")
    }
}
