//! Zero-level-set extraction (marching squares).
