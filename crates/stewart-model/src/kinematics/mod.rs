//! Inverse and forward kinematics and the leg Jacobian.
//!
//! Leg `i` runs from its base anchor `b_i` (base frame) to its platform anchor
//! `p_i` (platform frame). With the platform at position `x` and rotation `R`,
//! the leg vector is `l_i = x + R p_i − b_i` and the leg length is `|l_i|`.

mod forward;
mod inverse;
mod jacobian;

pub use forward::{ForwardKinematics, ForwardSolution};
pub use inverse::{leg_lengths, leg_rates, leg_vectors};
pub use jacobian::{condition_number, leg_jacobian};
