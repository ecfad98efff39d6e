//! Appendix A's loops: ES 1.00 (and WebGL1, which enforces it) guarantees only
//! `for (type i = constant; i op constant; i++ / i-- / i += constant / i -= constant)`, with
//! the index written nowhere in the body. naga has one `loop` for every loop form; this file
//! recognises the shape its GLSL and WGSL readers give such a `for`: the index a local with a
//! constant initial value, the body opening with `if (i op c) {} else { break; }`, the
//! `continuing` block the index's step and nothing else. Any other loop is refused, located.

use naga::{BinaryOperator as Op, Block, Expression, Function, Handle, LocalVariable, Statement};

use crate::walk;

/// A loop in Appendix A's form.
pub(super) struct ForLoop {
    pub index: Handle<LocalVariable>,
    /// The index's initial value (a constant expression of the function).
    pub init: Option<Handle<Expression>>,
    /// `i op bound`, the operator already turned so that the index is on the left and the
    /// loop runs while it holds.
    pub op: &'static str,
    pub bound: Handle<Expression>,
    /// `+=` or `-=`, and the constant step.
    pub step_op: &'static str,
    pub step: Handle<Expression>,
    /// How many statements open the body to test the condition (not written again).
    pub skip: usize,
}

/// Why a loop is not in Appendix A's form, for the refusal.
pub(super) enum NotFor {
    /// The shape is a `for`, but its bound or step is not a constant.
    DataDependent,
    /// Anything else: `while`, `do`, a `for` without one index, a loop that writes its index.
    Shape,
}

fn constant(f: &Function, h: Handle<Expression>) -> bool {
    match f.expressions[h] {
        Expression::Literal(_) | Expression::Constant(_) | Expression::ZeroValue(_) => true,
        Expression::Unary { expr, .. } | Expression::As { expr, .. } => constant(f, expr),
        Expression::Binary { left, right, .. } => constant(f, left) && constant(f, right),
        _ => false,
    }
}

/// The local `h` loads, where it loads one.
fn loaded(f: &Function, h: Handle<Expression>) -> Option<Handle<LocalVariable>> {
    match f.expressions[h] {
        Expression::Load { pointer } => match f.expressions[pointer] {
            Expression::LocalVariable(l) => Some(l),
            _ => None,
        },
        _ => None,
    }
}

fn relational(op: Op) -> Option<(&'static str, &'static str, &'static str)> {
    // (as written, with the operands swapped, negated)
    Some(match op {
        Op::Less => ("<", ">", ">="),
        Op::LessEqual => ("<=", ">=", ">"),
        Op::Greater => (">", "<", "<="),
        Op::GreaterEqual => (">=", "<=", "<"),
        Op::Equal => ("==", "==", "!="),
        Op::NotEqual => ("!=", "!=", "=="),
        _ => return None,
    })
}

fn negated(op: &'static str) -> &'static str {
    match op {
        "<" => ">=",
        ">=" => "<",
        ">" => "<=",
        "<=" => ">",
        "==" => "!=",
        _ => "==",
    }
}

/// The loop as Appendix A's `for`, or why it is not one.
pub(super) fn recognise(
    f: &Function,
    body: &Block,
    continuing: &Block,
    break_if: Option<Handle<Expression>>,
) -> Result<ForLoop, NotFor> {
    if break_if.is_some() {
        return Err(NotFor::Shape);
    }
    // The step: `i = i + c` (or `- c`), after emits of its own operands.
    let mut stores = continuing
        .iter()
        .filter(|s| !matches!(s, Statement::Emit(_)));
    let (Some(Statement::Store { pointer, value }), None) = (stores.next(), stores.next()) else {
        return Err(NotFor::Shape);
    };
    let Expression::LocalVariable(index) = f.expressions[*pointer] else {
        return Err(NotFor::Shape);
    };
    let Expression::Binary {
        op: step,
        left: stepped,
        right: amount,
    } = f.expressions[*value]
    else {
        return Err(NotFor::Shape);
    };
    let step_op = match step {
        Op::Add => "+=",
        Op::Subtract => "-=",
        _ => return Err(NotFor::Shape),
    };
    if loaded(f, stepped) != Some(index) {
        return Err(NotFor::Shape);
    }
    if !constant(f, amount) {
        return Err(NotFor::DataDependent);
    }
    // The test: leading emits, then `if (i op c) {} else { break; }` (or its negation).
    let skip = body
        .iter()
        .take_while(|s| matches!(s, Statement::Emit(_)))
        .count();
    let Some(Statement::If {
        condition,
        accept,
        reject,
    }) = body.get(skip)
    else {
        return Err(NotFor::Shape);
    };
    let is_break = |b: &Block| b.len() == 1 && matches!(b.iter().next(), Some(Statement::Break));
    let holds = match (accept.is_empty(), reject.is_empty()) {
        (true, false) if is_break(reject) => true,
        (false, true) if is_break(accept) => false,
        _ => return Err(NotFor::Shape),
    };
    // naga's GLSL reader writes the test as `if (!(i op c)) { break; }`.
    let (mut test, mut holds) = (*condition, holds);
    while let Expression::Unary {
        op: naga::UnaryOperator::LogicalNot,
        expr,
    } = f.expressions[test]
    {
        (test, holds) = (expr, !holds);
    }
    let Expression::Binary { op, left, right } = f.expressions[test] else {
        return Err(NotFor::Shape);
    };
    let Some((written, swapped, _)) = relational(op) else {
        return Err(NotFor::Shape);
    };
    let (op, bound) = if loaded(f, left) == Some(index) {
        (written, right)
    } else if loaded(f, right) == Some(index) {
        (swapped, left)
    } else {
        return Err(NotFor::Shape);
    };
    if !constant(f, bound) {
        return Err(NotFor::DataDependent);
    }
    let op = if holds { op } else { negated(op) };
    // The opening emits hold the test's operands only: nothing the body reads later.
    let opening: Vec<Handle<Expression>> = body
        .iter()
        .take(skip)
        .flat_map(|s| match s {
            Statement::Emit(range) => range.clone().collect::<Vec<_>>(),
            _ => Vec::new(),
        })
        .collect();
    if opening
        .iter()
        .any(|&h| !is_test(f, *condition, h) && loaded(f, h) != Some(index) && !constant(f, h))
    {
        return Err(NotFor::Shape);
    }
    if !index_is_the_loops_own(f, index, body, continuing) {
        return Err(NotFor::Shape);
    }
    Ok(ForLoop {
        index,
        init: f.local_variables[index].init,
        op,
        bound,
        step_op,
        step: amount,
        skip: skip + 1,
    })
}

/// Whether `h` is `condition` or what it negates.
fn is_test(f: &Function, condition: Handle<Expression>, h: Handle<Expression>) -> bool {
    let mut at = condition;
    loop {
        if at == h {
            return true;
        }
        match f.expressions[at] {
            Expression::Unary { expr, .. } => at = expr,
            _ => return false,
        }
    }
}

/// Appendix A: the index is stored by the step only, and (as the `for` declares it) read
/// inside the loop only.
fn index_is_the_loops_own(
    f: &Function,
    index: Handle<LocalVariable>,
    body: &Block,
    continuing: &Block,
) -> bool {
    let pointer_to_index = |h: Handle<Expression>| matches!(f.expressions[h], Expression::LocalVariable(l) if l == index);
    let mut stores = 0;
    let mut passed = false;
    walk::each_statement(&f.body, &mut |s| match s {
        Statement::Store { pointer, .. } if pointer_to_index(*pointer) => stores += 1,
        Statement::Call { arguments, .. } if arguments.iter().any(|&a| pointer_to_index(a)) => {
            passed = true
        }
        _ => {}
    });
    if stores != 1 || passed {
        return false;
    }
    let mut inside = Vec::new();
    for block in [body, continuing] {
        walk::each_statement(block, &mut |s| {
            if let Statement::Emit(range) = s {
                inside.extend(range.clone());
            }
        });
    }
    f.expressions
        .iter()
        .filter(|&(h, _)| loaded(f, h) == Some(index))
        .all(|(h, _)| inside.contains(&h))
}
