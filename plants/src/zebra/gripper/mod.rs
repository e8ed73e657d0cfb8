//! The Zebra-Zero's screw-driven parallel-jaw gripper ([`ScrewGripper`], parameters in
//! [`GripperConfig`]).

mod config;
mod screw;

pub use config::GripperConfig;
pub use screw::ScrewGripper;
