//! asym
pub mod exact;
pub mod numeric;
pub mod perturb;
