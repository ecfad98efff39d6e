//! Dead code the fold leaves behind, removed: branches on constant conditions, loops that
//! break at once, stores to locals nobody reads, statements with nothing left in them,
//! locals and named expressions that nothing uses. naga has no dead-code elimination
//! (`compact` drops unused arena items only, and keeps named expressions and every local
//! alive), so halfway writes it here; `naga::compact` runs afterwards for the arenas.

use std::collections::HashSet;

use naga::{
    Arena, Block, Expression, Function, Handle, LocalVariable, Span, Statement, SwitchValue,
};

use crate::walk;

/// Pushes Emit statements for `handles` (in order), leaving out the expressions naga wants
/// un-emitted (literals, constants, variables, arguments).
pub fn push_emits(
    block: &mut Block,
    handles: impl Iterator<Item = Handle<Expression>>,
    arena: &Arena<Expression>,
    span: Span,
) {
    let mut current: Option<(Handle<Expression>, Handle<Expression>)> = None;
    let flush = |block: &mut Block,
                 current: &mut Option<(Handle<Expression>, Handle<Expression>)>| {
        if let Some((first, last)) = current.take() {
            block.push(
                Statement::Emit(naga::Range::new_from_bounds(first, last)),
                span,
            );
        }
    };
    for h in handles {
        if arena[h].needs_pre_emit() {
            flush(block, &mut current);
        } else {
            match current.as_mut() {
                Some((_, last)) if last.index() + 1 == h.index() => *last = h,
                _ => {
                    flush(block, &mut current);
                    current = Some((h, h));
                }
            }
        }
    }
    flush(block, &mut current);
}

/// What pruning removed from one function.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Removed {
    /// `if`s and `switch`es resolved at compile time, loops that never ran.
    pub branches: usize,
    /// Stores into locals that nothing reads.
    pub stores: usize,
    /// Local variables removed.
    pub locals: usize,
}

/// Prunes `function` until nothing more goes.
pub fn prune_function(function: &mut Function) -> Removed {
    let mut removed = Removed::default();
    loop {
        let before = removed;
        let mut body = std::mem::take(&mut function.body);
        removed.branches += fold_branches(&mut body, &function.expressions);
        function.body = body;
        let (live, kept_locals) = liveness(function);
        let mut body = std::mem::take(&mut function.body);
        let dead = |arena: &Arena<Expression>, pointer| {
            local_root(arena, pointer).is_some_and(|l| !kept_locals.contains(&l))
        };
        removed.stores += drop_stores(&mut body, &function.expressions, &dead);
        trim(&mut body, &live, &function.expressions);
        function.body = body;
        if removed == before {
            removed.locals += drop_locals(function, &live, &kept_locals);
            return removed;
        }
    }
}

fn constant_bool(arena: &Arena<Expression>, h: Handle<Expression>) -> Option<bool> {
    match arena[h] {
        Expression::Literal(naga::Literal::Bool(b)) => Some(b),
        _ => None,
    }
}

fn constant_int(arena: &Arena<Expression>, h: Handle<Expression>) -> Option<i64> {
    match arena[h] {
        Expression::Literal(naga::Literal::I32(v)) => Some(v as i64),
        Expression::Literal(naga::Literal::U32(v)) => Some(v as i64),
        _ => None,
    }
}

/// Whether `block` holds a `break` that would leave an enclosing switch (one not inside a
/// nested loop or switch).
fn breaks_out(block: &Block) -> bool {
    let leaves = |around: &[walk::Enclosing]| {
        around.iter().all(|e| {
            matches!(
                e.nested,
                walk::Nested::Block | walk::Nested::Accept | walk::Nested::Reject
            )
        })
    };
    walk::find_statement(block, |statement, _, around| {
        (matches!(statement, Statement::Break) && leaves(around)).then_some(())
    })
    .is_some()
}

/// Replaces `if`/`switch` on constants by the taken branch and drops loops whose body starts
/// with `break`. Returns how many went.
fn fold_branches(block: &mut Block, arena: &Arena<Expression>) -> usize {
    let mut count = 0;
    let original = std::mem::take(block);
    for (mut stmt, span) in original.span_into_iter() {
        for child in walk::child_blocks_mut(&mut stmt) {
            count += fold_branches(child, arena);
        }
        match stmt {
            Statement::If {
                condition,
                accept,
                reject,
            } if constant_bool(arena, condition).is_some() => {
                count += 1;
                let taken = if constant_bool(arena, condition) == Some(true) {
                    accept
                } else {
                    reject
                };
                splice(block, taken);
            }
            Statement::Switch { selector, cases } if constant_int(arena, selector).is_some() => {
                let value = constant_int(arena, selector);
                let index = cases
                    .iter()
                    .position(|c| match c.value {
                        SwitchValue::I32(v) => Some(v as i64) == value,
                        SwitchValue::U32(v) => Some(v as i64) == value,
                        SwitchValue::Default => false,
                    })
                    .or_else(|| cases.iter().position(|c| c.value == SwitchValue::Default));
                let simple = index.is_some_and(|i| {
                    let mut body = cases[i].body.clone();
                    if matches!(body.last(), Some(Statement::Break)) {
                        body.cull(body.len() - 1..);
                    }
                    !cases[i].fall_through && !breaks_out(&body)
                });
                match index {
                    Some(i) if simple => {
                        count += 1;
                        let mut body = cases.into_iter().nth(i).map(|c| c.body).unwrap_or_default();
                        if matches!(body.last(), Some(Statement::Break)) {
                            body.cull(body.len() - 1..);
                        }
                        splice(block, body);
                    }
                    _ => block.push(Statement::Switch { selector, cases }, span),
                }
            }
            Statement::Loop { ref body, .. }
                if matches!(
                    body.iter().find(|s| !matches!(s, Statement::Emit(_))),
                    Some(Statement::Break)
                ) =>
            {
                count += 1;
            }
            stmt => block.push(stmt, span),
        }
        // Nothing after a terminator runs.
        if matches!(
            block.last(),
            Some(
                Statement::Return { .. } | Statement::Kill | Statement::Break | Statement::Continue
            )
        ) {
            break;
        }
    }
    count
}

fn splice(block: &mut Block, taken: Block) {
    for (stmt, span) in taken.span_into_iter() {
        block.push(stmt, span);
    }
}

/// The local a pointer expression is rooted at.
fn local_root(
    arena: &Arena<Expression>,
    mut h: Handle<Expression>,
) -> Option<Handle<LocalVariable>> {
    loop {
        match arena[h] {
            Expression::LocalVariable(l) => return Some(l),
            Expression::AccessIndex { base, .. } | Expression::Access { base, .. } => h = base,
            _ => return None,
        }
    }
}

/// The live expressions (reachable from the statements that stay) and the locals that
/// something live reads. A store into a local counts only once that local is read: the
/// least fixpoint, grown from nothing.
fn liveness(function: &Function) -> (HashSet<Handle<Expression>>, HashSet<Handle<LocalVariable>>) {
    let arena = &function.expressions;
    let mut kept: HashSet<Handle<LocalVariable>> = HashSet::new();
    loop {
        let mut roots = Vec::new();
        walk::each_statement(&function.body, &mut |stmt| {
            if let Statement::Store { pointer, .. } = stmt {
                if let Some(l) = local_root(arena, *pointer) {
                    if !kept.contains(&l) {
                        return;
                    }
                }
            }
            walk::statement_operands_mut(&mut stmt.clone(), &mut |h| roots.push(*h));
        });
        for (l, local) in function.local_variables.iter() {
            if kept.contains(&l) {
                roots.extend(local.init);
            }
        }
        let mut live = HashSet::new();
        while let Some(h) = roots.pop() {
            if live.insert(h) {
                roots.extend(walk::expression_operands(&arena[h]));
            }
        }
        let now: HashSet<_> = live
            .iter()
            .filter_map(|&h| match arena[h] {
                Expression::LocalVariable(l) => Some(l),
                _ => None,
            })
            .collect();
        if now == kept {
            return (live, kept);
        }
        kept = now;
    }
}

/// Emit ranges shrink to live expressions; statements with nothing left go.
fn trim(block: &mut Block, live: &HashSet<Handle<Expression>>, arena: &Arena<Expression>) {
    let original = std::mem::take(block);
    for (mut stmt, span) in original.span_into_iter() {
        if let Statement::Emit(range) = &stmt {
            push_emits(
                block,
                range.clone().filter(|h| live.contains(h)),
                arena,
                span,
            );
            continue;
        }
        for child in walk::child_blocks_mut(&mut stmt) {
            trim(child, live, arena);
        }
        let empty = |b: &Block| b.is_empty();
        match &stmt {
            Statement::Block(b) if empty(b) => {}
            Statement::If { accept, reject, .. } if empty(accept) && empty(reject) => {}
            _ => block.push(stmt, span),
        }
    }
}

/// Removes the locals nothing live uses, and the names of dead expressions (naga's
/// `compact` keeps every named expression alive). Returns how many locals went.
fn drop_locals(
    function: &mut Function,
    live: &HashSet<Handle<Expression>>,
    kept: &HashSet<Handle<LocalVariable>>,
) -> usize {
    function.named_expressions.retain(|h, _| live.contains(h));
    let old = std::mem::take(&mut function.local_variables);
    let mut map = vec![None; old.len()];
    let mut fresh = Arena::new();
    for (h, local) in old.iter() {
        if kept.contains(&h) {
            map[h.index()] = Some(fresh.append(local.clone(), old.get_span(h)));
        }
    }
    let removed = old.len() - fresh.len();
    function.local_variables = fresh;
    for (h, expr) in function.expressions.iter_mut() {
        if let Expression::LocalVariable(l) = expr {
            match map[l.index()] {
                Some(new) => *l = new,
                // Dead (nothing live reads it); `compact` drops it. Made harmless here so
                // that no handle points past the new arena.
                None if !live.contains(&h) => {
                    *expr = Expression::Literal(naga::Literal::Bool(false))
                }
                None => {}
            }
        }
    }
    removed
}

/// The expression a pointer's access chain starts at, and the dynamic indices along it.
fn pointer_root(
    arena: &Arena<Expression>,
    mut h: Handle<Expression>,
) -> (Handle<Expression>, Vec<Handle<Expression>>) {
    let mut indices = Vec::new();
    loop {
        match arena[h] {
            Expression::AccessIndex { base, .. } => h = base,
            Expression::Access { base, index } => {
                indices.push(index);
                h = base;
            }
            _ => return (h, indices),
        }
    }
}

/// The private global a store writes into, if it writes into one.
fn stored_private(
    module_globals: &Arena<naga::GlobalVariable>,
    arena: &Arena<Expression>,
    pointer: Handle<Expression>,
) -> Option<Handle<naga::GlobalVariable>> {
    match arena[pointer_root(arena, pointer).0] {
        Expression::GlobalVariable(g) if module_globals[g].space == naga::AddressSpace::Private => {
            Some(g)
        }
        _ => None,
    }
}

/// Removes every store into a private global that no function reads (a store's own pointer
/// is no read; a call's pointer argument is). naga's front ends pass varyings through such
/// globals, so this is how an input nothing reads becomes an unused argument. Returns how
/// many stores went; run [`prune_function`] afterwards for what they fed.
pub fn drop_unread_privates(module: &mut naga::Module) -> usize {
    let globals = &module.global_variables;
    let mut read = HashSet::new();
    for function in walk::functions(module) {
        let arena = &function.expressions;
        let mut roots = Vec::new();
        walk::each_statement(&function.body, &mut |stmt| match stmt {
            Statement::Store { pointer, value }
                if stored_private(globals, arena, *pointer).is_some() =>
            {
                roots.push(*value);
                roots.extend(pointer_root(arena, *pointer).1);
            }
            _ => walk::statement_operands_mut(&mut stmt.clone(), &mut |h| roots.push(*h)),
        });
        let mut seen = HashSet::new();
        while let Some(h) = roots.pop() {
            if seen.insert(h) {
                if let Expression::GlobalVariable(g) = arena[h] {
                    read.insert(g);
                }
                roots.extend(walk::expression_operands(&arena[h]));
            }
        }
    }
    let mut count = 0;
    let globals = &module.global_variables;
    let unread = |arena: &Arena<Expression>, pointer| {
        stored_private(globals, arena, pointer).is_some_and(|g| !read.contains(&g))
    };
    for (_, function) in module.functions.iter_mut() {
        count += drop_stores(&mut function.body, &function.expressions, &unread);
    }
    for ep in module.entry_points.iter_mut() {
        count += drop_stores(&mut ep.function.body, &ep.function.expressions, &unread);
    }
    count
}

/// Removes the stores (nested ones included) whose pointer `gone` picks; returns how many
/// went.
fn drop_stores(
    block: &mut Block,
    arena: &Arena<Expression>,
    gone: &dyn Fn(&Arena<Expression>, Handle<Expression>) -> bool,
) -> usize {
    let mut count = 0;
    let original = std::mem::take(block);
    for (mut stmt, span) in original.span_into_iter() {
        if let Statement::Store { pointer, .. } = stmt {
            if gone(arena, pointer) {
                count += 1;
                continue;
            }
        }
        for child in walk::child_blocks_mut(&mut stmt) {
            count += drop_stores(child, arena, gone);
        }
        block.push(stmt, span);
    }
    count
}
