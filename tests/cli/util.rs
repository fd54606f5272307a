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

/// A 3 s heave sine on the analytic plant with PID (`tests/fixtures/`).
pub const SHORT_SINE: &str = include_str!("../fixtures/short-sine.toml");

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

/// Asserts the exit code, showing what the command printed when it differs.
pub fn assert_exit(o: &Output, code: i32) {
    assert_eq!(
        o.status.code(),
        Some(code),
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        stderr(o)
    );
}
