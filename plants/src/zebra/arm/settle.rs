//! Where each link rests inside its gear's backlash when a run starts
//! ([`link_offsets_in_backlash`], under the config's [`BacklashStart`]).
//!
//! A real arm's gears rest wherever the previous motion left them: the last move
//! before a trial (the operator jogging the arm home, the previous trial's retreat)
//! left each gear's teeth on the flank that drove last, or, after a reversal or a link
//! coasting on when its motor stopped, somewhere between the flanks. The encoders sit
//! on the motor shafts, so the host cannot see which: the true tool starts off the pose
//! its encoders report by up to half of each joint's backlash, and the first loads of
//! the trial (the fingertips meeting the object) turn the links across whatever is left
//! of the dead zone on their side. This is the trial-to-trial variation the thesis puts
//! first for Fig 4.4 (§4.3.3: "The variations in measured orientations are large due to
//! friction and backlash of the robot").

use rand::RngExt;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::config::{ArmConfig, BacklashStart, N_JOINTS};
use super::kinematics::JointVector;

/// Random stream of the links' start inside the backlash ("ZBKL"), apart from every
/// sensor's noise stream, so that seeding it changes no sensor's noise.
pub const BACKLASH_STREAM: u64 = 0x5A42_4B4C;

/// The links' start relative to the motors (link − motor angle, rad, each within
/// `±backlash_rad / 2`) for a run seeded `seed` under `config.backlash_start`: all 0 for
/// [`BacklashStart::Centred`]. A joint with no backlash gets 0 and still draws, so one
/// joint's backlash does not shift another's start.
pub fn link_offsets_in_backlash(config: &ArmConfig, seed: u64) -> JointVector {
    match config.backlash_start {
        BacklashStart::Centred => [0.0; N_JOINTS],
        BacklashStart::Seeded => {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            rng.set_stream(BACKLASH_STREAM);
            config.joints.map(|joint| {
                let fraction: f64 = rng.random_range(-0.5..=0.5);
                fraction * joint.backlash_rad
            })
        }
    }
}
