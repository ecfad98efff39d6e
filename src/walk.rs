//! The expression handles inside naga's expressions and statements, visited in one place.
//!
//! naga keeps its own handle walkers private (`back::pipeline_constants::adjust_expr`,
//! `compact`'s tracers), so halfway carries this one, written after naga 30's `adjust_expr` /
//! `adjust_stmt`, for everything that reads or rewrites a validated module: the
//! specialisation pass remaps handles with it and reads operands for its liveness analysis;
//! the back ends' support checks measure expression depth and find a global's uses with it. Emit ranges are not operands: they are handled where
//! statements are rebuilt.

use naga::{Block, Expression, Handle, Statement};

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
        Statement::ImageAtomic {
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

/// The blocks nested directly in `stmt`.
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

/// Calls `f` on every statement of `block` and of the blocks nested in it, outermost first.
pub fn each_statement(block: &Block, f: &mut dyn FnMut(&Statement)) {
    for stmt in block.iter() {
        f(stmt);
        match stmt {
            Statement::Block(b) => each_statement(b, f),
            Statement::If { accept, reject, .. } => {
                each_statement(accept, f);
                each_statement(reject, f);
            }
            Statement::Switch { cases, .. } => {
                cases.iter().for_each(|c| each_statement(&c.body, f))
            }
            Statement::Loop {
                body, continuing, ..
            } => {
                each_statement(body, f);
                each_statement(continuing, f);
            }
            _ => {}
        }
    }
}
