//! The library behind the `fuzzydrive` command: evaluate MATLAB `.fis` models with
//! [`fuzzy_core`], plot and check them, and turn them into `const` Rust controllers for
//! `no_std` firmware.
//!
//! Each subcommand is a module with a `run`/`generate` function that the binary calls, so
//! the same code is tested without starting a process.

pub mod bench;
pub mod check;
pub mod codegen;
pub mod eval;
pub mod model;
pub mod monotone;
pub mod surface;
pub mod tune;

pub use model::{DefuzzChoice, Error, Model};
