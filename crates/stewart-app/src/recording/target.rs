//! Where a recording goes, as plain data.

use std::path::PathBuf;

use anyhow::{Result, bail};

/// Where a recording goes: `save=PATH.rrd`, `spawn` or `connect=ADDR`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RerunTarget {
    /// Write an `.rrd` file.
    Save(PathBuf),
    /// Start a viewer (`rerun` on PATH) and stream to it.
    Spawn,
    /// Stream to a viewer at a gRPC address, e.g.
    /// `rerun+http://127.0.0.1:9876/proxy`.
    Connect(String),
}

impl std::str::FromStr for RerunTarget {
    type Err = anyhow::Error;

    fn from_str(s: &str) -> Result<Self> {
        if s == "spawn" {
            Ok(Self::Spawn)
        } else if let Some(path) = s.strip_prefix("save=") {
            if path.is_empty() {
                bail!("--rerun save= needs a path");
            }
            Ok(Self::Save(PathBuf::from(path)))
        } else if let Some(addr) = s.strip_prefix("connect=") {
            if addr.is_empty() {
                bail!("--rerun connect= needs an address");
            }
            Ok(Self::Connect(addr.to_owned()))
        } else {
            bail!("--rerun {s:?}: expected save=PATH.rrd, spawn or connect=ADDR")
        }
    }
}

impl RerunTarget {
    /// The target for one run `name` of a sweep: a file of that name inside
    /// the `save=` folder; live targets are shared.
    pub fn for_run(&self, name: &str) -> Self {
        match self {
            Self::Save(dir) => Self::Save(dir.join(format!("{name}.rrd"))),
            other => other.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn targets_parse_and_bad_ones_are_named() {
        assert_eq!("spawn".parse::<RerunTarget>().unwrap(), RerunTarget::Spawn);
        assert_eq!(
            "save=out/a.rrd".parse::<RerunTarget>().unwrap(),
            RerunTarget::Save("out/a.rrd".into())
        );
        assert_eq!(
            "connect=rerun+http://127.0.0.1:9876/proxy"
                .parse::<RerunTarget>()
                .unwrap(),
            RerunTarget::Connect("rerun+http://127.0.0.1:9876/proxy".into())
        );
        let e = "save".parse::<RerunTarget>().unwrap_err().to_string();
        assert!(e.contains("\"save\""), "{e}");
        assert_eq!(
            RerunTarget::Save("runs".into()).for_run("r3"),
            RerunTarget::Save("runs/r3.rrd".into())
        );
    }
}
