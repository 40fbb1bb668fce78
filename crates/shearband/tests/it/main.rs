//! shearband integration tests.
mod config;
mod packing;
mod run;
mod water;
