//! The translation pipeline: a [`Source`](crate::Source) through its front end to a
//! validated naga module ([`parse`], [`parse_pair`]), and a module out to a [`Target`]
//! ([`write`], the back ends' one door). The CLI, the runners, the tests and the benchmarks
//! all translate through these three functions; the passes on the module (`specialize`,
//! `precision`) sit between them and take and return a [`Parsed`].
//!
//! - `options.rs`: [`FrontOptions`], [`Via`];
//! - `parse.rs`: the front half, each language to its front end, then validation.

mod options;
mod parse;

pub use crate::back::{write, write_with, Output, Target};
pub use crate::parsed::Parsed;
pub use options::{FrontOptions, Via};
pub use parse::{parse, parse_pair};
