//! WheelRailWear: wheel–rail contact and wheel wear.
#![deny(unsafe_code)]
// Index loops over the two wheels and the three axes read better than zipped iterators here.
#![allow(clippy::needless_range_loop)]
pub mod boundary;
#[allow(unsafe_code)]
pub mod capi;
#[allow(unsafe_code)]
pub mod fmi2;
#[allow(unsafe_code)]
pub mod fmi3;
#[allow(unsafe_code)]
pub mod fmu;
pub mod geometry;
#[allow(unsafe_code)]
pub mod handle;
pub mod model;
pub mod normal;
pub mod patch_grid;
pub mod profile;
pub mod roots;
pub mod tangential;
pub mod vec3;
pub mod wear;
