//! The precision axis of the variants, as passes rather than source defines: naga's IR has
//! no `precision` qualifier (its GLSL front end drops `mediump`), so the canonical shaders
//! cannot choose their float width with a macro.
//!
//! - [`f16`]: explicit 16-bit arithmetic, a module transform on the validated module (between
//!   `valid` and `back`): the fragment stage's arithmetic in `f16`, its interface in `f32`.
pub mod f16;
