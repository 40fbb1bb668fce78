//! dem-core integration tests: the validation suite (each check against an analytic
//! result), determinism and checkpoints.

mod engine;
mod packed;
#[path = "../../benches/support/packing.rs"]
#[allow(dead_code)]
mod packing;
mod single;
mod support;
