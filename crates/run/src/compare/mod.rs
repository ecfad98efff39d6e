//! How far a GPU image is from the reference: error metrics ([`Metrics`], [`compare`] and its
//! per-format shorthands, judged by 8-bit codes), f32 output judged as floats
//! ([`float_error`]: absolute and ULP error) and an error heatmap ([`heatmap()`]).
//!
//! The runners call these with the image they read back and an
//! [`AnalyticRender`](crate::reference::AnalyticRender) (or probe records shaded by
//! [`shade_records`](crate::reference::shade_records)), e.g.
//!
//! ```no_run
//! # use halfway_run::{compare, reference, image::Image, scene::Scene};
//! # let scene = Scene::default();
//! # let gpu: Image<u8> = Image::new(scene.width, scene.height);
//! let truth = reference::render_analytic(&scene);
//! let mask = reference::AnalyticRender::and(&truth.covered, &truth.interior_mask(1));
//! let metrics = compare::compare_unorm8(&gpu, &truth.image, Some(&mask));
//! println!("{metrics}");
//! let map = compare::heatmap(compare::Stored::Unorm8(&gpu), &truth.image, Some(&mask), 8);
//! map.save_png(std::path::Path::new("heatmap.png")).unwrap();
//! ```

pub mod heatmap;
pub mod metrics;
pub mod ulp;

pub use heatmap::{error_colour, heatmap};
pub use metrics::{
    compare, compare_f32, compare_srgb8, compare_unorm8, encode_srgb, max_lsb, unorm8, Encoding,
    Metrics, Stored,
};
pub use ulp::{float_error, FloatError};
