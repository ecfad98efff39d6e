//! Metal's argument slots for a module's resources: the documented rule that the MSL writer
//! applies and `--reflect` lists (the interface map's `msl` section).
//!
//! Metal has no descriptor sets. Each entry point takes its resources as arguments with
//! `[[buffer(n)]]`, `[[texture(n)]]` or `[[sampler(n)]]`, three independent tables. The rule:
//!
//! - resources in `(set, binding)` order; each table numbered from 0 in that order
//!   (uniform and storage buffers take buffer slots, textures texture slots, samplers sampler
//!   slots; a binding array, which naga's MSL passes as an argument buffer, a buffer slot);
//! - then, after the last resource buffer, the buffer of runtime-array sizes (only when a
//!   storage buffer holds a runtime-sized array), then the immediate-data buffer (only when
//!   the module has immediate data);
//! - the same slots for every entry point of the module, used or not, so that a host binds
//!   one table for a vertex/fragment pair.
//!
//! Vertex inputs are `[[attribute(location)]]` and take no buffer slot. A resource without a
//! `(set, binding)` gets no slot, and the writer then reports it (halfway never lets naga
//! write placeholder `[[user(fake)]]` bindings).

use naga::{AddressSpace, Module, TypeInner};

use crate::interface::{MslSlot, MslSlots, MslTable};

/// The slots of `module`'s resources by the rule above.
pub fn slots(module: &Module) -> MslSlots {
    let mut resources: Vec<(u32, u32, String, MslTable)> = module
        .global_variables
        .iter()
        .filter_map(|(_, var)| {
            let binding = var.binding.as_ref()?;
            let table = table(module, var.space, var.ty)?;
            // An anonymous block (`uniform halfway_Uniforms { ... };`) goes by its type's name.
            let name = var
                .name
                .clone()
                .filter(|n| !n.is_empty())
                .or_else(|| module.types[var.ty].name.clone())
                .unwrap_or_default();
            Some((binding.group, binding.binding, name, table))
        })
        .collect();
    resources.sort_by_key(|&(set, binding, ..)| (set, binding));
    let mut next = [0u32; 3];
    let resources: Vec<MslSlot> = resources
        .into_iter()
        .map(|(set, binding, name, table)| {
            let counter = &mut next[table as usize];
            let slot = *counter;
            *counter += 1;
            MslSlot {
                name,
                set,
                binding,
                table,
                slot,
            }
        })
        .collect();
    let mut next_buffer = next[MslTable::Buffer as usize];
    let mut take_buffer = |needed: bool| {
        needed.then(|| {
            next_buffer += 1;
            next_buffer - 1
        })
    };
    let sizes_buffer = take_buffer(module.global_variables.iter().any(|(_, var)| {
        module.types[var.ty]
            .inner
            .needs_host_buffer_byte_size(&module.types)
    }));
    let immediates_buffer = take_buffer(
        module
            .global_variables
            .iter()
            .any(|(_, var)| var.space == AddressSpace::Immediate),
    );
    MslSlots {
        resources,
        sizes_buffer,
        immediates_buffer,
    }
}

/// The table a global of this address space and type takes a slot in, if any.
fn table(module: &Module, space: AddressSpace, ty: naga::Handle<naga::Type>) -> Option<MslTable> {
    match space {
        AddressSpace::Uniform | AddressSpace::Storage { .. } => Some(MslTable::Buffer),
        AddressSpace::Handle => match module.types[ty].inner {
            TypeInner::BindingArray { .. } => Some(MslTable::Buffer),
            TypeInner::Image { .. } => Some(MslTable::Texture),
            TypeInner::Sampler { .. } => Some(MslTable::Sampler),
            _ => None,
        },
        _ => None,
    }
}
