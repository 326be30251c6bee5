pub mod bench;
pub mod deform;
pub mod demo;
pub mod explore;
pub mod generate;
pub mod info;
pub mod interpolate;
pub mod planarize;
