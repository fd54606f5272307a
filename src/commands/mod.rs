//! One module per subcommand: flags, wiring to the libraries, output.

pub mod bench;
pub mod compare;
pub mod dynamics;
pub mod fk;
pub mod ik;
mod progress;
pub mod run;
pub mod sweep;
pub mod workspace;
