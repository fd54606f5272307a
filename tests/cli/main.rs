//! End-to-end tests of the `stewart` binary, one module per command, in one
//! test binary: flags, JSON output, exit codes, the files a run writes.

mod compare;
mod corpus;
mod dynamics;
mod kinematics;
mod recording;
mod run;
mod sweep;
mod util;
