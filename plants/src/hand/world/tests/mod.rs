//! Tests of the world's physics, one file per behaviour.
