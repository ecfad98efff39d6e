//! What naga's SPIR-V writer writes as a module spirv-val rejects: the `SampleMask` built-in as
//! a scalar, and the case construct of a second `switch` that continues the same loop.

use std::ops::Range;

use naga::{Block, Statement};

use super::{sample_mask, Subject};
use crate::diagnostic::Diagnostic;
use crate::walk;

/// The first of these that `subject` holds, refused.
pub(super) fn check(subject: &Subject<'_>) -> Result<(), Diagnostic> {
    let module = subject.module;
    subject.refuse_found(
        sample_mask(module),
        "SPIR-V output cannot carry a `sample_mask` built-in yet",
        "naga declares it as a scalar, and Vulkan requires SampleMask to be an array of 32-bit integers (spirv-val rejects the module); WGSL, MSL, GLSL and HLSL output can hold it",
    )?;
    subject.refuse_found(
        walk::functions(module).find_map(|f| switches_that_continue(&f.body)),
        "SPIR-V output cannot hold a loop with two `switch` statements that `continue` the loop",
        "naga writes an invalid case construct for the second one (spirv-val rejects the module); move the `continue` out of one of the switches",
    )?;
    Ok(())
}

/// The first subgroup operation (ballot, gather, collective operation) of the module.
pub(super) fn subgroup_operation(module: &naga::Module) -> Option<Option<Range<usize>>> {
    walk::functions(module).find_map(|f| {
        walk::find_statement(&f.body, |statement, span, _| {
            matches!(
                statement,
                Statement::SubgroupBallot { .. }
                    | Statement::SubgroupGather { .. }
                    | Statement::SubgroupCollectiveOperation { .. }
            )
            .then(|| span.to_range())
        })
    })
}

/// The second `continue` from inside a `switch` in one loop (nested loops counted apart).
fn switches_that_continue(block: &Block) -> Option<Option<Range<usize>>> {
    walk::find_statement(block, |statement, _, _| {
        let Statement::Loop { body, .. } = statement else {
            return None;
        };
        let mut continues = Vec::new();
        continues_in_switches(body, false, &mut continues);
        continues.get(1).cloned()
    })
}

/// Collects, for the loop whose body `block` is part of, the span of the first `continue`
/// inside each `switch` (`in_switch`: whether `block` is already inside one of them). A
/// nested loop's `continue`s are its own, and are not looked at.
fn continues_in_switches(block: &Block, in_switch: bool, out: &mut Vec<Option<Range<usize>>>) {
    for (statement, span) in block.span_iter() {
        match statement {
            Statement::Continue if in_switch => {
                out.push(span.to_range());
                return;
            }
            Statement::Loop { .. } => {}
            Statement::Switch { .. } => {
                let before = out.len();
                for (_, case) in walk::child_blocks(statement) {
                    if out.len() == before || in_switch {
                        continues_in_switches(case, true, out);
                    }
                }
                if in_switch && out.len() > before {
                    return;
                }
            }
            _ => {
                for (_, child) in walk::child_blocks(statement) {
                    continues_in_switches(child, in_switch, out);
                }
            }
        }
    }
}
