//! spinet-sim: physics plants as module kinds.

use spinet_engine::kind::Registry;

pub mod geo2;
pub mod runbot;

/// Register every plant kind of this crate.
pub fn register(r: &mut Registry) {
    r.add(runbot::runbot());
    r.add(geo2::geo2());
}
