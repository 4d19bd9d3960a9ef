#![doc = include_str!("../README.md")]
#![no_std]
// docs.rs: each item shows the features it needs.
#![cfg_attr(docsrs, feature(doc_cfg))]
#![forbid(unsafe_code)]

#[cfg(feature = "activation")]
pub mod activation;
mod bounded;
mod config;
mod defuzz;
mod engine;
mod error;
pub mod fis;
#[cfg(feature = "fixed")]
mod fixed;
#[cfg(feature = "function")]
pub mod formula;
#[cfg(feature = "hedges")]
mod hedge;
mod mamdani;
mod mf;
pub mod monotone;
mod name;
mod num;
mod ops;
mod rule;
mod sugeno;
mod table;
mod variable;

pub use defuzz::Defuzz;
pub use engine::{Engine, Inference, InputPolicy, NoFire, State, Status};
pub use error::{ConfigError, ErrorKind, MESSAGE_CAPACITY, Message, Place};
#[cfg(feature = "fixed")]
pub use fixed::Q16;
#[cfg(feature = "hedges")]
pub use hedge::{Hedge, Hedges};
pub use mamdani::{Mamdani, Options};
pub use mf::{DISCRETE_POINTS, Mf, MfKind, Points};
pub use name::{NAME_CAPACITY, Name};
#[cfg(feature = "libm")]
pub use num::Libm;
#[cfg(feature = "micromath")]
pub use num::Micromath;
pub use num::{DefaultMath, Math, NoMath, Real};
pub use ops::{
    AggMethod, AggShape, Aggregation, AndMethod, AndOr, BoundedDifference, BoundedSum,
    DrasticProduct, DrasticSum, EinsteinProduct, EinsteinSum, HamacherProduct, HamacherSum,
    ImpMethod, Implication, MamdaniOps, Max, Min, NilpotentMaximum, NilpotentMinimum,
    NormalizedSum, Ops, OrMethod, ProbOr, Product, RuleOps, SNorm, Sum, TNorm, TNormTask,
};
pub use rule::{Connective, Literal, Rule, grid};
pub use sugeno::{Crisp, Sugeno, SugenoMethod, SugenoOptions, SugenoOutput, SugenoTerm};
pub use variable::{Term, Variable};

/// What [`rules!`] expands to (not a public API).
#[doc(hidden)]
pub mod __table {
    pub use crate::table::{Names, Row, sugeno_output_names, table, variable_names};
}
