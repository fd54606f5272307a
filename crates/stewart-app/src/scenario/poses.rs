//! A pose file for `kind = "csv"`: a header `time_s,x_mm,y_mm,z_mm,roll_deg,
//! pitch_deg,yaw_deg`, then one evenly spaced row per sample, offsets from
//! the neutral pose (`R = Rz(yaw)·Ry(pitch)·Rx(roll)`), starting at 0 s.

use std::path::Path;

use anyhow::{Result, anyhow, bail};
use stewart_control::pose_table::PoseTable;
use stewart_model::geometry::Geometry;
use stewart_model::workspace::check_reachable;

/// The columns, in order.
pub const HEADER: [&str; 7] = [
    "time_s",
    "x_mm",
    "y_mm",
    "z_mm",
    "roll_deg",
    "pitch_deg",
    "yaw_deg",
];

/// Reads and checks the pose file at `path`; with `geometry`, every row's
/// pose must lie in its workspace.
///
/// # Errors
/// A message with the file, the line and the value: unreadable, a wrong
/// header, a short row, a value that is not a number, a first time other
/// than 0, an uneven step, a pose out of reach.
pub fn load(path: &Path, geometry: Option<&Geometry>) -> Result<PoseTable> {
    let text = crate::files::read_capped(path, crate::files::MAX_POSE_BYTES, "pose file")?;
    let f = path.display();
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or_else(|| anyhow!("{f}: empty"))?;
    let columns: Vec<&str> = header.split(',').map(str::trim).collect();
    if columns != HEADER {
        bail!("{f}:1: header {header:?}, expected {:?}", HEADER.join(","));
    }
    let mut samples = Vec::new();
    for (n, line) in lines {
        let values: Vec<&str> = line.split(',').map(str::trim).collect();
        if values.len() != HEADER.len() {
            bail!(
                "{f}:{}: {} values, expected {}",
                n + 1,
                values.len(),
                HEADER.len()
            );
        }
        let mut row = [0.0; 7];
        for (k, (v, name)) in values.iter().zip(HEADER).enumerate() {
            row[k] = v
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| anyhow!("{f}:{}: {name} = {v:?} is not a number", n + 1))?;
        }
        let offset =
            crate::units::si_from_mm_deg(&[row[1], row[2], row[3], row[4], row[5], row[6]]);
        if let Some(g) = geometry {
            let pose = g.neutral_pose.offset_by(&offset);
            check_reachable(g, &pose).map_err(|e| {
                anyhow!(
                    "{f}:{}: the pose at time_s = {} is out of reach: {e}",
                    n + 1,
                    row[0]
                )
            })?;
        }
        samples.push((row[0], offset.into()));
    }
    if let Some((t0, _)) = samples.first()
        && *t0 != 0.0
    {
        bail!("{f}: the first time_s is {t0}, expected 0");
    }
    PoseTable::new(&samples).map_err(|e| anyhow!("{f}: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Writes `csv` as `name.csv` in a scratch folder and loads it.
    fn load_text(name: &str, csv: &str) -> Result<PoseTable> {
        let dir = std::env::temp_dir().join(format!("stewart-poses-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(format!("{name}.csv"));
        std::fs::write(&path, csv).unwrap();
        load(&path, None)
    }

    #[test]
    fn pose_files_are_checked_naming_file_line_and_value() {
        let header = "time_s,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg\n";
        let good: String = (0..=400)
            .map(|k| {
                format!(
                    "{:.2},0,0,{:.4},0,0,0\n",
                    k as f64 * 0.01,
                    5.0 * (k as f64 * 0.01).sin()
                )
            })
            .collect();
        let table = load_text("fine", &format!("{header}{good}")).unwrap();
        assert!((table.end() - 4.0).abs() < 1e-9);
        let cases = [
            (
                "header",
                format!("time,x,y,z\n{good}"),
                "header.csv:1: header",
            ),
            (
                "text",
                format!("{header}0.00,0,0,0,0,0,0\n0.01,0,abc,0,0,0,0\n"),
                "text.csv:3: y_mm = \"abc\"",
            ),
            (
                "uneven",
                format!("{header}0.00,0,0,0,0,0,0\n0.01,0,0,0,0,0,0\n0.03,0,0,0,0,0,0\n"),
                "breaks the uniform step",
            ),
            (
                "late",
                format!("{header}0.50,0,0,0,0,0,0\n0.51,0,0,0,0,0,0\n"),
                "the first time_s is 0.5",
            ),
            ("empty", String::new(), "empty.csv: empty"),
        ];
        for (name, csv, expected) in cases {
            let e = format!("{:#}", load_text(name, &csv).unwrap_err());
            assert!(e.contains(expected), "{name}: {e}");
        }
    }

    #[test]
    fn a_pose_out_of_reach_names_file_and_line() {
        let csv = "time_s,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg\n\
                   0.00,0,0,0,0,0,0\n0.01,0,0,0,0,0,0\n0.02,0,0,900,0,0,0\n";
        let dir = std::env::temp_dir().join(format!("stewart-reach-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("far.csv");
        std::fs::write(&path, csv).unwrap();
        let g = crate::model::ModelSource::default().load().unwrap();
        let e = format!("{:#}", load(&path, Some(&g)).unwrap_err());
        assert!(
            e.contains("far.csv:4: the pose at time_s = 0.02 is out of reach"),
            "{e}"
        );
    }
}
