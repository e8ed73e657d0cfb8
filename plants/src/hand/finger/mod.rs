//! The fingers of the planar hand (see [`super`] for the frames).
