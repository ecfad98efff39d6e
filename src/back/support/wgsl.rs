//! What naga's WGSL writer cannot write, or writes in a form naga's own WGSL parser does not
//! read back: the WGSL specification's nesting limit, the parser's recursion limit on types
//! and expressions, `override` initializers the writer panics on, and what WebGPU lacks (1D
//! textures, `f64`, immediate data, subgroup operations without `enable subgroups;`).

use std::ops::Range;

use naga::valid::ModuleInfo;
use naga::TypeInner;
use naga::{Block, Expression, GlobalVariable, Handle, ImageClass, ImageDimension, Module};

use super::{expression_span, f64_use, Subject};
use crate::diagnostic::Diagnostic;
use crate::walk::{self, Nested};

/// WGSL's "maximum nesting depth of brace-enclosed statements in a function".
pub const WGSL_BRACE_NESTING: usize = 127;

/// Deepest array-in-array type naga's WGSL parser reads back (it stops at a recursion depth
/// of 200, of which the declaration around the type uses a few).
pub const WGSL_TYPE_NESTING: usize = 190;

/// Deepest expression the WGSL writer may write: it parenthesises every binary operation,
/// and naga's WGSL parser stops at a recursion depth of 200, of which each parenthesised
/// level takes more than one.
pub const WGSL_EXPRESSION_NESTING: usize = 64;

/// The first of these that `subject` holds, refused.
pub(super) fn check(subject: &Subject<'_>) -> Result<(), Diagnostic> {
    let module = subject.module;
    if let Some((global, name, missing)) = one_d_texture(module) {
        return Err(subject.refuse(
            subject.declaration_or_use(global),
            format!("WGSL has no {missing}: `{name}` cannot be written as WGSL"),
            "use a 2D texture of height 1 (or a 2D array) in the source, or another target",
        ));
    }
    subject.refuse_found(
        f64_use(module, subject.info),
        "WGSL has no 64-bit floating point (`f64`)",
        "WebGPU has none (naga reads `f64` only as a native wgpu extension); use 32-bit floats; SPIR-V, GLSL 4.50 and HLSL output can hold doubles",
    )?;
    if let Some((global, name)) = immediate_data(module) {
        return Err(subject.refuse(
            subject.declaration_or_use(global),
            format!("WGSL has no immediate data (push constants): `{name}` cannot be written as WGSL"),
            "WebGPU has no `var<immediate>` (naga reads it only as a native wgpu extension); use a uniform buffer in the source, or another target",
        ));
    }
    subject.refuse_found(
        subgroup_operation(module),
        "WGSL output cannot hold subgroup operations",
        "WebGPU needs `enable subgroups;` for them, which naga's WGSL writer does not write and naga's WGSL reader does not yet take (\"the `subgroups` enable-extension is not yet supported\"); SPIR-V 1.3, MSL, GLSL and HLSL output can hold them",
    )?;
    subject.refuse_found(
        walk::functions(module).find_map(|f| too_deep(&f.body)),
        format!("WGSL allows at most {WGSL_BRACE_NESTING} nested blocks in a function, and this statement is deeper"),
        "the limit is the WGSL specification's (section 2.4, Limits); SPIR-V, MSL, GLSL and HLSL output can hold it",
    )?;
    subject.refuse_found(
        override_expression(module),
        "naga's WGSL writer cannot write this `override`'s initializer: only a literal or another constant",
        "naga stops on an operator in an override's initializer (it would panic); give the override a literal default, or make it a `const`",
    )?;
    subject.refuse_found(
        deep_expression(module, subject.info),
        format!("WGSL cannot read back expressions nested more than {WGSL_EXPRESSION_NESTING} deep, and this one is deeper"),
        "naga's WGSL writer puts every operation of a chain in parentheses, and its parser stops at that depth; split the expression with local variables",
    )?;
    subject.refuse_found(
        deep_type(module),
        format!("WGSL cannot read back array types nested more than {WGSL_TYPE_NESTING} deep, and this one is deeper"),
        "naga's WGSL parser stops at that depth; SPIR-V, MSL, GLSL and HLSL output can hold it",
    )?;
    Ok(())
}

/// The first global in immediate data (Vulkan's push constants): its handle and its name.
fn immediate_data(module: &Module) -> Option<(Handle<GlobalVariable>, &str)> {
    module
        .global_variables
        .iter()
        .find(|(_, var)| var.space == naga::AddressSpace::Immediate)
        .map(|(h, var)| {
            // A GLSL block without an instance name is a global named after its block type.
            let name = var.name.as_deref().or(module.types[var.ty].name.as_deref());
            (h, name.unwrap_or("(unnamed)"))
        })
}

/// The first global whose texture type WGSL lacks: its handle, its name and what it is.
fn one_d_texture(module: &Module) -> Option<(Handle<GlobalVariable>, &str, &'static str)> {
    module.global_variables.iter().find_map(|(h, var)| {
        let inner = match module.types[var.ty].inner {
            TypeInner::BindingArray { base, .. } => &module.types[base].inner,
            ref other => other,
        };
        let TypeInner::Image {
            dim: ImageDimension::D1,
            arrayed,
            class,
        } = *inner
        else {
            return None;
        };
        let missing = match (arrayed, class) {
            (_, ImageClass::Depth { .. }) => "1D depth texture (`texture_depth_1d`)",
            (true, ImageClass::Storage { .. }) => {
                "1D-array storage texture (`texture_storage_1d_array`)"
            }
            (true, _) => "1D-array texture (`texture_1d_array`)",
            (false, _) => return None,
        };
        Some((h, var.name.as_deref().unwrap_or("(unnamed)"), missing))
    })
}

/// The first subgroup operation (ballot, collective operation, gather) of any function: where
/// it is, or `Some(None)` where it has no span.
fn subgroup_operation(module: &Module) -> Option<Option<Range<usize>>> {
    walk::functions(module).find_map(|f| {
        walk::find_statement(&f.body, |statement, span, around| {
            matches!(
                statement,
                naga::Statement::SubgroupBallot { .. }
                    | naga::Statement::SubgroupCollectiveOperation { .. }
                    | naga::Statement::SubgroupGather { .. }
            )
            .then(|| {
                span.to_range()
                    .or_else(|| around.iter().rev().find_map(|e| e.span.to_range()))
            })
        })
    })
}

/// The span of the first statement that the WGSL writer puts more than
/// [`WGSL_BRACE_NESTING`] braces deep in a function whose body is `block`; for a statement
/// without a span of its own, that of the nearest statement around it that has one.
fn too_deep(block: &Block) -> Option<Option<Range<usize>>> {
    // The braces the writer opens for each kind of nested block: `loop {` and, inside it,
    // `continuing {`; `switch x {` and `case n: {`.
    let braces = |nested: Nested| match nested {
        Nested::Continuing | Nested::Case => 2,
        Nested::Block | Nested::Accept | Nested::Reject | Nested::Body => 1,
    };
    walk::find_statement(block, |_, span, around| {
        let level = 1 + around.iter().map(|e| braces(e.nested)).sum::<usize>();
        (level > WGSL_BRACE_NESTING).then(|| {
            span.to_range()
                .or_else(|| around.iter().rev().find_map(|e| e.span.to_range()))
        })
    })
}

/// The first `override` whose initializer naga's WGSL writer cannot write: anything but
/// literals, constants, other overrides and their compositions.
fn override_expression(module: &Module) -> Option<Option<Range<usize>>> {
    // An expression's operands come before it in the arena (naga's validator requires it), so
    // one pass in order decides each from its operands.
    let mut writable = Vec::with_capacity(module.global_expressions.len());
    for (_, e) in module.global_expressions.iter() {
        writable.push(match e {
            Expression::Literal(_)
            | Expression::Constant(_)
            | Expression::Override(_)
            | Expression::ZeroValue(_) => true,
            Expression::Compose { .. } | Expression::Splat { .. } => walk::expression_operands(e)
                .iter()
                .all(|o| writable.get(o.index()) == Some(&true)),
            _ => false,
        });
    }
    module
        .overrides
        .iter()
        .find(|(_, o)| {
            o.init
                .is_some_and(|init| writable.get(init.index()) != Some(&true))
        })
        .map(|(h, _)| module.overrides.get_span(h).to_range())
}

/// The first expression nested deeper than [`WGSL_EXPRESSION_NESTING`] as the WGSL writer
/// writes it: operands used more than once get a `let` of their own and start again at 0.
fn deep_expression(module: &Module, info: &ModuleInfo) -> Option<Option<Range<usize>>> {
    for (f, fun_info) in walk::functions_with_info(module, info) {
        let mut depth = vec![0usize; f.expressions.len()];
        for (h, e) in f.expressions.iter() {
            let inline = |o: &Handle<Expression>| {
                let i = o.index();
                if i < h.index() && fun_info[*o].ref_count <= 1 {
                    depth[i]
                } else {
                    0
                }
            };
            let d = 1 + walk::expression_operands(e)
                .iter()
                .map(inline)
                .max()
                .unwrap_or(0);
            if d > WGSL_EXPRESSION_NESTING {
                return Some(expression_span(f, h));
            }
            depth[h.index()] = d;
        }
    }
    None
}

/// A type nested deeper than [`WGSL_TYPE_NESTING`] as WGSL writes it (`array<array<...>>`;
/// structs are written by name and do not nest), and its span.
fn deep_type(module: &Module) -> Option<Option<Range<usize>>> {
    let mut depth: Vec<usize> = Vec::with_capacity(module.types.len());
    for (handle, ty) in module.types.iter() {
        let d = match ty.inner {
            TypeInner::Array { base, .. }
            | TypeInner::BindingArray { base, .. }
            | TypeInner::Pointer { base, .. } => 1 + depth[base.index()],
            TypeInner::Vector { .. }
            | TypeInner::Matrix { .. }
            | TypeInner::Atomic(_)
            | TypeInner::ValuePointer { .. } => 2,
            _ => 1,
        };
        if d > WGSL_TYPE_NESTING {
            return Some(module.types.get_span(handle).to_range());
        }
        depth.push(d);
    }
    None
}
