//! The checks every section shares; each error names the file, the field
//! and the value.

use std::path::Path;

use anyhow::{Result, anyhow};

/// An error about field `field` with value `value` of the file at `path`.
pub(crate) fn bad(
    path: &Path,
    field: &str,
    value: impl std::fmt::Display,
    why: &str,
) -> anyhow::Error {
    // A number too long to read (1e300 prints with 300 digits) in
    // scientific notation.
    let mut shown = value.to_string();
    if let Ok(x) = shown.parse::<f64>()
        && shown.len() > 20
    {
        shown = format!("{x:e}");
    }
    anyhow!("{}: field `{field}` = {shown}: {why}", path.display())
}

/// `v` when it is finite.
pub(crate) fn finite(path: &Path, field: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(bad(path, field, v, "must be a finite number"))
    }
}

/// `v` when it is finite and ≥ 0.
pub(crate) fn non_negative(path: &Path, field: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(bad(path, field, v, "must be a finite number ≥ 0"))
    }
}

/// `v` when it is finite and > 0.
pub(crate) fn positive(path: &Path, field: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(bad(path, field, v, "must be a finite positive number"))
    }
}

/// A name that becomes a folder under the output directory: letters,
/// digits, `-`, `_` and `.`, not starting with `.`, at most 100 characters,
/// so no output path built from it leaves the output folder.
pub(crate) fn file_name(path: &Path, field: &str, name: &str) -> Result<()> {
    let ok = !name.is_empty()
        && name.len() <= 100
        && !name.starts_with('.')
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
    if ok {
        Ok(())
    } else {
        Err(bad(
            path,
            field,
            format!("{name:?}"),
            "must be 1…100 letters, digits, '-', '_' or '.', not starting with '.'",
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_file_field_and_value() {
        let p = Path::new("s.toml");
        assert_eq!(positive(p, "a.b", 2.0).unwrap(), 2.0);
        let e = positive(p, "a.b", 0.0).unwrap_err().to_string();
        assert_eq!(
            e,
            "s.toml: field `a.b` = 0: must be a finite positive number"
        );
        assert!(positive(p, "a.b", f64::NAN).is_err());
        assert_eq!(non_negative(p, "c", 0.0).unwrap(), 0.0);
        let e = non_negative(p, "c", -1.0).unwrap_err().to_string();
        assert_eq!(e, "s.toml: field `c` = -1: must be a finite number ≥ 0");
        assert!(non_negative(p, "c", f64::INFINITY).is_err());
    }
}
