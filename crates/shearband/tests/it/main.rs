//! shearband integration tests.
mod config;
mod packing;
mod water;
