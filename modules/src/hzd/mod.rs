//! Hybrid-zero-dynamics control of point-footed bipeds (Westervelt, Grizzle et al.; seed 001):
//! RABBIT's model, the phase variable, Bezier virtual constraints, computed-torque feedback
//! the stance-leg relabelling at impact, and the waist rod's force estimate of the decomposed
//! quadruped.

mod bezier;
mod feedback;
pub mod model;
mod phase;
mod rod;
mod stance;

pub use bezier::{bernstein_sum, Bezier};
pub use feedback::HzdFeedback;
pub use phase::HzdPhase;
pub use rod::{seed_rotation, RodForce};
pub use stance::{LegRoute, StanceLeg};

use spinet_engine::kind::{Kind, Registry};

pub fn register(r: &mut Registry) {
    r.add(HzdPhase::decl());
    r.add(Bezier::decl());
    r.add(HzdFeedback::decl());
    r.add(StanceLeg::decl());
    r.add(LegRoute::decl());
    r.add(RodForce::decl());
}
