//! Tuning fuzzydrive's fuzzy systems on the host: fit a `.fis` system's membership
//! functions to data, or minimise any cost over any bounded parameter vector.
//!
//! * [`optim`]: the optimiser core, [`minimize`] over [`Bounds`] with a seeded, parallel
//!   global optimiser ([`Optimizer`]).
//! * [`space`]: [`FisSpace`], the parameter vector of a [`fuzzy_core::fis::Fis`]: which
//!   membership-function parameters are free, their bounds, and the constraints that every
//!   candidate meets (shape order, variable ranges, symmetry ties, monotonicity).
//! * [`data`]: data fitting, CSV rows of inputs and target outputs, RMSE or MAE, a held-out
//!   validation share.
//! * [`task`]: the [`Task`] trait, a cost over a built system, that closed-loop tasks
//!   implement.
//! * [`goal`]: the closed-loop go-to-goal task ([`goal::GoToGoal`]), a battery of simulated
//!   runs scoring a fuzzy engine or a classical law's gains ([`goal::Law`]) on one cost.
//! * [`track`]: the closed-loop tracking task ([`track::Track`]), the same for the fuzzy
//!   tracker's engine and the classical tracking laws ([`track::TrackLaw`]).

pub mod data;
mod error;
pub mod goal;
pub mod optim;
pub mod space;
pub mod task;
pub mod track;

pub use data::{Dataset, FitTask, Metric};
pub use error::TuneError;
pub use optim::{Bounds, Optimizer, Outcome, Progress, Settings, minimize};
pub use space::{FisSpace, Spec, fis_of, sets_from};
pub use task::{Task, Tuned, tune};
