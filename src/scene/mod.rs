//! Scenes: a contact, a response and the questions asked, turned into a [`Report`].
//!
//! [`Report`]: crate::export::Report

pub mod degenerate;
pub mod dimensional;
pub mod incompressible;
pub mod journal;
pub mod material;
pub mod poroelastic;
pub mod soft_slider;
pub mod solve;
pub mod sweep;
pub mod thin_layer;
pub mod tradeoff;
