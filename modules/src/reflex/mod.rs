//! Local and postural reflexes of the B4LC biped (seed 000, slides "Feedback Local Reflexes",
//! "Postural Control is Supraspinal", "Reflexes and Motor Patterns"). All are iB2C behaviors:
//! their torque is scaled by their activity a, and a = ι only inside their activation zone.

mod event_reflex;
mod feedback_reflex;
mod lock_hip;
mod xcom_reflex;

pub use event_reflex::EventReflex;
pub use feedback_reflex::{FeedbackReflex, Law};
pub use lock_hip::LockHip;
pub use xcom_reflex::XcomReflex;

use spinet_engine::kind::{Kind, Registry};

pub fn register(r: &mut Registry) {
    r.add(FeedbackReflex::decl());
    r.add(EventReflex::decl());
    r.add(LockHip::decl());
    r.add(XcomReflex::decl());
}
