//! Redoes the fit of the reference rig's geometry to Table 1 of the seed paper
//! and, with `--write PATH`, writes the URDF.
//!
//! ```text
//! cargo run --release -p stewart-model --example fit_reference_rig -- \
//!     [--write models/reference-rig.urdf] [--starts 24] [--open-joints]
//! ```
//!
//! Free figures: base and platform joint circle radii, the half spacings of the
//! joint pairs, the shortest leg length, the stroke and the two base-joint ranges.
//! Objective: the worst relative deviation of the twelve single-axis extents
//! from Table 1 (plus a tenth of their RMS, to break ties), by Nelder–Mead from
//! seeded random starts, under plausibility constraints: anchors inside the
//! 1350 × 1200 mm footprint, closed length at least stroke + 0.20 m, joint ranges
//! 10°…45°, and a well-conditioned Jacobian at the neutral pose.

use std::f64::consts::PI;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use stewart_model::kinematics::{condition_number, leg_jacobian};
use stewart_model::layout::{LayoutMasses, SymmetricLayout};
use stewart_model::reference::{TABLE1_EXCURSIONS, relative_deviation};
use stewart_model::workspace::{Axis, table1_excursions};

/// The reference rig's masses (models/README.md): 150 kg base, 300 kg moving
/// platform, six legs of 18 kg barrel + 7 kg rod: 600 kg; 500 kg payload.
pub const MASSES: LayoutMasses = LayoutMasses {
    base: 150.0,
    platform: 300.0,
    platform_size: [1.35, 1.2, 0.12],
    payload: 500.0,
    payload_size: [1.0, 1.0, 0.6],
    cylinder: 18.0,
    cylinder_radius: 0.045,
    rod: 7.0,
    rod_radius: 0.0175,
};

/// Height of the settled rig, base plate bottom to platform top (Table 1) [m].
const SETTLED_HEIGHT: f64 = 0.76;

fn layout(p: &[f64; 8], pair_azimuth: f64) -> SymmetricLayout {
    SymmetricLayout {
        base_radius: p[0],
        platform_radius: p[1],
        base_half_spacing: p[2],
        platform_half_spacing: p[3],
        pair_azimuth,
        length_min: p[4],
        stroke: p[5],
        base_joint_range_axis1: p[6],
        base_joint_range_axis2: p[7],
        masses: MASSES,
    }
}

/// The twelve extents against Table 1: `(axis, model, table, relative deviation)`.
fn deviations(l: &SymmetricLayout) -> Option<Vec<(Axis, f64, f64, f64)>> {
    let g = l.geometry()?;
    let ex = table1_excursions(&g).ok()?;
    let mut out = Vec::new();
    for ((axis, lo, hi), e) in TABLE1_EXCURSIONS.iter().zip(ex.iter()) {
        out.push((*axis, e.min, *lo, relative_deviation(*axis, e.min, *lo)));
        out.push((*axis, e.max, *hi, relative_deviation(*axis, e.max, *hi)));
    }
    Some(out)
}

fn penalty(p: &[f64; 8], l: &SymmetricLayout) -> f64 {
    let mut pen = 0.0;
    let mut over = |v: f64| pen += v.max(0.0) * 10.0;
    over(0.05 - p[0]);
    over(0.05 - p[1]);
    over(3f64.to_radians() - p[2]);
    over(3f64.to_radians() - p[3]);
    over(p[2] - 57f64.to_radians());
    over(p[3] - 57f64.to_radians());
    over(p[5] + 0.20 - p[4]);
    over(0.1 - p[5]);
    for r in [p[6], p[7]] {
        over(10f64.to_radians() - r);
        over(r - 45f64.to_radians());
    }
    // Table 1's 760 mm height read as the settled rig: base plate (0.1 m)
    // under the base joint plane, platform plate (0.12 m) above its own.
    if let Some((z_low, _)) = l.heave_range() {
        over(z_low + 0.10 + MASSES.platform_size[2] - SETTLED_HEIGHT);
    }
    let (base, platform) = l.anchors();
    for a in base.iter().chain(platform.iter()) {
        over(a.x.abs() - 0.675);
        over(a.y.abs() - 0.600);
    }
    pen
}

fn objective(p: &[f64; 8], pair_azimuth: f64, open_joints: bool) -> f64 {
    let p = &if open_joints { open(p) } else { *p };
    let l = layout(p, pair_azimuth);
    let pen = penalty(p, &l);
    if pen > 0.0 {
        return 10.0 + pen;
    }
    let Some(g) = l.geometry() else { return 100.0 };
    let cond = condition_number(&leg_jacobian(&g, &g.neutral_pose), l.platform_radius);
    let Some(dev) = deviations(&l) else {
        return 100.0;
    };
    let worst = dev.iter().map(|d| d.3.abs()).fold(0.0, f64::max);
    let rms = (dev.iter().map(|d| d.3 * d.3).sum::<f64>() / dev.len() as f64).sqrt();
    worst + 0.1 * rms + 0.01 * (cond - 8.0).max(0.0)
}

/// The parameters with both U-joint ranges at 45°, wide enough never to bind:
/// the fit limited by stroke alone (`--open-joints`).
fn open(p: &[f64; 8]) -> [f64; 8] {
    let mut p = *p;
    p[6] = 45f64.to_radians();
    p[7] = 45f64.to_radians();
    p
}

/// Nelder–Mead on the box-scaled parameters.
fn nelder_mead(
    f: impl Fn(&[f64; 8]) -> f64,
    start: [f64; 8],
    step: [f64; 8],
    iterations: usize,
) -> ([f64; 8], f64) {
    let n = 8;
    let mut simplex: Vec<([f64; 8], f64)> = (0..=n)
        .map(|i| {
            let mut x = start;
            if i > 0 {
                x[i - 1] += step[i - 1];
            }
            (x, f(&x))
        })
        .collect();
    let combine = |a: &[f64; 8], b: &[f64; 8], t: f64| -> [f64; 8] {
        std::array::from_fn(|k| a[k] + t * (b[k] - a[k]))
    };
    for _ in 0..iterations {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let centroid: [f64; 8] =
            std::array::from_fn(|k| simplex[..n].iter().map(|s| s.0[k]).sum::<f64>() / n as f64);
        let worst = simplex[n];
        let reflected = combine(&centroid, &worst.0, -1.0);
        let fr = f(&reflected);
        if fr < simplex[0].1 {
            let expanded = combine(&centroid, &worst.0, -2.0);
            let fe = f(&expanded);
            simplex[n] = if fe < fr {
                (expanded, fe)
            } else {
                (reflected, fr)
            };
        } else if fr < simplex[n - 1].1 {
            simplex[n] = (reflected, fr);
        } else {
            let contracted = combine(&centroid, &worst.0, 0.5);
            let fc = f(&contracted);
            if fc < worst.1 {
                simplex[n] = (contracted, fc);
            } else {
                let best = simplex[0].0;
                for s in simplex.iter_mut().skip(1) {
                    s.0 = combine(&best, &s.0, 0.5);
                    s.1 = f(&s.0);
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    simplex[0]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let write = args
        .iter()
        .position(|a| a == "--write")
        .and_then(|i| args.get(i + 1))
        .cloned();
    let open_joints = args.iter().any(|a| a == "--open-joints");
    let starts: usize = args
        .iter()
        .position(|a| a == "--starts")
        .and_then(|i| args.get(i + 1))
        .map_or(24, |s| s.parse().expect("--starts N"));
    let mut rng = ChaCha8Rng::seed_from_u64(20261213);
    let deg = PI / 180.0;
    let lo = [
        0.35,
        0.30,
        3.0 * deg,
        3.0 * deg,
        0.55,
        0.20,
        12.0 * deg,
        12.0 * deg,
    ];
    let hi = [
        0.60,
        0.60,
        30.0 * deg,
        30.0 * deg,
        0.90,
        0.40,
        40.0 * deg,
        40.0 * deg,
    ];
    let mut best: Option<([f64; 8], f64, f64)> = None;
    for s in 0..starts {
        let azimuth = if s % 2 == 0 { 90.0 * deg } else { 0.0 };
        let start: [f64; 8] = std::array::from_fn(|k| rng.random_range(lo[k]..hi[k]));
        let step: [f64; 8] = std::array::from_fn(|k| 0.1 * (hi[k] - lo[k]));
        let mut x = start;
        let mut fx = f64::INFINITY;
        for _ in 0..4 {
            let (nx, nf) = nelder_mead(|p| objective(p, azimuth, open_joints), x, step, 600);
            x = nx;
            fx = nf;
        }
        eprintln!(
            "start {s:2} azimuth {:3.0}°: objective {fx:.5}",
            azimuth / deg
        );
        if best.is_none_or(|b| fx < b.1) {
            best = Some((x, fx, azimuth));
        }
    }
    let (p, f, azimuth) = best.expect("at least one start");
    let p = if open_joints { open(&p) } else { p };
    let l = layout(&p, azimuth);
    println!("objective {f:.5}");
    println!("base_radius            {:.4} m", p[0]);
    println!("platform_radius        {:.4} m", p[1]);
    println!("base_half_spacing      {:.3}°", p[2] / deg);
    println!("platform_half_spacing  {:.3}°", p[3] / deg);
    println!("pair_azimuth           {:.1}°", azimuth / deg);
    println!("length_min             {:.4} m", p[4]);
    println!("stroke                 {:.4} m", p[5]);
    println!("base_joint_range_axis1 ±{:.3}°", p[6] / deg);
    println!("base_joint_range_axis2 ±{:.3}°", p[7] / deg);
    let g = l.geometry().expect("fitted layout is valid");
    println!("neutral height         {:.4} m", g.neutral_pose.position.z);
    println!(
        "settled height         {:.4} m (base plate bottom to platform top)",
        l.heave_range().expect("valid").0 + 0.10 + MASSES.platform_size[2]
    );
    println!(
        "condition at neutral   {:.3}",
        condition_number(&leg_jacobian(&g, &g.neutral_pose), l.platform_radius)
    );
    for (axis, got, want, rel) in deviations(&l).expect("valid") {
        let unit = if axis.is_rotation() { 180.0 / PI } else { 1e3 };
        println!(
            "{:6} {:10.3} vs {:10.3}  {:+.2}%",
            axis.name(),
            got * unit,
            want * unit,
            rel * 100.0
        );
    }
    if let Some(path) = write {
        let header = format!(
            "The reference rig of the seed paper (Table 1), written by the example\nfit_reference_rig of crates/stewart-model (command in models/README.md).\nDo not edit by hand: change the fit and rerun it. Figures and reasoning: models/README.md.\nLayout: {l:#?}"
        );
        std::fs::write(
            &path,
            stewart_model::urdf::to_urdf(&g, "stewart_reference_rig", &header),
        )
        .expect("write URDF");
        println!("wrote {path}");
    }
}
