//! The planar hand's world (see [`super`] for the frames).
