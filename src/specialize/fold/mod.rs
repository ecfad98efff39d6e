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
//!
//! One file per job: this one drives the functions in order and says what a fixed value is;
//! [`arguments`] finds the constants a caller passes down by pointer; [`function`] rebuilds
//! one function's arena (held by [`rebuild`]) and remaps its statements; [`values`] turns fixed
//! numbers into constant expressions and reads constants back as numbers; [`identities`]
//! applies the identities. They depend on each other in that order, without a cycle.
//!
//! [`ConstantEvaluator::try_eval_and_append`]: naga::proc::ConstantEvaluator::try_eval_and_append

mod arguments;
mod function;
mod identities;
mod rebuild;
mod values;

use std::collections::HashMap;

use naga::proc::Layouter;
use naga::{Arena, Expression, Function, GlobalVariable, Handle, Module, Type, TypeInner};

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
    let calls = arguments::call_counts(module);
    // Callers first (naga's functions call only earlier ones), so that what a caller passes
    // is folded before its callee is.
    let mut passed: HashMap<Handle<Function>, Fixed> = HashMap::new();
    let mut entry_points = std::mem::take(&mut module.entry_points);
    for (i, ep) in entry_points.iter_mut().enumerate() {
        function::fold_function(
            module,
            &mut ep.function,
            info.get_entry_point(i),
            fixed,
            &mut layouter,
        )?;
        arguments::passed(module, &module.functions, &ep.function, &calls, &mut passed);
    }
    module.entry_points = entry_points;
    let mut functions = std::mem::take(&mut module.functions);
    let handles: Vec<_> = functions.iter().map(|(h, _)| h).rev().collect();
    for handle in handles {
        let mut own = fixed.clone();
        if let Some(args) = passed.remove(&handle) {
            own.leaves.extend(args.leaves);
        }
        function::fold_function(
            module,
            &mut functions[handle],
            &info[handle],
            &own,
            &mut layouter,
        )?;
        arguments::passed(module, &functions, &functions[handle], &calls, &mut passed);
    }
    module.functions = functions;
    Ok(())
}

/// The expression a pointer starts from, and the struct member indices it goes through on
/// the way (outermost first), following constant member accesses.
fn member_path(
    arena: &Arena<Expression>,
    mut pointer: Handle<Expression>,
) -> (Handle<Expression>, Vec<u32>) {
    let mut path = Vec::new();
    while let Expression::AccessIndex { base, index } = arena[pointer] {
        path.push(index);
        pointer = base;
    }
    path.reverse();
    (pointer, path)
}

/// The type of the member at `path` (struct member indices) inside a value of type `ty`.
fn member_type(module: &Module, mut ty: Handle<Type>, path: &[u32]) -> Option<Handle<Type>> {
    for &index in path {
        match module.types[ty].inner {
            TypeInner::Struct { ref members, .. } => ty = members.get(index as usize)?.ty,
            _ => return None,
        }
    }
    Some(ty)
}
