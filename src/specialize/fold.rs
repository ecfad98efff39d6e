//! Fixed uniforms become constants, and naga's constant evaluator folds what follows.
//!
//! Each function's expression arena is rebuilt in order (naga's own
//! `process_overrides` works the same way, but only for `override`s, and privately): a
//! `Load` of a fixed uniform becomes a constant `Compose` of literals, every other expression
//! gets its operands remapped and goes through [`ConstantEvaluator::try_eval_and_append`],
//! which folds it when its operands are constant. naga's evaluator folds only all-constant
//! expressions; the identities that make a term vanish (`x + 0`, `x * 1`, `x * 0`, `0 / x`,
//! `pow(x, 1)`, `select` and `&&`/`||` on a constant) are applied here first.
//! `x * 0 = 0` and `0 / x = 0` assume finite, non-zero `x`, which holds for every shader
//! quantity they meet in a lighting model (a distance, a clamped dot product, a colour).

use std::collections::HashMap;
use std::ops::Range;

use naga::proc::{ConstantEvaluator, Emitter, ExpressionKind, ExpressionKindTracker, Layouter};
use naga::{
    Arena, BinaryOperator, Block, Expression, Function, GlobalVariable, Handle, Literal,
    MathFunction, Module, Scalar, ScalarKind, Span, Statement, Type, TypeInner,
};

use crate::walk;

/// What a fixed value hangs from: a uniform global, or (inside one function) a pointer
/// argument whose only caller passes a local holding constants.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Root {
    /// A global variable (a uniform).
    Global(Handle<GlobalVariable>),
    /// A function argument, by index (a constant pointer passed down).
    Argument(u32),
}

/// The fixed values: leaves by root and member path (struct member indices from the root's
/// type down), components in column-major order.
#[derive(Clone, Debug, Default)]
pub struct Fixed {
    /// Fixed values by root and member path, components in order.
    pub leaves: HashMap<(Root, Vec<u32>), Vec<f64>>,
}

/// Folds every function and entry point of `module`. `info` is `module`'s validation result
/// (the expression types the identities need).
pub fn fold_module(
    module: &mut Module,
    info: &naga::valid::ModuleInfo,
    fixed: &Fixed,
) -> Result<(), String> {
    let mut layouter = Layouter::default();
    layouter
        .update(module.to_ctx())
        .map_err(|e| e.to_string())?;
    let calls = call_counts(module);
    // Callers first (naga's functions call only earlier ones), so that what a caller passes
    // is folded before its callee is.
    let mut passed: HashMap<Handle<Function>, Fixed> = HashMap::new();
    let mut entry_points = std::mem::take(&mut module.entry_points);
    for (i, ep) in entry_points.iter_mut().enumerate() {
        fold_function(
            module,
            &mut ep.function,
            info.get_entry_point(i),
            fixed,
            &mut layouter,
        )?;
        arguments_passed(module, &ep.function, &calls, &mut passed);
    }
    module.entry_points = entry_points;
    let mut functions = std::mem::take(&mut module.functions);
    let handles: Vec<_> = functions.iter().map(|(h, _)| h).rev().collect();
    for handle in handles {
        let mut own = fixed.clone();
        if let Some(args) = passed.remove(&handle) {
            own.leaves.extend(args.leaves);
        }
        fold_function(
            module,
            &mut functions[handle],
            &info[handle],
            &own,
            &mut layouter,
        )?;
        arguments_passed_in(module, &functions, handle, &calls, &mut passed);
    }
    module.functions = functions;
    Ok(())
}

/// How many call statements name each function.
fn call_counts(module: &Module) -> HashMap<Handle<Function>, usize> {
    let mut counts = HashMap::new();
    let bodies = module
        .functions
        .iter()
        .map(|(_, f)| &f.body)
        .chain(module.entry_points.iter().map(|ep| &ep.function.body));
    for body in bodies {
        walk::each_statement(body, &mut |stmt| {
            if let Statement::Call { function, .. } = stmt {
                *counts.entry(*function).or_insert(0) += 1;
            }
        });
    }
    counts
}

fn arguments_passed_in(
    module: &Module,
    functions: &Arena<Function>,
    caller: Handle<Function>,
    calls: &HashMap<Handle<Function>, usize>,
    passed: &mut HashMap<Handle<Function>, Fixed>,
) {
    let mut found = HashMap::new();
    arguments_passed_with(module, functions, &functions[caller], calls, &mut found);
    passed.extend(found);
}

fn arguments_passed(
    module: &Module,
    caller: &Function,
    calls: &HashMap<Handle<Function>, usize>,
    passed: &mut HashMap<Handle<Function>, Fixed>,
) {
    arguments_passed_with(module, &module.functions, caller, calls, passed);
}

/// For each call in `caller`'s top-level body to a function called only there: the pointer
/// arguments that point at a local holding constants at the call (every store into it comes
/// before the call, in the same block, and stores a constant; the callee never writes
/// through the pointer). Those become fixed leaves of the callee's argument.
fn arguments_passed_with(
    module: &Module,
    functions: &Arena<Function>,
    caller: &Function,
    calls: &HashMap<Handle<Function>, usize>,
    passed: &mut HashMap<Handle<Function>, Fixed>,
) {
    let arena = &caller.expressions;
    let local_of = |h: Handle<Expression>| match arena[h] {
        Expression::LocalVariable(l) => Some(l),
        _ => None,
    };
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
            let Some(local) = local_of(arg) else { continue };
            if writes_through(callee, i as u32) || !stored_only_before(caller, local, at, arg) {
                continue;
            }
            for prior in &caller.body[..at] {
                let Statement::Store { pointer, value } = *prior else {
                    continue;
                };
                let Some((root, path)) = local_path(arena, pointer) else {
                    continue;
                };
                if root != local {
                    continue;
                }
                let ty = local_pointee(module, caller.local_variables[local].ty, &path);
                if let Some(ty) = ty {
                    fixed.leaves.retain(|(r, p), _| {
                        !(*r == Root::Argument(i as u32) && p.starts_with(&path))
                    });
                    let mut path = path.clone();
                    if !leaves_of(
                        module,
                        arena,
                        value,
                        ty,
                        Root::Argument(i as u32),
                        &mut path,
                        &mut fixed,
                    ) {
                        fixed.leaves.retain(|(r, p), _| {
                            !(*r == Root::Argument(i as u32) && p.starts_with(&path))
                        });
                    }
                }
            }
        }
        if !fixed.leaves.is_empty() {
            passed.insert(*function, fixed);
        }
    }
}

/// The local and member path a pointer reaches through constant member indices.
fn local_path(
    arena: &Arena<Expression>,
    mut pointer: Handle<Expression>,
) -> Option<(Handle<naga::LocalVariable>, Vec<u32>)> {
    let mut path = Vec::new();
    loop {
        match arena[pointer] {
            Expression::AccessIndex { base, index } => {
                path.push(index);
                pointer = base;
            }
            Expression::LocalVariable(l) => {
                path.reverse();
                return Some((l, path));
            }
            _ => return None,
        }
    }
}

fn local_pointee(module: &Module, mut ty: Handle<Type>, path: &[u32]) -> Option<Handle<Type>> {
    for &index in path {
        match module.types[ty].inner {
            TypeInner::Struct { ref members, .. } => ty = members.get(index as usize)?.ty,
            _ => return None,
        }
    }
    Some(ty)
}

/// Whether every store into `local` is a top-level statement before `at`, and the only call
/// it is passed to is the one at `at` (as `arg`).
fn stored_only_before(
    caller: &Function,
    local: Handle<naga::LocalVariable>,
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
        for child in child_blocks(stmt) {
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

fn child_blocks(stmt: &Statement) -> Vec<&Block> {
    match stmt {
        Statement::Block(block) => vec![block],
        Statement::If { accept, reject, .. } => vec![accept, reject],
        Statement::Switch { cases, .. } => cases.iter().map(|c| &c.body).collect(),
        Statement::Loop {
            body, continuing, ..
        } => vec![body, continuing],
        _ => Vec::new(),
    }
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
                None => match uniforms_zero(module, member.ty) {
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
    match scalars(module, arena, h) {
        Some(values) => {
            out.leaves.insert((root, path.clone()), values);
            true
        }
        None => false,
    }
}

fn uniforms_zero(module: &Module, ty: Handle<Type>) -> Option<Vec<f64>> {
    super::uniforms::components(module, ty).map(|(n, _)| vec![0.0; n])
}

/// The components of a constant scalar, vector or matrix expression.
fn scalars(module: &Module, arena: &Arena<Expression>, h: Handle<Expression>) -> Option<Vec<f64>> {
    match arena[h] {
        Expression::Literal(naga::Literal::Bool(b)) => Some(vec![b as u8 as f64]),
        Expression::Literal(l) => Some(vec![literal_value(l)?]),
        Expression::Compose { ref components, .. } => {
            let mut out = Vec::new();
            for c in components {
                out.extend(scalars(module, arena, *c)?);
            }
            Some(out)
        }
        Expression::Splat { size, value } => {
            let v = scalars(module, arena, value)?;
            Some(v.repeat(size as usize))
        }
        Expression::ZeroValue(ty) => uniforms_zero(module, ty),
        _ => None,
    }
}

struct Rebuild<'a> {
    module: &'a mut Module,
    arena: Arena<Expression>,
    tracker: ExpressionKindTracker,
    layouter: &'a mut Layouter,
}

impl Rebuild<'_> {
    /// Appends `expr` through naga's evaluator: folded when its operands are constant.
    fn eval(&mut self, expr: Expression, span: Span) -> Handle<Expression> {
        let mut emitter = Emitter::default();
        let mut block = Block::new();
        let result = ConstantEvaluator::for_wgsl_function(
            self.module,
            &mut self.arena,
            &mut self.tracker,
            self.layouter,
            &mut emitter,
            &mut block,
            false,
        )
        .try_eval_and_append(expr.clone(), span);
        match result {
            Ok(handle) => handle,
            // An evaluation error (an overflow, say) leaves the expression to run time, as it
            // was.
            Err(_) => {
                let handle = self.arena.append(expr, span);
                self.tracker.insert(handle, ExpressionKind::Runtime);
                handle
            }
        }
    }

    /// The type handle for `inner`, added to the module if it is new.
    fn type_handle(&mut self, inner: TypeInner) -> Handle<Type> {
        self.module
            .types
            .insert(Type { name: None, inner }, Span::UNDEFINED)
    }

    /// The constant value of uniform `global` at `path`, of type `ty`, when every leaf under
    /// it is fixed.
    fn uniform_value(
        &mut self,
        fixed: &Fixed,
        global: Root,
        path: &mut Vec<u32>,
        ty: Handle<Type>,
        span: Span,
    ) -> Option<Handle<Expression>> {
        let inner = self.module.types[ty].inner.clone();
        if let Some(components) = fixed.leaves.get(&(global, path.clone())) {
            return self.leaf(&inner, ty, components, span);
        }
        let TypeInner::Struct { members, .. } = inner else {
            return None;
        };
        let mut parts = Vec::with_capacity(members.len());
        for (i, member) in members.iter().enumerate() {
            path.push(i as u32);
            let part = self.uniform_value(fixed, global, path, member.ty, span);
            path.pop();
            parts.push(part?);
        }
        Some(self.eval(
            Expression::Compose {
                ty,
                components: parts,
            },
            span,
        ))
    }

    fn leaf(
        &mut self,
        inner: &TypeInner,
        ty: Handle<Type>,
        components: &[f64],
        span: Span,
    ) -> Option<Handle<Expression>> {
        match *inner {
            TypeInner::Scalar(scalar) => {
                let literal = literal(scalar, *components.first()?)?;
                Some(self.eval(Expression::Literal(literal), span))
            }
            TypeInner::Vector { size, scalar } => {
                let parts = (0..size as usize)
                    .map(|i| {
                        let literal = literal(scalar, *components.get(i)?)?;
                        Some(self.eval(Expression::Literal(literal), span))
                    })
                    .collect::<Option<Vec<_>>>()?;
                Some(self.eval(
                    Expression::Compose {
                        ty,
                        components: parts,
                    },
                    span,
                ))
            }
            TypeInner::Matrix {
                columns,
                rows,
                scalar,
            } => {
                let column_ty = self.type_handle(TypeInner::Vector { size: rows, scalar });
                let column_inner = TypeInner::Vector { size: rows, scalar };
                let n = rows as usize;
                let parts = (0..columns as usize)
                    .map(|c| {
                        self.leaf(
                            &column_inner,
                            column_ty,
                            components.get(c * n..(c + 1) * n)?,
                            span,
                        )
                    })
                    .collect::<Option<Vec<_>>>()?;
                Some(self.eval(
                    Expression::Compose {
                        ty,
                        components: parts,
                    },
                    span,
                ))
            }
            _ => None,
        }
    }

    /// Whether `h` is a constant whose every component is `x`.
    fn all_components(&self, h: Handle<Expression>, x: f64) -> bool {
        self.tracker.is_const(h)
            && all_equal(
                &self.arena,
                &self.module.global_expressions,
                self.module,
                h,
                x,
            )
    }

    fn as_bool(&self, h: Handle<Expression>) -> Option<bool> {
        match self.arena[h] {
            Expression::Literal(Literal::Bool(b)) if self.tracker.is_const(h) => Some(b),
            _ => None,
        }
    }
}

/// Whether every component of the constant `h` (in `arena`) equals `x`.
fn all_equal(
    arena: &Arena<Expression>,
    globals: &Arena<Expression>,
    module: &Module,
    h: Handle<Expression>,
    x: f64,
) -> bool {
    match arena[h] {
        Expression::Literal(l) => literal_value(l) == Some(x),
        Expression::ZeroValue(_) => x == 0.0,
        Expression::Compose { ref components, .. } => components
            .iter()
            .all(|c| all_equal(arena, globals, module, *c, x)),
        Expression::Splat { value, .. } => all_equal(arena, globals, module, value, x),
        Expression::Constant(c) => all_equal(globals, globals, module, module.constants[c].init, x),
        _ => false,
    }
}

fn literal_value(l: Literal) -> Option<f64> {
    Some(match l {
        Literal::F32(v) => v as f64,
        Literal::F64(v) => v,
        Literal::I32(v) => v as f64,
        Literal::U32(v) => v as f64,
        Literal::I64(v) => v as f64,
        Literal::U64(v) => v as f64,
        _ => return None,
    })
}

/// A literal of `scalar`'s type with value `x`.
fn literal(scalar: Scalar, x: f64) -> Option<Literal> {
    Some(match (scalar.kind, scalar.width) {
        (ScalarKind::Float, 4) => Literal::F32(x as f32),
        (ScalarKind::Float, 8) => Literal::F64(x),
        (ScalarKind::Sint, 4) => Literal::I32(x as i32),
        (ScalarKind::Uint, 4) => Literal::U32(x as u32),
        (ScalarKind::Bool, _) => Literal::Bool(x != 0.0),
        _ => return None,
    })
}

/// The uniform global (or pointer argument) and member path a pointer expression reaches
/// through constant member indices, if any.
fn uniform_path(
    module: &Module,
    arena: &Arena<Expression>,
    mut pointer: Handle<Expression>,
) -> Option<(Root, Vec<u32>)> {
    let mut path = Vec::new();
    loop {
        match arena[pointer] {
            Expression::AccessIndex { base, index } => {
                path.push(index);
                pointer = base;
            }
            Expression::GlobalVariable(g)
                if module.global_variables[g].space == naga::AddressSpace::Uniform =>
            {
                path.reverse();
                return Some((Root::Global(g), path));
            }
            Expression::FunctionArgument(i) => {
                path.reverse();
                return Some((Root::Argument(i), path));
            }
            _ => return None,
        }
    }
}

fn fold_function(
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
                match simplify(&mut rebuild, &expr, info, &old, old_h) {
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
    remap_block(&mut body, &map, &born, &arena);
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

/// The type a uniform global's member path points at.
fn pointee_type(
    module: &Module,
    arguments: &[naga::FunctionArgument],
    root: Root,
    path: &[u32],
) -> Option<Handle<Type>> {
    let mut ty = match root {
        Root::Global(g) => module.global_variables[g].ty,
        Root::Argument(i) => match module.types[arguments.get(i as usize)?.ty].inner {
            TypeInner::Pointer { base, .. } => base,
            _ => return None,
        },
    };
    for &index in path {
        match module.types[ty].inner {
            TypeInner::Struct { ref members, .. } => ty = members.get(index as usize)?.ty,
            _ => return None,
        }
    }
    Some(ty)
}

/// The identities naga's evaluator does not apply (it folds only all-constant operands).
/// `expr` has its operands remapped already; `old_h` is its handle in `old` (for types).
fn simplify(
    rebuild: &mut Rebuild<'_>,
    expr: &Expression,
    info: &naga::valid::FunctionInfo,
    old: &Arena<Expression>,
    old_h: Handle<Expression>,
) -> Option<Handle<Expression>> {
    let types = &rebuild.module.types;
    let ty_of = |h: Handle<Expression>| info[h].ty.inner_with(types).clone();
    let result_ty = ty_of(old_h);
    // The old operand handles, for their types.
    let old_operands = walk::expression_operands(&old[old_h]);
    let same_as = |i: usize| old_operands.get(i).is_some_and(|&o| ty_of(o) == result_ty);
    match *expr {
        Expression::Binary { op, left, right } => {
            let zero_l = rebuild.all_components(left, 0.0);
            let zero_r = rebuild.all_components(right, 0.0);
            let one_l = rebuild.all_components(left, 1.0);
            let one_r = rebuild.all_components(right, 1.0);
            let float = result_ty.scalar_kind() == Some(ScalarKind::Float);
            match op {
                BinaryOperator::Add if zero_r && same_as(0) => Some(left),
                BinaryOperator::Add if zero_l && same_as(1) => Some(right),
                BinaryOperator::Subtract if zero_r && same_as(0) => Some(left),
                BinaryOperator::Multiply if one_r && same_as(0) => Some(left),
                BinaryOperator::Multiply if one_l && same_as(1) => Some(right),
                BinaryOperator::Divide if one_r && same_as(0) => Some(left),
                BinaryOperator::Multiply | BinaryOperator::Divide
                    if float
                        && (zero_l || (zero_r && op == BinaryOperator::Multiply))
                        && matches!(result_ty, TypeInner::Scalar(_) | TypeInner::Vector { .. }) =>
                {
                    let ty = rebuild.type_handle(result_ty.clone());
                    Some(rebuild.eval(Expression::ZeroValue(ty), Span::UNDEFINED))
                }
                BinaryOperator::LogicalAnd => match (rebuild.as_bool(left), rebuild.as_bool(right))
                {
                    (Some(false), _) => Some(left),
                    (_, Some(false)) => Some(right),
                    (Some(true), _) => Some(right),
                    (_, Some(true)) => Some(left),
                    _ => None,
                },
                BinaryOperator::LogicalOr => {
                    match (rebuild.as_bool(left), rebuild.as_bool(right)) {
                        (Some(true), _) => Some(left),
                        (_, Some(true)) => Some(right),
                        (Some(false), _) => Some(right),
                        (_, Some(false)) => Some(left),
                        _ => None,
                    }
                }
                _ => None,
            }
        }
        Expression::Math {
            fun: MathFunction::Pow,
            arg,
            arg1: Some(exponent),
            ..
        } if rebuild.all_components(exponent, 1.0) && same_as(0) => Some(arg),
        // fma(0, x, c) and fma(x, 0, c) are c, for finite x as `x * 0` above (glslang's
        // optimiser writes the HLSL program's sums of products as fma).
        Expression::Math {
            fun: MathFunction::Fma,
            arg,
            arg1: Some(factor),
            arg2: Some(addend),
            ..
        } if (rebuild.all_components(arg, 0.0) || rebuild.all_components(factor, 0.0))
            && same_as(2) =>
        {
            Some(addend)
        }
        Expression::Select {
            condition,
            accept,
            reject,
        } => rebuild
            .as_bool(condition)
            .map(|c| if c { accept } else { reject }),
        _ => None,
    }
}

/// Remaps the statements' handles. An Emit range covers what its old expressions were
/// rebuilt into, less what needs no emitting (literals, constants).
fn remap_block(
    block: &mut Block,
    map: &[Handle<Expression>],
    born: &[Range<u32>],
    arena: &Arena<Expression>,
) {
    let handles: Vec<Handle<Expression>> = arena.iter().map(|(h, _)| h).collect();
    remap_block_with(block, map, born, &handles, arena);
}

fn remap_block_with(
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
            super::prune::push_emits(block, (lo..hi).map(|i| handles[i as usize]), arena, span);
            continue;
        }
        walk::statement_operands_mut(&mut stmt, &mut |h| *h = map[h.index()]);
        for child in walk::child_blocks_mut(&mut stmt) {
            remap_block_with(child, map, born, handles, arena);
        }
        block.push(stmt, span);
    }
}
