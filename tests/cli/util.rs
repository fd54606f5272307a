//! What the end-to-end tests share: running the binary, scratch folders,
//! files, a short scenario.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `stewart` with `args`.
pub fn stewart(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_stewart"))
        .args(args)
        .output()
        .expect("stewart runs")
}

/// What the run wrote to stderr.
pub fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// A fresh directory under the target dir for one test's files.
pub fn temp_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A 3 s heave sine on the analytic plant with PID.
pub const SHORT_SINE: &str = r#"
[scenario]
name = "short"
duration_s = 3.0
[plant]
mechanics = "analytic"
[trajectory]
kind = "axis-sine"
axis = "heave"
amplitude_mm = 20.0
frequency_hz = 0.5
blend_s = 1.0
[controller]
kind = "pid"
[criteria]
rms_leg_error_mm = 1.0
"#;

/// The JSON a successful command printed.
pub fn json(output: &Output) -> serde_json::Value {
    assert!(
        output.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("valid JSON on stdout")
}

/// Path of the reference rig's URDF.
pub fn reference_rig() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("models/reference-rig.urdf")
}

/// Writes scenario `text` as `dir/name.toml`.
pub fn write_scenario(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}
