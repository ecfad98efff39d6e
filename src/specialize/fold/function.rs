//! One function's expression arena rebuilt in order ([`Rebuild`]), each expression through
//! naga's constant evaluator (loads of fixed uniforms replaced by their values first, the
//! identities tried next), and its statements remapped onto the new arena.

use std::ops::Range;

use naga::proc::{ExpressionKindTracker, Layouter};
use naga::{Arena, Block, Expression, Function, Handle, Module, Statement, Type, TypeInner};

use super::rebuild::Rebuild;
use super::{identities, member_path, member_type, Fixed, Root};
use crate::walk;

/// Folds `function` (whose validation result is `info`) with the `fixed` values.
pub(super) fn fold_function(
    module: &mut Module,
    function: &mut Function,
    info: &naga::valid::FunctionInfo,
    fixed: &Fixed,
    layouter: &mut Layouter,
) -> Result<(), String> {
    let old = std::mem::take(&mut function.expressions);
    let mut rebuild = Rebuild {
        module,
        arena: Arena::new(),
        tracker: ExpressionKindTracker::new(),
        layouter,
    };
    let mut map: Vec<Handle<Expression>> = Vec::with_capacity(old.len());
    let mut born: Vec<Range<u32>> = Vec::with_capacity(old.len());
    for (old_h, expr) in old.iter() {
        let span = old.get_span(old_h);
        let start = rebuild.arena.len() as u32;
        let mut new_h = None;
        if let Expression::Load { pointer } = *expr {
            if let Some((global, mut path)) = uniform_path(rebuild.module, &old, pointer) {
                let ty = pointee_type(rebuild.module, &function.arguments, global, &path);
                new_h = ty.and_then(|ty| rebuild.uniform_value(fixed, global, &mut path, ty, span));
            }
        }
        // A scalar constant (what `process_overrides` makes of an override) is inlined as its
        // literal, so that branches on it resolve.
        if let Expression::Constant(c) = *expr {
            let init = rebuild.module.constants[c].init;
            if let Expression::Literal(l) = rebuild.module.global_expressions[init] {
                new_h = Some(rebuild.eval(Expression::Literal(l), span));
            }
        }
        let new_h = match new_h {
            Some(h) => h,
            None => {
                let mut expr = expr.clone();
                walk::expression_operands_mut(&mut expr, &mut |h| *h = map[h.index()]);
                match identities::simplify(&mut rebuild, &expr, info, &old, old_h) {
                    Some(h) => h,
                    None => rebuild.eval(expr, span),
                }
            }
        };
        map.push(new_h);
        born.push(start..rebuild.arena.len() as u32);
    }
    let Rebuild { arena, .. } = rebuild;
    let mut body = std::mem::take(&mut function.body);
    let handles: Vec<Handle<Expression>> = arena.iter().map(|(h, _)| h).collect();
    remap_block(&mut body, &map, &born, &handles, &arena);
    function.body = body;
    function.expressions = arena;
    for (_, local) in function.local_variables.iter_mut() {
        if let Some(init) = local.init.as_mut() {
            *init = map[init.index()];
        }
    }
    let named = std::mem::take(&mut function.named_expressions);
    for (h, name) in named {
        function.named_expressions.insert(map[h.index()], name);
    }
    Ok(())
}

/// The uniform global (or pointer argument) and member path a pointer expression reaches
/// through constant member indices, if any.
fn uniform_path(
    module: &Module,
    arena: &Arena<Expression>,
    pointer: Handle<Expression>,
) -> Option<(Root, Vec<u32>)> {
    let (base, path) = member_path(arena, pointer);
    match arena[base] {
        Expression::GlobalVariable(g)
            if module.global_variables[g].space == naga::AddressSpace::Uniform =>
        {
            Some((Root::Global(g), path))
        }
        Expression::FunctionArgument(i) => Some((Root::Argument(i), path)),
        _ => None,
    }
}

/// The type a uniform global's (or pointer argument's) member path points at.
fn pointee_type(
    module: &Module,
    arguments: &[naga::FunctionArgument],
    root: Root,
    path: &[u32],
) -> Option<Handle<Type>> {
    let ty = match root {
        Root::Global(g) => module.global_variables[g].ty,
        Root::Argument(i) => match module.types[arguments.get(i as usize)?.ty].inner {
            TypeInner::Pointer { base, .. } => base,
            _ => return None,
        },
    };
    member_type(module, ty, path)
}

/// Remaps the statements' handles (`map`: old handle index → new handle). An Emit range covers
/// what its old expressions were rebuilt into (`born`: old handle index → the new arena's
/// indices it made; `handles`: the new arena's handles by index), less what needs no
/// emitting (literals, constants).
fn remap_block(
    block: &mut Block,
    map: &[Handle<Expression>],
    born: &[Range<u32>],
    handles: &[Handle<Expression>],
    arena: &Arena<Expression>,
) {
    let original = std::mem::take(block);
    for (mut stmt, span) in original.span_into_iter() {
        if let Statement::Emit(range) = &stmt {
            let (mut lo, mut hi) = (u32::MAX, 0);
            for h in range.clone() {
                let r = &born[h.index()];
                if r.start < r.end {
                    lo = lo.min(r.start);
                    hi = hi.max(r.end);
                }
            }
            crate::specialize::prune::push_emits(
                block,
                (lo..hi).map(|i| handles[i as usize]),
                arena,
                span,
            );
            continue;
        }
        walk::statement_operands_mut(&mut stmt, &mut |h| *h = map[h.index()]);
        for child in walk::child_blocks_mut(&mut stmt) {
            remap_block(child, map, born, handles, arena);
        }
        block.push(stmt, span);
    }
}
