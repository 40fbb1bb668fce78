//! shearband integration tests.
mod blocks;
mod cli;
mod config;
mod fork;
mod packing;
mod plan;
mod rice;
mod run;
mod snapshot;
mod special;
mod study;
mod water;
