//! The entry point's interface as ES 1.00 declares it: `attribute`s, `varying`s,
//! `gl_Position`/`gl_PointSize`/`gl_FragColor`, uniform blocks as loose uniforms (one per
//! member: ES 1.00 has no blocks), textures as `sampler2D`/`samplerCube` (one per texture:
//! ES 1.00 has no separate samplers), and the vector counts Appendix A guarantees.

use std::collections::{HashMap, HashSet};
use std::fmt::Write as _;

use naga::{AddressSpace, Binding, BuiltIn, Handle, ImageClass, ImageDimension, Module, TypeInner};

use super::limits::{
    check_count, rows, FRAGMENT_UNIFORM_VECTORS, VARYING_VECTORS, VERTEX_ATTRIBUTES,
    VERTEX_UNIFORM_VECTORS,
};
use super::names::{self, Names};
use super::refusals::{Refusal, Why};
use super::Request;

/// An entry point output: where a value (or a member of the result struct) goes.
pub(super) struct Output {
    pub member: Option<usize>,
    pub target: String,
    pub position: bool,
}

/// What the entry point reads and writes, by name.
pub(super) struct Interface {
    declarations: String,
    /// The expression each entry-point argument stands for.
    pub arguments: Vec<String>,
    pub outputs: Vec<Output>,
    /// Uniform blocks: the loose uniform of each member (a non-struct uniform: one name).
    pub blocks: HashMap<Handle<naga::GlobalVariable>, Vec<String>>,
    block_types: HashSet<Handle<naga::Type>>,
    /// Each texture's `sampler2D`/`samplerCube` uniform.
    pub samplers: HashMap<Handle<naga::GlobalVariable>, String>,
    pub derivatives: bool,
}

impl Interface {
    pub fn new(
        module: &Module,
        request: &Request<'_>,
        used: &dyn Fn(Handle<naga::GlobalVariable>) -> bool,
        names: &mut Names,
    ) -> Result<Interface, Refusal> {
        let mut io = Interface {
            declarations: String::new(),
            arguments: Vec::new(),
            outputs: Vec::new(),
            blocks: HashMap::new(),
            block_types: HashSet::new(),
            samplers: HashMap::new(),
            derivatives: module_uses_derivatives(module),
        };
        let entry = request.entry;
        let stage = entry.stage;
        let mut attribute_rows = Vec::new();
        let mut varying_rows = Vec::new();
        // Inputs.
        for (i, arg) in entry.function.arguments.iter().enumerate() {
            let span = argument_span(&entry.function, i as u32);
            let bound = |b: &Option<Binding>| b.clone();
            let value = match (&arg.binding, &module.types[arg.ty].inner) {
                (Some(binding), inner) => io.input(
                    module,
                    request,
                    names,
                    bound(&Some(binding.clone())).unwrap(),
                    inner,
                    span,
                    &mut attribute_rows,
                    &mut varying_rows,
                )?,
                (None, TypeInner::Struct { members, .. }) => {
                    let mut parts = Vec::new();
                    for m in members {
                        let binding = m.binding.clone().ok_or_else(|| {
                            Refusal::at(
                                span,
                                Why::new("an entry-point argument member without a binding", ""),
                            )
                        })?;
                        let inner = &module.types[m.ty].inner;
                        parts.push(io.input(
                            module,
                            request,
                            names,
                            binding,
                            inner,
                            span,
                            &mut attribute_rows,
                            &mut varying_rows,
                        )?);
                    }
                    format!("{}({})", names.ty(arg.ty), parts.join(", "))
                }
                _ => {
                    return Err(Refusal::at(
                        span,
                        Why::new("an entry-point argument without a binding", ""),
                    ))
                }
            };
            io.arguments.push(value);
        }
        // Outputs.
        if let Some(result) = &entry.function.result {
            let span = module.types.get_span(result.ty);
            match (&result.binding, &module.types[result.ty].inner) {
                (Some(binding), inner) => io.output(
                    module,
                    request,
                    names,
                    None,
                    binding,
                    inner,
                    span,
                    &mut varying_rows,
                )?,
                (None, TypeInner::Struct { members, .. }) => {
                    for (j, m) in members.iter().enumerate() {
                        let binding = m.binding.as_ref().ok_or_else(|| {
                            Refusal::at(
                                span,
                                Why::new("an entry-point result member without a binding", ""),
                            )
                        })?;
                        io.output(
                            module,
                            request,
                            names,
                            Some(j),
                            binding,
                            &module.types[m.ty].inner,
                            span,
                            &mut varying_rows,
                        )?;
                    }
                }
                _ => {
                    return Err(Refusal::at(
                        span,
                        Why::new("an entry-point result without a binding", ""),
                    ))
                }
            }
        }
        check_count(
            &attribute_rows,
            VERTEX_ATTRIBUTES,
            "attribute",
            "vertex attributes",
            None,
        )?;
        check_count(
            &varying_rows,
            VARYING_VECTORS,
            "varying",
            "varying vectors",
            None,
        )?;
        io.resources(module, request, used, names, stage)?;
        Ok(io)
    }

    #[allow(clippy::too_many_arguments)]
    fn input(
        &mut self,
        module: &Module,
        request: &Request<'_>,
        names: &mut Names,
        binding: Binding,
        inner: &TypeInner,
        span: naga::Span,
        attributes: &mut Vec<(u32, u32, naga::Span)>,
        varyings: &mut Vec<(u32, u32, naga::Span)>,
    ) -> Result<String, Refusal> {
        let stage = request.entry.stage;
        match binding {
            Binding::BuiltIn(BuiltIn::FrontFacing) => Ok("gl_FrontFacing".into()),
            Binding::BuiltIn(BuiltIn::PointCoord) => Ok("gl_PointCoord".into()),
            Binding::BuiltIn(BuiltIn::Position { .. }) => Err(fragment_position_refusal(
                module,
                span,
                Why::new(
                    "ES 1.00 output cannot read the fragment's position (`gl_FragCoord`) as the module means it",
                    "the module's y runs down from the top (naga's convention), ES 1.00's gl_FragCoord up from the bottom, and the file would need the viewport's height to turn one into the other; GLSL ES 3.00 output can hold it",
                ),
            )),
            Binding::BuiltIn(other) => Err(Refusal::at(
                span,
                Why::new(
                    format!("ES 1.00 cannot read the built-in {other:?} as the module means it"),
                    "ES 1.00 reads gl_FrontFacing and gl_PointCoord; gl_FragCoord's y origin is GL's (bottom left), not the module's",
                ),
            )),
            Binding::Location { location, interpolation, .. } => {
                let float = matches!(inner.scalar_kind(), Some(naga::ScalarKind::Float));
                if !float || matches!(inner, TypeInner::Array { .. } | TypeInner::Struct { .. }) {
                    return Err(Refusal::at(
                        span,
                        Why::new(
                            format!("ES 1.00 passes float scalars, vectors and matrices between stages only, and input {location} is not one"),
                            "pass it as a float (an integer converted, a bool as 0.0 or 1.0)",
                        ),
                    ));
                }
                if matches!(interpolation, Some(naga::Interpolation::Flat | naga::Interpolation::Linear)) {
                    return Err(Refusal::at(span, Why::new(
                        format!("ES 1.00 interpolates varyings with perspective only, and location {location} asks for {:?}", interpolation.unwrap()),
                        "drop the interpolation qualifier, or write GLSL ES 3.00",
                    )));
                }
                let (rows, cols) = rows(module, inner);
                if stage == naga::ShaderStage::Vertex {
                    let wanted = request
                        .interface
                        .attributes
                        .iter()
                        .find(|a| a.location == location)
                        .map_or_else(|| format!("attribute{location}"), |a| a.name.clone());
                    let name = names.claim(&wanted);
                    let decl = names::declaration(module, names, inner, &name).map_err(|w| Refusal::at(span, w))?;
                    let _ = writeln!(self.declarations, "attribute {decl};");
                    attributes.push((rows, 4, span));
                    Ok(name)
                } else {
                    let name = varying_name(request, names, location);
                    let decl = names::declaration(module, names, inner, &name).map_err(|w| Refusal::at(span, w))?;
                    let _ = writeln!(self.declarations, "varying {decl};");
                    varyings.push((rows, cols, declared_at(module, &name, span)));
                    Ok(name)
                }
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn output(
        &mut self,
        module: &Module,
        request: &Request<'_>,
        names: &mut Names,
        member: Option<usize>,
        binding: &Binding,
        inner: &TypeInner,
        span: naga::Span,
        varyings: &mut Vec<(u32, u32, naga::Span)>,
    ) -> Result<(), Refusal> {
        let stage = request.entry.stage;
        let (target, position) = match *binding {
            Binding::BuiltIn(BuiltIn::Position { .. }) => ("gl_Position".to_owned(), true),
            Binding::BuiltIn(BuiltIn::PointSize) => ("gl_PointSize".to_owned(), false),
            Binding::BuiltIn(other) => {
                return Err(Refusal::at(span, Why::new(
                    format!("ES 1.00 has no built-in output {other:?}"),
                    "ES 1.00 writes gl_Position, gl_PointSize and gl_FragColor; gl_FragDepth needs GLSL ES 3.00",
                )))
            }
            Binding::Location { location, .. } if stage == naga::ShaderStage::Fragment => {
                let vec4 = matches!(inner, TypeInner::Vector { size: naga::VectorSize::Quad, scalar } if scalar.kind == naga::ScalarKind::Float);
                if location != 0 || !vec4 {
                    return Err(Refusal::at(span, Why::new(
                        format!("ES 1.00 writes one colour, a vec4 (gl_FragColor), and output {location} is another"),
                        "gl_FragData[n > 0] needs EXT_draw_buffers: write GLSL ES 3.00 for several outputs",
                    )));
                }
                ("gl_FragColor".to_owned(), false)
            }
            Binding::Location { location, interpolation, .. } => {
                let float = matches!(inner.scalar_kind(), Some(naga::ScalarKind::Float));
                if !float || matches!(interpolation, Some(naga::Interpolation::Flat | naga::Interpolation::Linear)) {
                    return Err(Refusal::at(span, Why::new(
                        format!("ES 1.00 passes perspective-interpolated floats between stages only, and output {location} is not one"),
                        "pass it as a float, or write GLSL ES 3.00",
                    )));
                }
                let name = varying_name(request, names, location);
                let decl = names::declaration(module, names, inner, &name).map_err(|w| Refusal::at(span, w))?;
                let _ = writeln!(self.declarations, "varying {decl};");
                let (rows, cols) = rows(module, inner);
                varyings.push((rows, cols, declared_at(module, &name, span)));
                (name, false)
            }
        };
        self.outputs.push(Output {
            member,
            target,
            position,
        });
        Ok(())
    }

    /// Uniforms and textures the entry point uses.
    fn resources(
        &mut self,
        module: &Module,
        request: &Request<'_>,
        used: &dyn Fn(Handle<naga::GlobalVariable>) -> bool,
        names: &mut Names,
        stage: naga::ShaderStage,
    ) -> Result<(), Refusal> {
        let mut uniform_rows = Vec::new();
        let mut first_block = None;
        for (handle, var) in module.global_variables.iter() {
            if !used(handle) {
                continue;
            }
            let inner = &module.types[var.ty].inner;
            match (var.space, inner) {
                (AddressSpace::Uniform, TypeInner::Struct { members, .. }) => {
                    self.block_types.insert(var.ty);
                    first_block.get_or_insert(handle);
                    // A pair's lowering gathers both stages' uniforms in one block: each
                    // stage declares the members it reads.
                    let uses = member_uses(module, request.info, handle);
                    let mut loose = Vec::new();
                    for (i, m) in members.iter().enumerate() {
                        let Some(&span) = uses.get(&(i as u32)) else {
                            loose.push(String::new());
                            continue;
                        };
                        let wanted = m.name.clone().unwrap_or_else(|| "uniform".into());
                        let name = names.claim(&wanted);
                        let m_inner = &module.types[m.ty].inner;
                        let decl = names::declaration(module, names, m_inner, &name)
                            .map_err(|w| Refusal::at(span, w))?;
                        let _ = writeln!(self.declarations, "uniform {decl};");
                        let (r, c) = rows(module, m_inner);
                        uniform_rows.push((r, c, span));
                        loose.push(name);
                    }
                    self.blocks.insert(handle, loose);
                }
                (AddressSpace::Uniform, inner) => {
                    first_block.get_or_insert(handle);
                    let name = names.claim(var.name.as_deref().unwrap_or("uniform"));
                    let decl = names::declaration(module, names, inner, &name)
                        .map_err(|w| Refusal::at_global(handle, w))?;
                    let _ = writeln!(self.declarations, "uniform {decl};");
                    let (r, c) = rows(module, inner);
                    uniform_rows.push((r, c, naga::Span::UNDEFINED));
                    self.blocks.insert(handle, vec![name]);
                }
                (
                    AddressSpace::Handle,
                    TypeInner::Image {
                        dim,
                        arrayed,
                        class,
                    },
                ) => {
                    let kind = match (dim, arrayed, class) {
                        (ImageDimension::D2, false, ImageClass::Sampled { kind: naga::ScalarKind::Float, multi: false }) => "sampler2D",
                        (ImageDimension::Cube, false, ImageClass::Sampled { kind: naga::ScalarKind::Float, multi: false }) => "samplerCube",
                        _ => {
                            return Err(Refusal::at_global(handle, Why::new(
                                "ES 1.00 has float 2D and cube textures only (no 3D, array, depth, integer, multisampled or storage textures)",
                                "use a sampler2D or samplerCube, or write GLSL ES 3.00",
                            )))
                        }
                    };
                    let wanted = var
                        .binding
                        .as_ref()
                        .and_then(|b| {
                            request
                                .interface
                                .samplers
                                .iter()
                                .find(|s| s.set == b.group && s.texture_binding == b.binding)
                        })
                        .map(|s| s.name.clone())
                        .or_else(|| var.name.clone())
                        .unwrap_or_else(|| "tex".into());
                    let name = names.claim(&wanted);
                    let _ = writeln!(self.declarations, "uniform {kind} {name};");
                    self.samplers.insert(handle, name);
                }
                _ => {}
            }
        }
        let limit = match stage {
            naga::ShaderStage::Vertex => VERTEX_UNIFORM_VECTORS,
            _ => FRAGMENT_UNIFORM_VECTORS,
        };
        check_count(
            &uniform_rows,
            limit,
            "uniform",
            "uniform vectors",
            first_block,
        )
    }

    pub fn is_block_type(&self, ty: Handle<naga::Type>) -> bool {
        self.block_types.contains(&ty)
    }

    /// The declarations of everything above, in the order they were met.
    pub fn declarations(&self) -> &str {
        &self.declarations
    }
}

fn varying_name(request: &Request<'_>, names: &mut Names, location: u32) -> String {
    let mapped = request
        .interface
        .varyings
        .iter()
        .find(|v| v.location == location)
        .filter(|_| request.legacy)
        .map(|v| v.name.clone());
    match mapped {
        Some(name) => names.claim(&name),
        None => names.claim_reserved(format!("halfway_location{location}")),
    }
}

/// Where the user's file declares the varying `name`: the legacy lowering keeps each varying
/// as a global of its name, declared where the source declares it; `otherwise` for other
/// inputs.
fn declared_at(module: &Module, name: &str, otherwise: naga::Span) -> naga::Span {
    module
        .global_variables
        .iter()
        .find(|(_, g)| g.name.as_deref() == Some(name))
        .map(|(h, _)| module.global_variables.get_span(h))
        .filter(|s| s.is_defined())
        .unwrap_or(otherwise)
}

fn argument_span(f: &naga::Function, index: u32) -> naga::Span {
    f.expressions
        .iter()
        .find(|(_, e)| matches!(e, naga::Expression::FunctionArgument(n) if *n == index))
        .map_or(naga::Span::UNDEFINED, |(h, _)| f.expressions.get_span(h))
}

/// The members of uniform block `block` that some function reads, each with the span of its
/// first read.
fn member_uses(
    module: &Module,
    info: &naga::valid::ModuleInfo,
    block: Handle<naga::GlobalVariable>,
) -> HashMap<u32, naga::Span> {
    let mut uses = HashMap::new();
    for (f, f_info) in crate::walk::functions_with_info(module, info) {
        let member = |h: Handle<naga::Expression>| match f.expressions[h] {
            naga::Expression::AccessIndex { base, index } => matches!(
                f.expressions[base],
                naga::Expression::GlobalVariable(g) if g == block
            )
            .then_some(index),
            _ => None,
        };
        for (h, e) in f.expressions.iter() {
            // naga's GLSL reader makes an access for every member of a block without an
            // instance name, read or not, at the block's declaration: only those read count,
            // and where they are read is the span of what reads them.
            for operand in crate::walk::expression_operands(e) {
                let Some(index) = member(operand).filter(|_| f_info[operand].ref_count > 0) else {
                    continue;
                };
                let span = f.expressions.get_span(h);
                let entry = uses.entry(index).or_insert(span);
                if !entry.is_defined() {
                    *entry = span;
                }
            }
        }
        // A member read by a statement only (`Load` is an expression: this is a store's or a
        // call's operand), at the access itself.
        for (h, _) in f.expressions.iter() {
            if let Some(index) = member(h).filter(|_| f_info[h].ref_count > 0) {
                uses.entry(index).or_insert(f.expressions.get_span(h));
            }
        }
    }
    uses
}

fn module_uses_derivatives(module: &Module) -> bool {
    crate::walk::functions(module).any(|f| {
        f.expressions
            .iter()
            .any(|(_, e)| matches!(e, naga::Expression::Derivative { .. }))
    })
}

/// The refusal of the fragment's position at the user's reads of it: the entry point's
/// argument has no place in a legacy source (the lowering made it), but the reads of the
/// private global the front end keeps it in (`gl_FragCoord`) do.
fn fragment_position_refusal(module: &Module, argument: naga::Span, why: Why) -> Refusal {
    let globals: Vec<_> = module
        .global_variables
        .iter()
        .filter(|(_, g)| {
            g.space == naga::AddressSpace::Private
                && g.name
                    .as_deref()
                    .is_some_and(|n| n.starts_with("gl_FragCoord"))
        })
        .map(|(h, _)| h)
        .collect();
    let mut spans = vec![argument];
    for f in crate::walk::functions(module) {
        spans.extend(f.expressions.iter().filter_map(|(h, e)| match e {
            naga::Expression::GlobalVariable(g) if globals.contains(g) => {
                Some(f.expressions.get_span(h))
            }
            _ => None,
        }));
    }
    Refusal::at_any(spans, globals.first().copied(), why)
}
