//! Bindings of HLSL buffers that glslang's I/O mapper gets wrong.
//!
//! halfway shifts each HLSL register class to its own binding range
//! ([`crate::interface::hlsl_bindings`]: `tN` → 32 + N, `uN` → 160 + N).
//! glslang's I/O mapper (without its HLSL mode, which 12.0.0's C interface cannot switch on)
//! sees buffers by type, not by register class: every structured or byte-address buffer is
//! one "SSBO" class, so halfway's one SSBO shift is the `t` one and a `RWStructuredBuffer` at
//! `register(u1)` lands on 33, beside a `StructuredBuffer` at `register(t1)`: two resources on
//! one binding, which naga's validator rightly rejects. [`assign_buffer_bindings`] corrects
//! two things in the naga module:
//! - A writable buffer is an unordered access view (D3D has no writable `t` buffer; glslang
//!   marks the `t` ones `NonWritable`, so naga's access says which is which): one in the `t`
//!   range moves to the same register in the `u` range.
//! - glslang gives `AppendStructuredBuffer<T> items` (and `ConsumeStructuredBuffer`, and a
//!   `RWStructuredBuffer` whose counter is used) a second storage buffer, `items@count`,
//!   holding the counter, and glslang 12 decorates every such counter with set 0, binding 0.
//!   HLSL has no register for a counter (D3D keeps it inside the UAV), so there is no binding
//!   to honour: each counter gets its buffer's set and the first binding after every other
//!   resource of that set, in declaration order.
//!
//! The host reads the numbers from the interface map (`halfway translate --reflect`).

use naga::{AddressSpace, GlobalVariable, Handle, ResourceBinding, StorageAccess};

use crate::interface::hlsl_bindings;

/// The suffix glslang appends to a buffer's name to name its counter.
const COUNTER: &str = "@count";

/// Corrects the buffer bindings of a module glslang made from HLSL (see the module docs).
/// Runs before [`readable_names`](super::hlsl::readable_names), which renames `@`.
pub fn assign_buffer_bindings(module: &mut naga::Module) {
    writable_buffers_to_uav_range(module);
    assign_counter_bindings(module);
}

fn is_counter(var: &GlobalVariable) -> bool {
    var.name.as_deref().is_some_and(|n| n.ends_with(COUNTER))
}

/// A writable storage buffer in the `t` range gets the same register in the `u` range.
fn writable_buffers_to_uav_range(module: &mut naga::Module) {
    let t_range = hlsl_bindings::TEXTURE..hlsl_bindings::UAV;
    for (_, var) in module.global_variables.iter_mut() {
        let writable = matches!(var.space, AddressSpace::Storage { access }
            if access.contains(StorageAccess::STORE));
        if !writable || is_counter(var) {
            continue;
        }
        if let Some(binding) = var.binding.as_mut() {
            if t_range.contains(&binding.binding) {
                binding.binding += hlsl_bindings::UAV - hlsl_bindings::TEXTURE;
            }
        }
    }
}

/// Moves every `NAME@count` global to the set of `NAME`, one past the highest binding that
/// set holds.
fn assign_counter_bindings(module: &mut naga::Module) {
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
