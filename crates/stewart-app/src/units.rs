//! Conversions at the command line's edge: mm and degrees outside, SI inside.

use anyhow::{Result, bail};
use nalgebra::Vector6;
use stewart_model::pose::Pose;

/// Parses exactly `N` comma-separated finite numbers given for `option`.
pub fn parse_list<const N: usize>(option: &str, text: &str) -> Result<[f64; N]> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != N {
        bail!(
            "{option}: expected {N} comma-separated numbers, got {} in `{text}`",
            parts.len()
        );
    }
    let mut out = [0.0; N];
    for (i, p) in parts.iter().enumerate() {
        match p.parse::<f64>() {
            Ok(v) if v.is_finite() => out[i] = v,
            _ => bail!("{option}: value {} `{p}` is not a finite number", i + 1),
        }
    }
    Ok(out)
}

/// Six values given as three in [mm]-based units and three in [deg]-based
/// units, in SI: the first three × 1e-3, the last three in radians (poses,
/// twists and their rates alike).
pub fn si_from_mm_deg(c: &[f64; 6]) -> Vector6<f64> {
    Vector6::new(
        c[0] * 1e-3,
        c[1] * 1e-3,
        c[2] * 1e-3,
        c[3].to_radians(),
        c[4].to_radians(),
        c[5].to_radians(),
    )
}

/// A pose offset `x,y,z,roll,pitch,yaw` in [mm] and [deg] relative to `neutral`
/// (x surge, y sway, z heave; `R = Rz(yaw)·Ry(pitch)·Rx(roll)`).
pub fn pose_from_mm_deg(neutral: &Pose, c: &[f64; 6]) -> Pose {
    neutral.offset_by(&si_from_mm_deg(c))
}

/// The offset of `pose` from `neutral` as `[x, y, z]` [mm] and `[roll, pitch, yaw]` [deg].
pub fn pose_to_mm_deg(neutral: &Pose, pose: &Pose) -> [f64; 6] {
    let p = (pose.position - neutral.position) * 1e3;
    let (roll, pitch, yaw) = (pose.orientation * neutral.orientation.inverse()).euler_angles();
    [
        p.x,
        p.y,
        p.z,
        roll.to_degrees(),
        pitch.to_degrees(),
        yaw.to_degrees(),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pose_round_trips_through_mm_deg() {
        let neutral =
            Pose::from_position_euler(nalgebra::Vector3::new(0.0, 0.0, 0.6), 0.0, 0.0, 0.0);
        let c = [10.0, -20.0, 30.0, 1.0, -2.0, 3.0];
        let back = pose_to_mm_deg(&neutral, &pose_from_mm_deg(&neutral, &c));
        for (a, b) in c.iter().zip(back.iter()) {
            assert!((a - b).abs() < 1e-9, "{c:?} vs {back:?}");
        }
    }

    #[test]
    fn list_errors_name_the_option_and_value() {
        let e = parse_list::<3>("--pose", "1,2").unwrap_err().to_string();
        assert!(e.contains("--pose") && e.contains("got 2"), "{e}");
        let e = parse_list::<2>("--legs", "1,abc").unwrap_err().to_string();
        assert!(e.contains("`abc`"), "{e}");
    }
}
