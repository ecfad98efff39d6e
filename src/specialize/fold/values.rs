//! Numbers and naga constants, both ways: a fixed leaf's components written as a constant
//! expression of its type (literals composed into vectors, matrices and structs), and a
//! constant expression read back as its components (what a caller stores into a local, what
//! an identity compares with 0 or 1).

use naga::{Arena, Expression, Handle, Literal, Module, Scalar, ScalarKind, Span, Type, TypeInner};

use super::rebuild::Rebuild;
use super::{Fixed, Root};

impl Rebuild<'_> {
    /// The constant value of uniform `global` at `path`, of type `ty`, when every leaf under
    /// it is fixed.
    pub(super) fn uniform_value(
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
        Some(self.compose(ty, parts, span))
    }

    /// The composite of type `ty` made of `parts`, folded.
    fn compose(
        &mut self,
        ty: Handle<Type>,
        parts: Vec<Handle<Expression>>,
        span: Span,
    ) -> Handle<Expression> {
        self.eval(
            Expression::Compose {
                ty,
                components: parts,
            },
            span,
        )
    }

    /// `components` as a constant of type `ty` (whose inner type is `inner`): a scalar, vector
    /// or matrix, components in column-major order.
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
                Some(self.compose(ty, parts, span))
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
                Some(self.compose(ty, parts, span))
            }
            _ => None,
        }
    }
}

/// The zero components of a value of type `ty`, as many as a uniform of it has.
pub(super) fn zeros(module: &Module, ty: Handle<Type>) -> Option<Vec<f64>> {
    crate::specialize::uniforms::components(module, ty).map(|(n, _)| vec![0.0; n])
}

/// The components of a constant scalar, vector or matrix expression.
pub(super) fn scalars(
    module: &Module,
    arena: &Arena<Expression>,
    h: Handle<Expression>,
) -> Option<Vec<f64>> {
    match arena[h] {
        Expression::Literal(Literal::Bool(b)) => Some(vec![b as u8 as f64]),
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
        Expression::ZeroValue(ty) => zeros(module, ty),
        _ => None,
    }
}

/// Whether every component of the constant `h` (in `arena`) equals `x`.
pub(super) fn all_equal(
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

/// A numeric literal's value (`None` for a bool or an abstract literal).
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
