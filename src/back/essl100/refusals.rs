//! What GLSL ES 1.00 cannot express, refused where the user's file says it. The writer finds
//! each case where it would have to write it (its shape recognition decides what it can
//! write: a loop is Appendix A's `for` or it is not), so a refusal is never a guess made
//! apart from the writing; this file turns them into diagnostics located through the
//! module's spans and the input's span maps.

use std::ops::Range;

use naga::{Expression, GlobalVariable, Handle, Module, Span, Type};

use crate::diagnostic::{Diagnostic, SpanMap};
use crate::walk;

/// Why something cannot be written, before it is placed: the message and what to do instead.
#[derive(Clone, Debug)]
pub(crate) struct Why {
    pub message: String,
    pub note: String,
}

impl Why {
    pub fn new(message: impl Into<String>, note: impl Into<String>) -> Why {
        Why {
            message: message.into(),
            note: note.into(),
        }
    }
}

/// Where in the module the refused construct is.
#[derive(Clone, Debug)]
enum Place {
    Span(Span),
    /// The first of these that maps to the user's file.
    Spans(Vec<Span>),
    Type(Handle<Type>),
    Global(Handle<GlobalVariable>),
    Nowhere,
}

/// A refusal with its place in the module; [`Refusal::located`] places it in the user's file.
#[derive(Clone, Debug)]
pub(crate) struct Refusal {
    place: Place,
    why: Why,
    /// Where to point when no span of `place` maps.
    fallback: Option<Handle<GlobalVariable>>,
}

impl Refusal {
    pub fn at(span: Span, why: Why) -> Refusal {
        Refusal {
            place: Place::Span(span),
            why,
            fallback: None,
        }
    }

    /// At the first of `spans` that maps into the user's file, else at `global`.
    pub fn at_any(spans: Vec<Span>, global: Option<Handle<GlobalVariable>>, why: Why) -> Refusal {
        Refusal {
            place: Place::Spans(spans),
            why,
            fallback: global,
        }
    }

    pub fn at_type(ty: Handle<Type>, why: Why) -> Refusal {
        Refusal {
            place: Place::Type(ty),
            why,
            fallback: None,
        }
    }

    pub fn at_global(global: Handle<GlobalVariable>, why: Why) -> Refusal {
        Refusal {
            place: Place::Global(global),
            why,
            fallback: None,
        }
    }

    pub fn nowhere(why: Why) -> Refusal {
        Refusal {
            place: Place::Nowhere,
            why,
            fallback: None,
        }
    }

    /// The diagnostic: `file`, the span in the user's file where one maps there.
    pub fn located(self, file: &str, module: &Module, map_span: SpanMap<'_>) -> Diagnostic {
        let mut candidates: Vec<Range<usize>> = match self.place {
            Place::Span(span) => span.to_range().into_iter().collect(),
            Place::Spans(spans) => spans.iter().filter_map(|s| s.to_range()).collect(),
            Place::Type(ty) => module.types.get_span(ty).to_range().into_iter().collect(),
            Place::Global(global) => global_spans(module, global),
            Place::Nowhere => Vec::new(),
        };
        if let Some(global) = self.fallback {
            candidates.extend(global_spans(module, global));
        }
        let diag = Diagnostic::error(file, format!("GLSL ES 1.00 output: {}", self.why.message))
            .with_note(self.why.note);
        match candidates.into_iter().find_map(map_span) {
            Some(span) => diag.with_span(span),
            None => diag,
        }
    }
}

/// A global's declaration, then its uses: a module read from SPIR-V gives declarations no
/// source line, and the legacy lowering's uniform block is its own text, not the user's.
fn global_spans(module: &Module, global: Handle<GlobalVariable>) -> Vec<Range<usize>> {
    let mut spans: Vec<Range<usize>> = module
        .global_variables
        .get_span(global)
        .to_range()
        .into_iter()
        .collect();
    for f in walk::functions(module) {
        let named: Vec<Handle<Expression>> = f
            .expressions
            .iter()
            .filter(|(_, e)| matches!(e, Expression::GlobalVariable(g) if *g == global))
            .map(|(h, _)| h)
            .collect();
        spans.extend(
            f.expressions
                .iter()
                .filter(|(h, e)| {
                    named.contains(h)
                        || walk::expression_operands(e)
                            .iter()
                            .any(|o| named.contains(o))
                })
                .filter_map(|(h, _)| f.expressions.get_span(h).to_range()),
        );
    }
    spans
}

/// What no part of a GLSL ES 1.00 file can hold, refused before anything is written.
pub(super) fn check_module(module: &Module, entry: &naga::EntryPoint) -> Result<(), Refusal> {
    // Overrides arrive with their declared defaults applied (`back/overrides.rs`, for every
    // target but WGSL), so ES 1.00, which has no specialisation constants, writes the values.
    if !matches!(
        entry.stage,
        naga::ShaderStage::Vertex | naga::ShaderStage::Fragment
    ) {
        return Err(Refusal::nowhere(Why::new(
            format!(
                "ES 1.00 has vertex and fragment shaders only, not {:?}",
                entry.stage
            ),
            "write GLSL ES 3.10 (--glsl-version 310es) for compute shaders",
        )));
    }
    for (handle, var) in module.global_variables.iter() {
        let what = match var.space {
            naga::AddressSpace::Storage { .. } => "storage buffers",
            naga::AddressSpace::WorkGroup => "workgroup memory",
            naga::AddressSpace::Immediate => "push constants",
            _ => continue,
        };
        return Err(Refusal::at_global(
            handle,
            Why::new(
                format!("ES 1.00 has no {what}"),
                "ES 1.00 has uniforms, attributes and varyings only; write GLSL ES 3.10 or SPIR-V",
            ),
        ));
    }
    Ok(())
}
