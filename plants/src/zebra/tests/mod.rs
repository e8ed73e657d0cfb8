//! Tests of the Zebra-Zero's physics: kinematics and the host's twist resolution, the
//! joint drives (friction dead band, backlash, bandwidth), the screw gripper, the wrist
//! sensor, force-float and the plant as a whole.

mod backlash_start;
mod drive;
mod gripper;
mod kinematics;
mod plant;
mod support;
mod world_plant;
