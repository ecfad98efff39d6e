//! `inverse` of a 2×2 or 3×3 matrix for MSL and HLSL, whose naga writers have none ("not
//! implemented yet"): Metal has no `inverse`, HLSL no matrix inverse at all. Each call becomes
//! a call of a generated helper, the closed form a GLSL implementation computes:
//!
//! - 2×2, columns `a`, `b`: `mat2(vec2(b.y, -a.y), vec2(-b.x, a.x)) / det`, with
//!   `det = a.x * b.y - b.x * a.y`;
//! - 3×3, columns `a`, `b`, `c`: the rows of the inverse are `cross(b, c)`, `cross(c, a)`,
//!   `cross(a, b)`, each divided by `det = dot(a, cross(b, c))` (a transposed compose).
//!
//! A 4×4 inverse is refused before this runs (`support`). The rewritten module is validated
//! again by the caller, as every pass's module is.

use naga::{
    BinaryOperator, Block, Expression, Function, FunctionArgument, FunctionResult, Handle,
    MathFunction, Module, Span, Statement, Type, TypeInner, UnaryOperator, VectorSize,
};

use crate::walk;

/// The `inverse` calls of `f` that this module rewrites, with their matrix's size.
fn inverse_calls(
    module: &Module,
    f: &Function,
    info: &naga::valid::FunctionInfo,
) -> Vec<(Handle<Expression>, Handle<Type>)> {
    f.expressions
        .iter()
        .filter_map(|(h, e)| match *e {
            Expression::Math {
                fun: MathFunction::Inverse,
                arg,
                ..
            } => {
                let ty = info[arg].ty.handle()?;
                square_size(module, ty).map(|_| (h, ty))
            }
            _ => None,
        })
        .collect()
}

/// The size and scalar of a 2×2 or 3×3 matrix type.
fn square_size(module: &Module, ty: Handle<Type>) -> Option<(VectorSize, naga::Scalar)> {
    match module.types[ty].inner {
        TypeInner::Matrix {
            columns,
            rows,
            scalar,
        } if columns == rows && matches!(columns, VectorSize::Bi | VectorSize::Tri) => {
            Some((columns, scalar))
        }
        _ => None,
    }
}

/// `module` with every 2×2 and 3×3 `inverse` a call of a generated helper, or `None` when it
/// has none. `info` is the module's validation.
pub fn polyfilled(module: &Module, info: &naga::valid::ModuleInfo) -> Option<Module> {
    let calls: Vec<_> = walk::functions_with_info(module, info)
        .map(|(f, fi)| inverse_calls(module, f, fi))
        .collect();
    if calls.iter().all(Vec::is_empty) {
        return None;
    }
    // naga's validator takes a call only of a function declared before the caller: the
    // helpers go first, and every call of the module's own functions moves along.
    let mut out = module.clone();
    let mut helpers = std::collections::HashMap::new();
    let mut functions = naga::Arena::new();
    for (_, ty) in calls.iter().flatten() {
        if !helpers.contains_key(ty) {
            let Some((columns, scalar)) = square_size(module, *ty) else {
                continue;
            };
            let helper = helper(&mut out, *ty, columns, scalar);
            helpers.insert(*ty, functions.append(helper, Span::UNDEFINED));
        }
    }
    let old = std::mem::take(&mut out.functions);
    let moved: Vec<Handle<Function>> = old
        .iter()
        .map(|(h, f)| functions.append(f.clone(), old.get_span(h)))
        .collect();
    out.functions = functions;
    let mut calls = calls.into_iter();
    for &h in &moved {
        let f = &mut out.functions[h];
        move_calls(f, &moved);
        rewrite(f, &calls.next().unwrap_or_default(), &helpers);
    }
    for ep in &mut out.entry_points {
        move_calls(&mut ep.function, &moved);
        rewrite(
            &mut ep.function,
            &calls.next().unwrap_or_default(),
            &helpers,
        );
    }
    Some(out)
}

/// Points every call of `f` at the function's handle in the rebuilt arena (`moved`, by old
/// index).
fn move_calls(f: &mut Function, moved: &[Handle<Function>]) {
    for (_, e) in f.expressions.iter_mut() {
        if let Expression::CallResult(callee) = e {
            *callee = moved[callee.index()];
        }
    }
    fn in_block(block: &mut Block, moved: &[Handle<Function>]) {
        for (statement, _) in block.span_iter_mut() {
            if let Statement::Call { function, .. } = statement {
                *function = moved[function.index()];
            }
            for child in walk::child_blocks_mut(statement) {
                in_block(child, moved);
            }
        }
    }
    in_block(&mut f.body, moved);
}

/// Each call in `calls` becomes the result of a `Call` of its helper, placed where the
/// expression was evaluated (its `Emit` is split around it).
fn rewrite(
    f: &mut Function,
    calls: &[(Handle<Expression>, Handle<Type>)],
    helpers: &std::collections::HashMap<Handle<Type>, Handle<Function>>,
) {
    if calls.is_empty() {
        return;
    }
    let mut targets = Vec::new();
    for &(h, ty) in calls {
        let Expression::Math { arg, .. } = f.expressions[h] else {
            continue;
        };
        let helper = helpers[&ty];
        f.expressions[h] = Expression::CallResult(helper);
        targets.push((h, helper, arg));
    }
    split_emits(&mut f.body, &targets);
}

/// Splits every `Emit` of `block` (and the blocks in it) that evaluates one of `targets`, and
/// puts the target's `Call` in its place.
fn split_emits(
    block: &mut Block,
    targets: &[(Handle<Expression>, Handle<Function>, Handle<Expression>)],
) {
    let old = std::mem::take(block);
    for (mut statement, span) in old.span_into_iter() {
        let Statement::Emit(range) = &statement else {
            for child in walk::child_blocks_mut(&mut statement) {
                split_emits(child, targets);
            }
            block.push(statement, span);
            continue;
        };
        let mut run: Option<(Handle<Expression>, Handle<Expression>)> = None;
        let flush = |run: &mut Option<(Handle<Expression>, Handle<Expression>)>,
                     block: &mut Block| {
            if let Some((first, last)) = run.take() {
                block.push(
                    Statement::Emit(naga::Range::new_from_bounds(first, last)),
                    span,
                );
            }
        };
        for h in range.clone() {
            match targets.iter().find(|(t, _, _)| *t == h) {
                Some(&(result, function, arg)) => {
                    flush(&mut run, block);
                    let call = Statement::Call {
                        function,
                        arguments: vec![arg],
                        result: Some(result),
                    };
                    block.push(call, span);
                }
                None => {
                    run = Some(match run {
                        Some((first, _)) => (first, h),
                        None => (h, h),
                    });
                }
            }
        }
        flush(&mut run, block);
    }
}

/// The helper for matrices of type `ty`, `columns` × `columns` of `scalar` (2×2 or 3×3).
fn helper(
    module: &mut Module,
    ty: Handle<Type>,
    columns: VectorSize,
    scalar: naga::Scalar,
) -> Function {
    let column = module.types.insert(
        Type {
            name: None,
            inner: TypeInner::Vector {
                size: columns,
                scalar,
            },
        },
        Span::UNDEFINED,
    );
    let n = columns as u32;
    let mut f = Function {
        name: Some(format!("halfway_inverse{n}x{n}")),
        arguments: vec![FunctionArgument {
            name: Some("m".to_owned()),
            ty,
            binding: None,
        }],
        result: Some(FunctionResult { ty, binding: None }),
        ..Function::default()
    };
    let e = &mut f.expressions;
    let m = e.append(Expression::FunctionArgument(0), Span::UNDEFINED);
    let mut add = |expr| e.append(expr, Span::UNDEFINED);
    let first = add(Expression::AccessIndex { base: m, index: 0 });
    let col: Vec<_> = std::iter::once(first)
        .chain((1..n).map(|i| add(Expression::AccessIndex { base: m, index: i })))
        .collect();
    let binary = |op, left, right| Expression::Binary { op, left, right };
    let math = |fun, arg, arg1| Expression::Math {
        fun,
        arg,
        arg1: Some(arg1),
        arg2: None,
        arg3: None,
    };
    let result = if n == 2 {
        let at = |add: &mut dyn FnMut(Expression) -> Handle<Expression>, c: usize, i| {
            add(Expression::AccessIndex {
                base: col[c],
                index: i,
            })
        };
        let (ax, ay, bx, by) = (
            at(&mut add, 0, 0),
            at(&mut add, 0, 1),
            at(&mut add, 1, 0),
            at(&mut add, 1, 1),
        );
        let ab = add(binary(BinaryOperator::Multiply, ax, by));
        let ba = add(binary(BinaryOperator::Multiply, bx, ay));
        let det = add(binary(BinaryOperator::Subtract, ab, ba));
        let nay = add(Expression::Unary {
            op: UnaryOperator::Negate,
            expr: ay,
        });
        let nbx = add(Expression::Unary {
            op: UnaryOperator::Negate,
            expr: bx,
        });
        let c0 = add(Expression::Compose {
            ty: column,
            components: vec![by, nay],
        });
        let c1 = add(Expression::Compose {
            ty: column,
            components: vec![nbx, ax],
        });
        // naga divides a vector only by a vector.
        let dets = add(Expression::Splat {
            size: columns,
            value: det,
        });
        let q0 = add(binary(BinaryOperator::Divide, c0, dets));
        let q1 = add(binary(BinaryOperator::Divide, c1, dets));
        add(Expression::Compose {
            ty,
            components: vec![q0, q1],
        })
    } else {
        let x0 = add(math(MathFunction::Cross, col[1], col[2]));
        let x1 = add(math(MathFunction::Cross, col[2], col[0]));
        let x2 = add(math(MathFunction::Cross, col[0], col[1]));
        let det = add(math(MathFunction::Dot, col[0], x0));
        let dets = add(Expression::Splat {
            size: columns,
            value: det,
        });
        let rows: Vec<_> = [x0, x1, x2]
            .into_iter()
            .map(|x| add(binary(BinaryOperator::Divide, x, dets)))
            .collect();
        let t = add(Expression::Compose {
            ty,
            components: rows,
        });
        add(Expression::Math {
            fun: MathFunction::Transpose,
            arg: t,
            arg1: None,
            arg2: None,
            arg3: None,
        })
    };
    f.body.push(
        Statement::Emit(naga::Range::new_from_bounds(first, result)),
        Span::UNDEFINED,
    );
    f.body.push(
        Statement::Return {
            value: Some(result),
        },
        Span::UNDEFINED,
    );
    f
}
