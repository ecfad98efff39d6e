//! The handles and blocks inside naga's functions, visited in one place.
//!
//! naga keeps its own walkers private (`back::pipeline_constants::adjust_expr`, `compact`'s
//! tracers), so halfway carries this one, written after naga 30's `adjust_expr` /
//! `adjust_stmt`, for everything that reads or rewrites a validated module: the
//! specialisation and f16 passes remap handles with it and read operands for their liveness
//! analyses; the back ends' support checks measure nesting and expression depth and find a
//! global's uses with it. This is the one file that knows which expressions have which
//! operands and which statements hold which blocks; a new statement or expression in naga is
//! a change here only. Emit ranges are not operands: they are handled where statements are
//! rebuilt.

use naga::valid::{FunctionInfo, ModuleInfo};
use naga::{Block, Expression, Function, Handle, Module, Span, Statement};

/// Every function of `module`, the entry points' last (the order naga's validator numbers
/// them in).
pub fn functions(module: &Module) -> impl Iterator<Item = &Function> {
    module
        .functions
        .iter()
        .map(|(_, f)| f)
        .chain(module.entry_points.iter().map(|ep| &ep.function))
}

/// Every function of `module` with its validation result in `info`, in [`functions`]' order.
pub fn functions_with_info<'a>(
    module: &'a Module,
    info: &'a ModuleInfo,
) -> impl Iterator<Item = (&'a Function, &'a FunctionInfo)> {
    let own = module.functions.iter().map(|(h, f)| (f, &info[h]));
    let entries = (module.entry_points.iter().enumerate())
        .map(|(i, ep)| (&ep.function, info.get_entry_point(i)));
    own.chain(entries)
}

/// Calls `f` on every expression handle `expr` refers to.
pub fn expression_operands_mut(expr: &mut Expression, f: &mut dyn FnMut(&mut Handle<Expression>)) {
    use naga::{ImageQuery, SampleLevel};
    match expr {
        Expression::Compose { components, .. } => components.iter_mut().for_each(f),
        Expression::Access { base, index } => {
            f(base);
            f(index);
        }
        Expression::AccessIndex { base, .. } => f(base),
        Expression::Splat { value, .. } => f(value),
        Expression::Swizzle { vector, .. } => f(vector),
        Expression::Load { pointer } => f(pointer),
        Expression::ImageSample {
            image,
            sampler,
            coordinate,
            array_index,
            offset,
            level,
            depth_ref,
            ..
        } => {
            f(image);
            f(sampler);
            f(coordinate);
            array_index.iter_mut().for_each(&mut *f);
            offset.iter_mut().for_each(&mut *f);
            match level {
                SampleLevel::Exact(e) | SampleLevel::Bias(e) => f(e),
                SampleLevel::Gradient { x, y } => {
                    f(x);
                    f(y);
                }
                SampleLevel::Auto | SampleLevel::Zero => {}
            }
            depth_ref.iter_mut().for_each(f);
        }
        Expression::ImageLoad {
            image,
            coordinate,
            array_index,
            sample,
            level,
        } => {
            f(image);
            f(coordinate);
            array_index.iter_mut().for_each(&mut *f);
            sample.iter_mut().for_each(&mut *f);
            level.iter_mut().for_each(f);
        }
        Expression::ImageQuery { image, query } => {
            f(image);
            if let ImageQuery::Size { level: Some(level) } = query {
                f(level);
            }
        }
        Expression::Unary { expr, .. } => f(expr),
        Expression::Binary { left, right, .. } => {
            f(left);
            f(right);
        }
        Expression::Select {
            condition,
            accept,
            reject,
        } => {
            f(condition);
            f(accept);
            f(reject);
        }
        Expression::Derivative { expr, .. } => f(expr),
        Expression::Relational { argument, .. } => f(argument),
        Expression::Math {
            arg,
            arg1,
            arg2,
            arg3,
            ..
        } => {
            f(arg);
            arg1.iter_mut().for_each(&mut *f);
            arg2.iter_mut().for_each(&mut *f);
            arg3.iter_mut().for_each(f);
        }
        Expression::As { expr, .. } => f(expr),
        Expression::ArrayLength(expr) => f(expr),
        Expression::RayQueryGetIntersection { query, .. }
        | Expression::RayQueryVertexPositions { query, .. } => f(query),
        Expression::CooperativeLoad { data, .. } => {
            f(&mut data.pointer);
            f(&mut data.stride);
        }
        Expression::CooperativeMultiplyAdd { a, b, c } => {
            f(a);
            f(b);
            f(c);
        }
        Expression::Literal(_)
        | Expression::FunctionArgument(_)
        | Expression::GlobalVariable(_)
        | Expression::LocalVariable(_)
        | Expression::CallResult(_)
        | Expression::RayQueryProceedResult
        | Expression::Constant(_)
        | Expression::Override(_)
        | Expression::ZeroValue(_)
        | Expression::AtomicResult { .. }
        | Expression::WorkGroupUniformLoadResult { .. }
        | Expression::SubgroupBallotResult
        | Expression::SubgroupOperationResult { .. } => {}
    }
}

/// The expression handles `expr` refers to.
pub fn expression_operands(expr: &Expression) -> Vec<Handle<Expression>> {
    let mut out = Vec::new();
    expression_operands_mut(&mut expr.clone(), &mut |h| out.push(*h));
    out
}

/// Calls `f` on every expression handle `stmt` itself refers to (not those of nested blocks,
/// not Emit ranges).
pub fn statement_operands_mut(stmt: &mut Statement, f: &mut dyn FnMut(&mut Handle<Expression>)) {
    use naga::{AtomicFunction, GatherMode, RayPipelineFunction, RayQueryFunction};
    match stmt {
        Statement::If { condition, .. } => f(condition),
        Statement::Switch { selector, .. } => f(selector),
        Statement::Loop { break_if, .. } => break_if.iter_mut().for_each(f),
        Statement::Return { value } => value.iter_mut().for_each(f),
        Statement::Store { pointer, value } => {
            f(pointer);
            f(value);
        }
        Statement::ImageStore {
            image,
            coordinate,
            array_index,
            value,
        }
        | Statement::ImageAtomic {
            image,
            coordinate,
            array_index,
            value,
            ..
        } => {
            f(image);
            f(coordinate);
            array_index.iter_mut().for_each(&mut *f);
            f(value);
        }
        Statement::Atomic {
            pointer,
            value,
            result,
            fun,
        } => {
            f(pointer);
            f(value);
            result.iter_mut().for_each(&mut *f);
            if let AtomicFunction::Exchange {
                compare: Some(compare),
            } = fun
            {
                f(compare);
            }
        }
        Statement::WorkGroupUniformLoad { pointer, result } => {
            f(pointer);
            f(result);
        }
        Statement::SubgroupBallot { result, predicate } => {
            predicate.iter_mut().for_each(&mut *f);
            f(result);
        }
        Statement::SubgroupCollectiveOperation {
            argument, result, ..
        } => {
            f(argument);
            f(result);
        }
        Statement::SubgroupGather {
            mode,
            argument,
            result,
        } => {
            match mode {
                GatherMode::BroadcastFirst | GatherMode::QuadSwap(_) => {}
                GatherMode::Broadcast(index)
                | GatherMode::Shuffle(index)
                | GatherMode::ShuffleDown(index)
                | GatherMode::ShuffleUp(index)
                | GatherMode::ShuffleXor(index)
                | GatherMode::QuadBroadcast(index) => f(index),
            }
            f(argument);
            f(result);
        }
        Statement::Call {
            arguments, result, ..
        } => {
            arguments.iter_mut().for_each(&mut *f);
            result.iter_mut().for_each(f);
        }
        Statement::RayQuery { query, fun } => {
            f(query);
            match fun {
                RayQueryFunction::Initialize {
                    acceleration_structure,
                    descriptor,
                } => {
                    f(acceleration_structure);
                    f(descriptor);
                }
                RayQueryFunction::Proceed { result } => f(result),
                RayQueryFunction::GenerateIntersection { hit_t } => f(hit_t),
                RayQueryFunction::ConfirmIntersection | RayQueryFunction::Terminate => {}
            }
        }
        Statement::CooperativeStore { target, data } => {
            f(target);
            f(&mut data.pointer);
            f(&mut data.stride);
        }
        Statement::RayPipelineFunction(RayPipelineFunction::TraceRay {
            acceleration_structure,
            descriptor,
            payload,
        }) => {
            f(acceleration_structure);
            f(descriptor);
            f(payload);
        }
        Statement::Emit(_)
        | Statement::Block(_)
        | Statement::Break
        | Statement::Continue
        | Statement::Kill
        | Statement::ControlBarrier(_)
        | Statement::MemoryBarrier(_) => {}
    }
}

/// Which of its statement's blocks a nested block is: walks whose meaning depends on it (how
/// deep the WGSL writer puts a block, whether a `break` leaves a `switch`) read it here rather
/// than match the statements themselves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Nested {
    /// The block of a `Statement::Block` (`{ ... }`).
    Block,
    /// An `if`'s block taken when the condition holds.
    Accept,
    /// An `if`'s `else` block.
    Reject,
    /// The body of one `switch` case.
    Case,
    /// A loop's body.
    Body,
    /// A loop's `continuing` block.
    Continuing,
}

/// The blocks nested directly in `stmt`, in the order they are written, each with its place.
pub fn child_blocks(stmt: &Statement) -> Vec<(Nested, &Block)> {
    match stmt {
        Statement::Block(block) => vec![(Nested::Block, block)],
        Statement::If { accept, reject, .. } => {
            vec![(Nested::Accept, accept), (Nested::Reject, reject)]
        }
        Statement::Switch { cases, .. } => cases.iter().map(|c| (Nested::Case, &c.body)).collect(),
        Statement::Loop {
            body, continuing, ..
        } => vec![(Nested::Body, body), (Nested::Continuing, continuing)],
        _ => Vec::new(),
    }
}

/// The blocks nested directly in `stmt`, as [`child_blocks`] orders them.
pub fn child_blocks_mut(stmt: &mut Statement) -> Vec<&mut Block> {
    match stmt {
        Statement::Block(block) => vec![block],
        Statement::If { accept, reject, .. } => vec![accept, reject],
        Statement::Switch { cases, .. } => cases.iter_mut().map(|c| &mut c.body).collect(),
        Statement::Loop {
            body, continuing, ..
        } => vec![body, continuing],
        _ => Vec::new(),
    }
}

/// A statement around the one [`find_statement`] visits, and which of its blocks holds it.
#[derive(Clone, Copy, Debug)]
pub struct Enclosing {
    /// The enclosing statement's span.
    pub span: Span,
    /// The block of it that the visited statement is in.
    pub nested: Nested,
}

/// The first `Some` that `f` gives for a statement of `block` or of the blocks nested in it,
/// visited outermost first and in the order they are written (a statement before the blocks
/// it holds). `f` gets each statement's span and the statements around it, outermost first.
pub fn find_statement<'a, R>(
    block: &'a Block,
    mut f: impl FnMut(&'a Statement, Span, &[Enclosing]) -> Option<R>,
) -> Option<R> {
    fn visit<'a, R>(
        block: &'a Block,
        around: &mut Vec<Enclosing>,
        f: &mut impl FnMut(&'a Statement, Span, &[Enclosing]) -> Option<R>,
    ) -> Option<R> {
        for (statement, &span) in block.span_iter() {
            if let Some(found) = f(statement, span, around) {
                return Some(found);
            }
            for (nested, child) in child_blocks(statement) {
                around.push(Enclosing { span, nested });
                let found = visit(child, around, f);
                around.pop();
                if found.is_some() {
                    return found;
                }
            }
        }
        None
    }
    visit(block, &mut Vec::new(), &mut f)
}

/// Calls `f` on every statement of `block` and of the blocks nested in it, in
/// [`find_statement`]'s order.
pub fn each_statement(block: &Block, f: &mut dyn FnMut(&Statement)) {
    find_statement::<()>(block, |statement, _, _| {
        f(statement);
        None
    });
}

/// The statement `block` ends with, with its span: its last one that is not an Emit, or, where
/// that is a bare block (`{ ... }`), the one that block ends with. `None` for an empty block.
pub fn final_statement(block: &Block) -> Option<(&Statement, Span)> {
    let (statement, &span) = block
        .span_iter()
        .filter(|(s, _)| !matches!(s, Statement::Emit(_)))
        .last()?;
    match statement {
        Statement::Block(inner) => final_statement(inner),
        _ => Some((statement, span)),
    }
}
