//! The reference implementation of halfway's shading model: the canonical shaders
//! (`shaders/blinn_phong.{vert,frag}`, `blinn_phong_gouraud.{vert,frag}`, `blinn_phong.hlsl`)
//! transcribed into Rust, generic over the float type they are evaluated in.
//!
//! - [`real`]: the [`Real`] trait, for `f64` (the truth), `f32` (a GPU's 32-bit float) and
//!   `half::f16` (`mediump` computed in 16 bits), and the rounding rule they follow.
//! - [`model`]: the shaders' lighting, operation by operation: [`shade_fragment`],
//!   [`shade_vertex_gouraud`], [`shade_hlsl`], [`vertex_stage`], [`shade_records`].
//! - [`analytic`]: [`render_analytic`], the whole-pipeline truth: the exact sphere and plane
//!   ray-cast per pixel centre and shaded in `f64`.
//!
//! The runners compare GPU output against these with `crate::compare`: whole images against
//! [`render_analytic`] (masked by [`AnalyticRender::covered`] or
//! [`AnalyticRender::interior_mask`]), probe records against [`shade_records`].

pub mod analytic;
pub mod model;
pub mod real;
mod vec3;

pub use analytic::{
    render_analytic, render_analytic_forms, render_analytic_with, trace_pixel, AnalyticRender,
    Surface,
};
pub use model::{
    shade_fragment, shade_fragment_detail, shade_fragment_linear, shade_fragment_with, shade_hlsl,
    shade_hlsl_detail, shade_hlsl_with, shade_records, shade_records_hlsl, shade_vertex_gouraud,
    shade_vertex_gouraud_with, vertex_stage, FloatWidth, Shade, ShadingInputs,
};
pub use real::Real;
