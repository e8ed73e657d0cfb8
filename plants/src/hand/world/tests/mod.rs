//! Tests of the world's physics, one file per behaviour, with tolerances derived in
//! each test from the physics it checks.

mod config;
mod grip;
mod human;
mod probe;
mod resting;
mod rolling;
mod sliding;
mod slot;
mod support;
mod tracker;
