//! Detectors that turn percepts into events (contact, break of contact, incipient slip).
