//! GLSL ES 1.00 out (WebGL1), halfway's own writer: naga's GLSL writer starts at ES 3.00.
//!
//! It writes the validated module back in the dialect the canonical shaders were written in,
//! so that a specialised or tuned program can go back to a WebGL1 page. One file per job:
//!
//! - `names`: identifiers (ES 1.00's keywords and reserved words kept free, the interface's
//!   names claimed first) and type names (`mediump` for the `f16` pass's types);
//! - `interface`: the entry point's inputs and outputs as `attribute`/`varying`,
//!   `gl_Position`/`gl_FragColor`, uniform blocks as loose uniforms, textures as
//!   `sampler2D`/`samplerCube`, and the vector counts Appendix A guarantees;
//! - `limits`: the uniform, varying and attribute vectors ES 1.00 guarantees, counted;
//! - `expressions`, `builtins`, `statements`: function bodies (`builtins` the math and
//!   texture functions); `loops`: naga's `Loop` recognised as
//!   Appendix A's `for` with one index and constant bounds;
//! - `refusals`: what ES 1.00 cannot express, as located diagnostics in the user's file.
//!
//! Names: an attribute, a loose uniform and a sampler are called what the interface map
//! calls them (the source's names for legacy GLSL), so that a WebGL host sets them by the
//! names it already uses; where two blocks share a member name, the later one gets a `_1`
//! suffix. Varyings keep the map's names for legacy GLSL (the two stages share them by
//! construction) and are `halfway_location{N}` for other inputs, whose two stages may name
//! one location differently but must agree for GL to link them.
//!
//! Clip space: the module's is naga's (z in [0, w]); GL's is z in [-w, w], so the vertex
//! stage writes `gl_Position.z = 2z - w`, which undoes the legacy lowering's remap (and
//! gives any other input's module GL's convention). y is up in both.

mod builtins;
mod expressions;
mod interface;
mod limits;
mod loops;
mod names;
mod refusals;
mod statements;

use std::fmt::Write as _;

use crate::diagnostic::{Diagnostic, SpanMap};
use crate::interface::{InterfaceMap, QualifierPrecision};
use refusals::Refusal;

/// What the writer knows of the module beyond the module itself.
pub struct Request<'a> {
    /// The input's name, for diagnostics.
    pub file: &'a str,
    /// The entry point to write.
    pub entry: &'a naga::EntryPoint,
    /// The host's names for the interface (attributes, uniforms, samplers, varyings).
    pub interface: &'a InterfaceMap,
    /// Whether the input was legacy GLSL, whose varyings have one name in both stages.
    pub legacy: bool,
    /// The validator's facts about the module.
    pub info: &'a naga::valid::ModuleInfo,
    /// The float precision to declare.
    pub precision: super::EsslPrecision,
}

/// Writes `module`'s entry point as a GLSL ES 1.00 shader, or the first thing ES 1.00
/// cannot express, located in the user's file through `map_span`.
pub fn write(
    request: &Request<'_>,
    module: &naga::Module,
    map_span: SpanMap<'_>,
) -> Result<String, Diagnostic> {
    write_text(request, module).map_err(|r| r.located(request.file, module, map_span))
}

fn write_text(request: &Request<'_>, module: &naga::Module) -> Result<String, Refusal> {
    let info = request.info;
    refusals::check_module(module, request.entry)?;
    let entry_index = module
        .entry_points
        .iter()
        .position(|ep| std::ptr::eq(ep, request.entry))
        .unwrap_or(0);
    let mut names = names::Names::new(module);
    let entry_info = info.get_entry_point(entry_index);
    let used = |g: naga::Handle<naga::GlobalVariable>| !entry_info[g].is_empty();
    let io = interface::Interface::new(module, request, &used, &mut names)?;
    let ctx = Context {
        module,
        info,
        names,
        io,
        entry_index,
    };
    let mut body = String::new();
    ctx.write_structs(&mut body)?;
    body.push_str(ctx.io.declarations());
    body.push('\n');
    ctx.write_private_globals(&mut body)?;
    for (handle, function) in module.functions.iter() {
        let text = statements::function(&ctx, statements::Kind::Function(handle), function)?;
        body.push_str(&text);
    }
    let main = statements::function(&ctx, statements::Kind::Entry, &request.entry.function)?;
    body.push_str(&main);
    // `#version 100` first (only comments may come before it): glslang and WebGL read the
    // file as ES 1.00 without it too, but a reader should not have to know that.
    let mut out = String::from(
        "#version 100\n// GLSL ES 1.00 (WebGL1), written by halfway from the validated module.\n",
    );
    if ctx.io.derivatives {
        out.push_str("#extension GL_OES_standard_derivatives : enable\n");
    }
    // ES 1.00 gives the vertex stage highp and the fragment stage no float precision at all;
    // halfway's modules compute in f32, so both stages say highp (the f16 pass's values are
    // declared `mediump` one by one) unless the user asks for the source's own.
    let float = match (request.precision, request.interface.default_float_precision) {
        (super::EsslPrecision::AsWritten, Some(QualifierPrecision::Mediump)) => "mediump",
        (super::EsslPrecision::AsWritten, Some(QualifierPrecision::Lowp)) => "lowp",
        _ => "highp",
    };
    let _ = write!(out, "precision {float} float;\nprecision highp int;\n\n");
    out.push_str(&body);
    Ok(out)
}

/// The module and the names chosen for it, shared by every part of the writer.
pub(super) struct Context<'a> {
    module: &'a naga::Module,
    info: &'a naga::valid::ModuleInfo,
    names: names::Names,
    io: interface::Interface,
    entry_index: usize,
}

impl Context<'_> {
    /// Every struct type, in the arena's order (a member's type comes before its struct).
    fn write_structs(&self, out: &mut String) -> Result<(), Refusal> {
        for (handle, ty) in self.module.types.iter() {
            let naga::TypeInner::Struct { members, .. } = &ty.inner else {
                continue;
            };
            if self.io.is_block_type(handle) {
                continue;
            }
            let _ = writeln!(out, "struct {} {{", self.names.ty(handle));
            for (i, member) in members.iter().enumerate() {
                let name = self.names.member(handle, i);
                let decl = names::declaration(
                    self.module,
                    &self.names,
                    &self.module.types[member.ty].inner,
                    &name,
                )
                .map_err(|why| Refusal::at_type(handle, why))?;
                let _ = writeln!(out, "    {decl};");
            }
            out.push_str("};\n");
        }
        Ok(())
    }

    /// `Private` globals, with their constant initialisers (zero where the module has none,
    /// as naga's semantics say).
    fn write_private_globals(&self, out: &mut String) -> Result<(), Refusal> {
        for (handle, var) in self.module.global_variables.iter() {
            if var.space != naga::AddressSpace::Private {
                continue;
            }
            let name = self.names.global(handle);
            let decl = names::declaration(
                self.module,
                &self.names,
                &self.module.types[var.ty].inner,
                &name,
            )
            .map_err(|why| Refusal::at_global(handle, why))?;
            match var.init {
                Some(init) => {
                    let value = expressions::global_expression(self, init)
                        .map_err(|why| Refusal::at_global(handle, why))?;
                    let _ = writeln!(out, "{decl} = {value};");
                }
                None => match names::zero_value(self, var.ty) {
                    Some(zero) => {
                        let _ = writeln!(out, "{decl} = {zero};");
                    }
                    None => {
                        let _ = writeln!(out, "{decl};");
                    }
                },
            }
        }
        out.push('\n');
        Ok(())
    }
}
