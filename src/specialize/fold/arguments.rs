//! Constants passed down by pointer. glslang writes a call's `in` struct argument as a local
//! the caller fills and passes by pointer; when that local holds only constants at the call,
//! and the callee is called from nowhere else and never writes through the pointer, the
//! callee may fold what it reads through it as if it were a fixed uniform.

use std::collections::HashMap;

use naga::{
    Arena, Expression, Function, Handle, LocalVariable, Module, Statement, Type, TypeInner,
};

use super::{member_path, member_type, values, Fixed, Root};
use crate::walk;

/// How many call statements name each function.
pub(super) fn call_counts(module: &Module) -> HashMap<Handle<Function>, usize> {
    let mut counts = HashMap::new();
    for function in walk::functions(module) {
        walk::each_statement(&function.body, &mut |stmt| {
            if let Statement::Call { function, .. } = stmt {
                *counts.entry(*function).or_insert(0) += 1;
            }
        });
    }
    counts
}

/// For each call in `caller`'s top-level body to a function (of `functions`) called only
/// there: the pointer arguments that point at a local holding constants at the call (every
/// store into it comes before the call, in the same block, and stores a constant; the callee
/// never writes through the pointer). Those become fixed leaves of the callee's argument, in
/// `passed`.
pub(super) fn passed(
    module: &Module,
    functions: &Arena<Function>,
    caller: &Function,
    calls: &HashMap<Handle<Function>, usize>,
    passed: &mut HashMap<Handle<Function>, Fixed>,
) {
    let arena = &caller.expressions;
    for (at, stmt) in caller.body.iter().enumerate() {
        let Statement::Call {
            function,
            arguments,
            ..
        } = stmt
        else {
            continue;
        };
        if calls.get(function) != Some(&1) {
            continue;
        }
        let callee = &functions[*function];
        let mut fixed = Fixed::default();
        for (i, &arg) in arguments.iter().enumerate() {
            let Expression::LocalVariable(local) = arena[arg] else {
                continue;
            };
            if writes_through(callee, i as u32) || !stored_only_before(caller, local, at, arg) {
                continue;
            }
            stored_constants(
                module,
                caller,
                local,
                at,
                Root::Argument(i as u32),
                &mut fixed,
            );
        }
        if !fixed.leaves.is_empty() {
            passed.insert(*function, fixed);
        }
    }
}

/// Records, as leaves under `root`, the constants the top-level statements of `caller` before
/// `at` store into `local` (a later store to a member replaces what an earlier one left there;
/// a store of what is no constant leaves the member unfixed).
fn stored_constants(
    module: &Module,
    caller: &Function,
    local: Handle<LocalVariable>,
    at: usize,
    root: Root,
    fixed: &mut Fixed,
) {
    let arena = &caller.expressions;
    for prior in &caller.body[..at] {
        let Statement::Store { pointer, value } = *prior else {
            continue;
        };
        let Some((root_local, path)) = local_path(arena, pointer) else {
            continue;
        };
        if root_local != local {
            continue;
        }
        let Some(ty) = member_type(module, caller.local_variables[local].ty, &path) else {
            continue;
        };
        fixed
            .leaves
            .retain(|(r, p), _| !(*r == root && p.starts_with(&path)));
        let mut path = path.clone();
        if !leaves_of(module, arena, value, ty, root, &mut path, fixed) {
            fixed
                .leaves
                .retain(|(r, p), _| !(*r == root && p.starts_with(&path)));
        }
    }
}

/// The local and member path a pointer reaches through constant member indices.
fn local_path(
    arena: &Arena<Expression>,
    pointer: Handle<Expression>,
) -> Option<(Handle<LocalVariable>, Vec<u32>)> {
    let (base, path) = member_path(arena, pointer);
    match arena[base] {
        Expression::LocalVariable(l) => Some((l, path)),
        _ => None,
    }
}

/// Whether every store into `local` is a top-level statement before `at`, and the only call
/// it is passed to is the one at `at` (as `arg`).
fn stored_only_before(
    caller: &Function,
    local: Handle<LocalVariable>,
    at: usize,
    arg: Handle<Expression>,
) -> bool {
    let arena = &caller.expressions;
    let rooted = |h: Handle<Expression>| local_path(arena, h).is_some_and(|(l, _)| l == local);
    let mut ok = true;
    for (i, stmt) in caller.body.iter().enumerate() {
        let top_level_prior = i < at;
        let mut check = |stmt: &Statement| match stmt {
            Statement::Store { pointer, .. } if rooted(*pointer) && !top_level_prior => ok = false,
            Statement::Call { arguments, .. }
                if arguments.iter().any(|&a| rooted(a))
                    && !(i == at
                        && arguments.contains(&arg)
                        && arguments.iter().filter(|&&a| rooted(a)).count() == 1) =>
            {
                ok = false
            }
            Statement::Atomic { pointer, .. } if rooted(*pointer) => ok = false,
            _ => {}
        };
        check(stmt);
        for (_, child) in walk::child_blocks(stmt) {
            walk::each_statement(child, &mut |s| {
                if let Statement::Store { pointer, .. } = s {
                    if rooted(*pointer) {
                        ok = false;
                    }
                }
                if let Statement::Call { arguments, .. } = s {
                    if arguments.iter().any(|&a| rooted(a)) {
                        ok = false;
                    }
                }
            });
        }
    }
    ok
}

/// Whether `function` may write through its argument `index` (a store, an atomic, or passing
/// it on).
fn writes_through(function: &Function, index: u32) -> bool {
    let arena = &function.expressions;
    let rooted = |mut h: Handle<Expression>| loop {
        match arena[h] {
            Expression::FunctionArgument(i) => return i == index,
            Expression::AccessIndex { base, .. } | Expression::Access { base, .. } => h = base,
            _ => return false,
        }
    };
    let mut writes = false;
    walk::each_statement(&function.body, &mut |stmt| match stmt {
        Statement::Store { pointer, .. } | Statement::Atomic { pointer, .. } => {
            writes |= rooted(*pointer)
        }
        Statement::Call { arguments, .. } => writes |= arguments.iter().any(|&a| rooted(a)),
        _ => {}
    });
    writes
}

/// Records the constant `h` of type `ty` as leaves under `root`/`path`; false when `h` is no
/// constant this understands.
fn leaves_of(
    module: &Module,
    arena: &Arena<Expression>,
    h: Handle<Expression>,
    ty: Handle<Type>,
    root: Root,
    path: &mut Vec<u32>,
    out: &mut Fixed,
) -> bool {
    if let TypeInner::Struct { ref members, .. } = module.types[ty].inner {
        let parts: Vec<Option<Handle<Expression>>> = match arena[h] {
            Expression::Compose { ref components, .. } => {
                components.iter().map(|c| Some(*c)).collect()
            }
            Expression::ZeroValue(_) => vec![None; members.len()],
            _ => return false,
        };
        for (i, (member, part)) in members.iter().zip(parts).enumerate() {
            path.push(i as u32);
            let ok = match part {
                Some(part) => leaves_of(module, arena, part, member.ty, root, path, out),
                None => match values::zeros(module, member.ty) {
                    Some(zeros) => {
                        out.leaves.insert((root, path.clone()), zeros);
                        true
                    }
                    None => false,
                },
            };
            path.pop();
            if !ok {
                return false;
            }
        }
        return true;
    }
    match values::scalars(module, arena, h) {
        Some(values) => {
            out.leaves.insert((root, path.clone()), values);
            true
        }
        None => false,
    }
}
