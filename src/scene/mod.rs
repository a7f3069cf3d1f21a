//! Scenes: a contact, a response and the questions asked, turned into a [`Report`].
//!
//! [`Report`]: crate::export::Report

pub mod degenerate;
pub mod dimensional;
pub mod journal;
pub mod thin_layer;
