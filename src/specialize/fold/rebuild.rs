//! The arena being rebuilt: each new expression goes through naga's constant evaluator, and
//! new types are interned in the module. `function.rs` drives it, `values.rs` and
//! `identities.rs` add to it.

use naga::proc::{ConstantEvaluator, Emitter, ExpressionKind, ExpressionKindTracker, Layouter};
use naga::{Arena, Block, Expression, Handle, Module, Span, Type, TypeInner};

/// The arena being rebuilt, with what naga's evaluator needs beside it.
pub(super) struct Rebuild<'a> {
    pub(super) module: &'a mut Module,
    pub(super) arena: Arena<Expression>,
    pub(super) tracker: ExpressionKindTracker,
    pub(super) layouter: &'a mut Layouter,
}

impl Rebuild<'_> {
    /// Appends `expr` through naga's evaluator: folded when its operands are constant.
    pub(super) fn eval(&mut self, expr: Expression, span: Span) -> Handle<Expression> {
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
    pub(super) fn type_handle(&mut self, inner: TypeInner) -> Handle<Type> {
        self.module
            .types
            .insert(Type { name: None, inner }, Span::UNDEFINED)
    }
}
