//! The rig lifecycle as data: which call each state allows and where it
//! leads. Every [`Rig`] implementation asks [`transition`] before acting, so
//! the table in [`crate::rig`] holds for all of them; [`check_conformance`]
//! drives any rig through every call in every state against it.

use crate::rig::{Lifecycle, Rig, RigError};
use crate::sample::ValveCommand;

/// A call of the [`Rig`] trait that the lifecycle governs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    /// [`Rig::configure`].
    Configure,
    /// [`Rig::activate`].
    Activate,
    /// [`Rig::read`].
    Read,
    /// [`Rig::write`].
    Write,
    /// [`Rig::wait`].
    Wait,
    /// [`Rig::park`].
    Park,
    /// [`Rig::deactivate`].
    Deactivate,
    /// [`Rig::shutdown`].
    Shutdown,
}

impl Call {
    /// Every call, in the table's order.
    pub const ALL: [Call; 8] = [
        Call::Configure,
        Call::Activate,
        Call::Read,
        Call::Write,
        Call::Wait,
        Call::Park,
        Call::Deactivate,
        Call::Shutdown,
    ];

    /// The method's name, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Call::Configure => "configure",
            Call::Activate => "activate",
            Call::Read => "read",
            Call::Write => "write",
            Call::Wait => "wait",
            Call::Park => "park",
            Call::Deactivate => "deactivate",
            Call::Shutdown => "shutdown",
        }
    }
}

/// The state after `call` in `state`.
///
/// # Errors
/// [`RigError::Lifecycle`] for a call `state` does not allow.
pub fn transition(call: Call, state: Lifecycle) -> Result<Lifecycle, RigError> {
    use Lifecycle::*;
    let next = match (call, state) {
        (Call::Configure, Unconfigured | Inactive) => Inactive,
        (Call::Activate, Inactive) => Active,
        (Call::Read, Inactive | Active | Parking) => state,
        (Call::Write | Call::Wait, Active | Parking) => state,
        (Call::Park, Active) => Parking,
        (Call::Deactivate, Inactive | Active | Parking) => Inactive,
        (Call::Shutdown, Unconfigured | Inactive) => Finalized,
        _ => {
            return Err(RigError::Lifecycle {
                call: call.name(),
                state,
            });
        }
    };
    Ok(next)
}

/// Drives a fresh rig from `make` into each state and makes each call
/// there, checking that the rig allows exactly what [`transition`] allows
/// and lands where it says. For the tests of every `Rig` implementation.
///
/// # Panics
/// On the first call whose outcome or resulting state differs from the
/// table, naming the call and the state.
pub fn check_conformance<R: Rig>(make: impl Fn() -> R) {
    use Lifecycle::*;
    let route: [(Lifecycle, &[Call]); 5] = [
        (Unconfigured, &[]),
        (Inactive, &[Call::Configure]),
        (Active, &[Call::Configure, Call::Activate]),
        (Parking, &[Call::Configure, Call::Activate, Call::Park]),
        (Finalized, &[Call::Configure, Call::Shutdown]),
    ];
    for (state, steps) in route {
        for call in Call::ALL {
            let mut rig = make();
            for step in steps {
                apply(&mut rig, *step)
                    .unwrap_or_else(|e| panic!("reaching {state:?}: {} failed: {e}", step.name()));
            }
            assert_eq!(rig.state(), state, "reaching {state:?}");
            let got = apply(&mut rig, call);
            match transition(call, state) {
                Ok(next) => {
                    assert!(
                        got.is_ok(),
                        "{} in {state:?} must succeed: {got:?}",
                        call.name()
                    );
                    assert_eq!(rig.state(), next, "{} in {state:?}", call.name());
                }
                Err(_) => {
                    assert!(
                        matches!(got, Err(RigError::Lifecycle { .. })),
                        "{} in {state:?} must be refused: {got:?}",
                        call.name()
                    );
                    assert_eq!(
                        rig.state(),
                        state,
                        "a refused {} changed the state",
                        call.name()
                    );
                }
            }
        }
    }
}

fn apply<R: Rig>(rig: &mut R, call: Call) -> Result<(), RigError> {
    match call {
        Call::Configure => rig.configure(),
        Call::Activate => rig.activate(),
        Call::Read => rig.read().map(drop),
        Call::Write => rig.write(&ValveCommand::zero()),
        Call::Wait => rig.wait().map(drop),
        Call::Park => rig.park(),
        Call::Deactivate => rig.deactivate(),
        Call::Shutdown => rig.shutdown(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dummy::DummyRig;

    #[test]
    fn the_dummy_rig_follows_the_table() {
        check_conformance(DummyRig::example);
    }

    #[test]
    fn finalized_allows_nothing_and_every_state_allows_something() {
        for call in Call::ALL {
            assert!(transition(call, Lifecycle::Finalized).is_err());
        }
        for state in [
            Lifecycle::Unconfigured,
            Lifecycle::Inactive,
            Lifecycle::Active,
            Lifecycle::Parking,
        ] {
            assert!(Call::ALL.iter().any(|c| transition(*c, state).is_ok()));
        }
    }
}
