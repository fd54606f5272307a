//! The layout a recording opens with: the 3D scene on the left; on the
//! right the leg lengths and errors, then tabs of commands, pressures,
//! estimates against their true values, the Lyapunov function; the
//! supervisor's log underneath.

use rerun::blueprint::{
    Blueprint, ContainerLike, Horizontal, Spatial3DView, Tabs, TextLogView, TimeSeriesView,
    Vertical,
};

fn series(name: &str, contents: &[&str]) -> ContainerLike {
    TimeSeriesView::new(name)
        .with_contents(contents.iter().copied())
        .into()
}

/// The default layout.
pub fn default_layout() -> Blueprint {
    let scene: ContainerLike = Spatial3DView::new("platform").with_origin("/world").into();
    let tracking = Vertical::new([
        series(
            "leg lengths [m]",
            &["/legs/length/desired", "/legs/length/actual"],
        ),
        series("leg errors [m]", &["/legs/error"]),
    ]);
    let details = Tabs::new([
        series("valve commands [V]", &["/legs/command"]),
        series("leg forces [N]", &["/legs/force"]),
        series("pressures [Pa]", &["/hydraulics/**"]),
        series(
            "mass estimate vs true [kg]",
            &[
                "/controller/payload_mass_estimate_kg",
                "/truth/payload_mass_estimate_kg",
            ],
        ),
        series("θ̂ vs θ (SI)", &["/controller/theta", "/truth/theta"]),
        series(
            "stiffness estimates vs true [N/m]",
            &["/controller/stiffness_estimate", "/truth/stiffness"],
        ),
        series("Lyapunov function V", &["/controller/lyapunov_measurable"]),
    ]);
    let log: ContainerLike = TextLogView::new("supervisor")
        .with_origin("/supervisor")
        .into();
    Blueprint::new(Horizontal::new([
        scene,
        Vertical::new([tracking.into(), details.into(), log])
            .with_row_shares([2.0, 2.0, 1.0])
            .into(),
    ]))
}
