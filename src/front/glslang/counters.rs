//! Bindings for the hidden counters of HLSL's append and consume buffers.
//!
//! glslang gives `AppendStructuredBuffer<T> items` (and `ConsumeStructuredBuffer`, and a
//! `RWStructuredBuffer` whose counter is used) a second storage buffer, `items@count`, that
//! holds the counter. Unless bindings are auto-mapped (halfway maps HLSL registers itself,
//! see [`hlsl_bindings`](crate::interface::hlsl_bindings)), glslang 12 decorates every such
//! counter with set 0, binding 0: a shader with two counters, or with a counter and a `b0`
//! cbuffer, has two resources on one binding, which naga's validator rightly rejects.
//! HLSL itself has no register for a counter (D3D keeps it inside the UAV), so there is no
//! binding to honour; [`assign_counter_bindings`] gives each counter its buffer's set and
//! the first binding after every other resource of that set, in declaration order. The host
//! reads the numbers from the interface map (`halfway translate --reflect`).

use naga::{GlobalVariable, Handle, ResourceBinding};

/// The suffix glslang appends to a buffer's name to name its counter.
const COUNTER: &str = "@count";

/// Moves every `NAME@count` global of a module glslang made from HLSL to its own binding:
/// the set of `NAME`, one past the highest binding that set holds (see the module docs).
/// Runs before [`readable_names`](super::hlsl::readable_names), which renames `@`.
pub fn assign_counter_bindings(module: &mut naga::Module) {
    let counters: Vec<(Handle<GlobalVariable>, String)> = module
        .global_variables
        .iter()
        .filter_map(|(handle, var)| {
            let owner = var.name.as_deref()?.strip_suffix(COUNTER)?;
            Some((handle, owner.to_owned()))
        })
        .collect();
    // Counters not yet moved still sit on glslang's placeholder binding: they do not count.
    let mut pending: Vec<Handle<GlobalVariable>> = counters.iter().map(|(h, _)| *h).collect();
    for (counter, owner) in &counters {
        let group = module
            .global_variables
            .iter()
            .filter(|(handle, _)| !pending.contains(handle))
            .find(|(_, var)| var.name.as_deref() == Some(owner.as_str()))
            .and_then(|(_, var)| var.binding.as_ref())
            .map_or(0, |binding| binding.group);
        let binding = module
            .global_variables
            .iter()
            .filter(|(handle, _)| !pending.contains(handle))
            .filter_map(|(_, var)| var.binding.as_ref())
            .filter(|binding| binding.group == group)
            .map(|binding| binding.binding + 1)
            .max()
            .unwrap_or(0);
        module.global_variables[*counter].binding = Some(ResourceBinding { group, binding });
        pending.retain(|handle| handle != counter);
    }
}
