//! A minimal Rust host of the WheelRailWear FMU's exported functions, called through the C ABI:
//! a logger that collects the messages, instantiation (co-simulation or model exchange) with this
//! FMU's GUID or token, typed get/set by value reference, the directional derivatives. For the
//! library's tests, benches and examples only: a dev-dependency, not part of the shipped library.
#![allow(unsafe_code)]

pub mod fmi2;
pub mod fmi3;

pub use fmi2::*;
