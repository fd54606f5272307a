//! Input files read with a size cap, so that a wrong path (`/dev/zero`, a
//! log) gets a message instead of filling the memory.

use std::io::Read;
use std::path::Path;

use anyhow::{Result, anyhow};

/// Largest scenario file [bytes]: 1 MiB, a hundred times the largest shipped.
pub const MAX_SCENARIO_BYTES: u64 = 1 << 20;
/// Largest model (URDF) file [bytes]: as [`stewart_model::urdf::MAX_URDF_BYTES`].
pub const MAX_MODEL_BYTES: u64 = stewart_model::urdf::MAX_URDF_BYTES;
/// Largest pose file [bytes]: 64 MiB, an hour at 1 kHz of 7 columns with
/// room to spare (an hour is the longest scenario).
pub const MAX_POSE_BYTES: u64 = 64 << 20;
/// Largest `sweep.csv` to merge [bytes]: 64 MiB, ten thousand runs (the
/// largest sweep) of a few hundred columns.
pub const MAX_MERGE_BYTES: u64 = 64 << 20;

/// The text of `path`, refused when longer than `max` bytes; `what` names
/// the kind of file in the message.
///
/// # Errors
/// A message naming the file: unreadable, not UTF-8, or too large.
pub fn read_capped(path: &Path, max: u64, what: &str) -> Result<String> {
    let mut text = String::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(max + 1).read_to_string(&mut text))
        .map_err(|e| anyhow!("{}: {e}", path.display()))?;
    if text.len() as u64 > max {
        return Err(anyhow!(
            "{}: larger than {max} bytes: not a {what}",
            path.display()
        ));
    }
    Ok(text)
}
