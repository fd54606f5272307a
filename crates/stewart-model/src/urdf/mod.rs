//! The rig as a URDF file, and the convention that closes its six loops.
//!
//! URDF holds only trees, a Stewart platform has six closed loops. The bench's
//! convention, checked by [`load`] with an error naming the offending link or
//! joint:
//!
//! | element | type | parent → child | meaning |
//! |---|---|---|---|
//! | `base_link` | link | tree root | fixed base, base frame |
//! | `platform_float` | floating | `base_link` → `platform` | origin = neutral pose |
//! | `payload_mount` | fixed | `platform` → `payload` | the swappable payload |
//! | `leg{i}_u1` | revolute, axis x | `base_link` → `leg{i}_cross` | universal joint axis 1; origin = base anchor, z along the leg |
//! | `leg{i}_u2` | revolute, axis y, zero origin | `leg{i}_cross` → `leg{i}_cylinder` | universal joint axis 2 |
//! | `leg{i}_slide` | prismatic, axis z, zero origin | `leg{i}_cylinder` → `leg{i}_rod` | the actuator; limits = stroke about the neutral length |
//! | `leg{i}_tip` | fixed, origin on z | `leg{i}_rod` → `leg{i}_rod_tip` | rod-side closure anchor |
//! | `leg{i}_platform_joint` | fixed | `platform` → `leg{i}_platform_anchor` | platform-side closure anchor |
//!
//! for `i` in 1…6. Each pair `leg{i}_rod_tip` / `leg{i}_platform_anchor` is a
//! spherical joint closing the loop; the two frames must coincide (within 1 µm)
//! in the zero configuration, which is the neutral pose. The cross, tip and
//! anchor links are massless.
//!
//! Before the convention, the file must be one tree of uniquely named links
//! and joints under a `<robot>` root, with six legs, finite origins, non-zero
//! axes, and masses and inertias that are physical (at most
//! [`MAX_BODY_MASS`], moments satisfying the triangle inequality).
//!
//! Ignored: visuals and collisions (kept for viewers), joint dynamics, effort and
//! velocity limits, transmissions.

mod load;
pub(crate) mod validate;
mod write;

pub use load::{CLOSURE_TOLERANCE, MAX_URDF_BYTES, load, load_str};
pub use validate::{MAX_BODY_MASS, MAX_RADIUS_OF_GYRATION};
pub use write::to_urdf;
