//! Exactly planar mesh generators.
