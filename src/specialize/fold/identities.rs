//! The identities naga's evaluator does not apply, since it folds only expressions whose
//! operands are all constant: `x + 0`, `x - 0`, `x * 1`, `x / 1`, `x * 0`, `0 / x`,
//! `pow(x, 1)`, `fma` with a zero factor, `select` and `&&`/`||` on a constant. Each keeps the
//! other operand only where it has the result's type (`vec3 + 0.0` stays as it is).

use naga::TypeInner;
use naga::{Arena, BinaryOperator, Expression, Handle, Literal, MathFunction, ScalarKind, Span};

use super::rebuild::Rebuild;
use super::values::all_equal;
use crate::walk;

impl Rebuild<'_> {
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

    /// The value of `h` when it is a constant bool.
    fn as_bool(&self, h: Handle<Expression>) -> Option<bool> {
        match self.arena[h] {
            Expression::Literal(Literal::Bool(b)) if self.tracker.is_const(h) => Some(b),
            _ => None,
        }
    }
}

/// What `expr` comes to by an identity, if one applies. `expr` has its operands remapped
/// already; `old_h` is its handle in `old` (for types, from `info`).
pub(super) fn simplify(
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
