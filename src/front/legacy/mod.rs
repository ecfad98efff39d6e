//! GLSL 1.10 / 1.20 and GLSL ES 1.00 → Vulkan GLSL 450 that naga's GLSL front end reads.
//!
//! Neither naga nor glslang takes the legacy dialects to SPIR-V, so halfway rewrites them: on
//! pp-rs tokens (never on raw text), with every emitted piece mapped back to the user's span.
//!
//! The passes, in the order they run (this file is the driver):
//!
//! - `tokens`: pp-rs preprocessing, dialect, byte spans (also for macro-expanded tokens).
//! - `limits`: the dialects' built-in constants (`gl_MaxVaryingVectors`), which `decl` reads in
//!   array sizes and `rewrite` writes as values.
//! - `decl`: the global declarations to rewrite (`attribute`, `varying`, `uniform`, ...).
//! - `analysis`: one stage read: its globals, the built-in outputs and inputs it uses.
//! - `checks`: stage and type rules of interface declarations.
//! - `program`: what both stages share (varying slots, the block, samplers, renames).
//! - `uniforms`: what the uniform block can hold; GLSL 1.20 initializers.
//! - `layout`: std140 offsets and interface locations.
//! - `names`: renames of identifiers that GLSL 450 reserves.
//! - `stage`: one stage written: outputs, block, items, the generated `main`.
//! - `functions`: prototypes dropped, definitions after their callees (naga's order).
//! - `io`: attribute/varying/sampler declarations with locations and bindings.
//! - `rewrite`: function bodies and other globals, token by token (texture lookups, uniforms
//!   stored under another type and the `gl_` names in files of their own).
//! - `builtins`: stand-ins for built-in functions naga lacks on some argument types.
//! - `equality`: struct `==` / `!=` as calls of per-struct stand-ins.
//! - `text_out`: the output text and its source map.
//! - `lowered`: what the lowering returns ([`Lowered`], [`SourceMap`]) and the names it gives
//!   what it adds.
//!
//! One `Program` holds every choice that must agree between the stages of a pair (varying
//! locations, the uniform block, sampler bindings, renames); [`lower`] builds it from one
//! stage, [`lower_pair`] from both.

mod analysis;
mod builtins;
mod checks;
mod decl;
mod equality;
mod functions;
mod io;
mod layout;
mod limits;
mod lowered;
mod names;
mod program;
mod rewrite;
mod stage;
mod text_out;
pub(crate) mod tokens;
mod two_row;
mod uniforms;

use crate::diagnostic::Diagnostics;
use crate::source::Stage;

use analysis::analyze;
use program::Program;
use stage::emit_stage;

pub use lowered::{Lowered, SourceMap};

/// Lowers one legacy shader of one stage. `file` names the source in diagnostics.
pub fn lower(
    file: &str,
    text: &str,
    stage: Stage,
    defines: &[(String, String)],
) -> Result<Lowered, Diagnostics> {
    lower_one(file, text, stage, defines, false)
}

/// [`lower`], with calls of the built-ins naga lacks on some argument types (scalar `dot`,
/// `matrixCompMult`, ...) written as calls of stand-ins (see `builtins.rs`): for when naga
/// rejects what [`lower`] wrote.
pub(crate) fn lower_with_stand_ins(
    file: &str,
    text: &str,
    stage: Stage,
    defines: &[(String, String)],
) -> Result<Lowered, Diagnostics> {
    lower_one(file, text, stage, defines, true)
}

fn lower_one(
    file: &str,
    text: &str,
    stage: Stage,
    defines: &[(String, String)],
    stand_ins: bool,
) -> Result<Lowered, Diagnostics> {
    let analysis = analyze(file, text, stage, defines)?;
    let program = Program::build(&[&analysis])?;
    emit_stage(&analysis, 0, &program, stand_ins)
}

/// Lowers a vertex and a fragment shader together, so that they link: varyings get matching
/// locations and the loose uniforms of both stages share one block layout.
pub fn lower_pair(
    vert: (&str, &str),
    frag: (&str, &str),
    defines: &[(String, String)],
) -> Result<(Lowered, Lowered), Diagnostics> {
    lower_two(vert, frag, defines, false)
}

/// [`lower_pair`] with stand-ins, as [`lower_with_stand_ins`].
pub(crate) fn lower_pair_with_stand_ins(
    vert: (&str, &str),
    frag: (&str, &str),
    defines: &[(String, String)],
) -> Result<(Lowered, Lowered), Diagnostics> {
    lower_two(vert, frag, defines, true)
}

fn lower_two(
    vert: (&str, &str),
    frag: (&str, &str),
    defines: &[(String, String)],
    stand_ins: bool,
) -> Result<(Lowered, Lowered), Diagnostics> {
    let v = analyze(vert.0, vert.1, Stage::Vertex, defines);
    let f = analyze(frag.0, frag.1, Stage::Fragment, defines);
    let (v, f) = match (v, f) {
        (Ok(v), Ok(f)) => (v, f),
        (Err(mut a), Err(b)) => {
            a.0.extend(b.0);
            return Err(a);
        }
        (Err(e), _) | (_, Err(e)) => return Err(e),
    };
    let program = Program::build(&[&v, &f])?;
    Ok((
        emit_stage(&v, 0, &program, stand_ins)?,
        emit_stage(&f, 1, &program, stand_ins)?,
    ))
}
