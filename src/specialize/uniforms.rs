//! Uniforms by name: where an interface-map member (`lightPos`, `light.position`) lives in
//! the naga module (its global and member path), and the block shrinking that drops the
//! members nothing reads any more, with the interface map following.

use std::collections::hash_map::Entry;
use std::collections::{BTreeSet, HashMap};

use naga::{Expression, GlobalVariable, Handle, Module, Span, Type, TypeInner};

use crate::interface::InterfaceMap;

/// Where a uniform member lives: its global, the struct member indices down to it, its type.
#[derive(Clone, Debug)]
pub struct Place {
    /// The uniform block's global.
    pub global: Handle<GlobalVariable>,
    /// Member indices from the block down to the value.
    pub path: Vec<u32>,
    /// The value's type.
    pub ty: Handle<Type>,
}

/// The global bound at `set`/`binding` in the uniform address space.
fn block_global(module: &Module, set: u32, binding: u32) -> Option<Handle<GlobalVariable>> {
    module.global_variables.iter().find_map(|(h, g)| {
        let b = g.binding.as_ref()?;
        (g.space == naga::AddressSpace::Uniform && b.group == set && b.binding == binding)
            .then_some(h)
    })
}

/// Finds the interface-map uniform `name` in `module`: the block by its set and binding, then
/// the member by its byte offset, descending through structs.
pub fn place(module: &Module, interface: &InterfaceMap, name: &str) -> Option<Place> {
    let (block, member) = interface.uniform(name)?;
    let global = block_global(module, block.set, block.binding)?;
    if member.array_len.is_some() {
        return None;
    }
    let mut ty = module.global_variables[global].ty;
    let mut offset = member.offset;
    let mut path = Vec::new();
    while let TypeInner::Struct { ref members, .. } = module.types[ty].inner {
        let ctx = module.to_ctx();
        let (i, m) = members.iter().enumerate().find(|(_, m)| {
            m.offset <= offset && offset < m.offset + module.types[m.ty].inner.size(ctx)
        })?;
        path.push(i as u32);
        offset -= m.offset;
        ty = m.ty;
    }
    (offset == 0).then_some(Place { global, path, ty })
}

/// How many components a fixed value of `ty` has, and what kind of scalar each is.
pub fn components(module: &Module, ty: Handle<Type>) -> Option<(usize, crate::value::Kind)> {
    let kind = crate::value::Kind::of;
    match module.types[ty].inner {
        TypeInner::Scalar(s) => Some((1, kind(s))),
        TypeInner::Vector { size, scalar } => Some((size as usize, kind(scalar))),
        TypeInner::Matrix {
            columns,
            rows,
            scalar,
        } => Some((columns as usize * rows as usize, kind(scalar))),
        _ => None,
    }
}

/// Drops the uniform-block members no expression reads (offsets stay, so that the two stages
/// of a pair keep one layout; the block's size shrinks to its last read member) and keeps
/// `interface` in step: blocks whose global went, members that went. Returns the names of
/// the members removed.
pub fn shrink(module: &mut Module, interface: &mut InterfaceMap) -> Vec<String> {
    // Which top-level members each uniform struct global still has read.
    let mut used: HashMap<Handle<GlobalVariable>, Option<BTreeSet<u32>>> = HashMap::new();
    for function in crate::walk::functions(module) {
        let arena = &function.expressions;
        let mut member_bases = BTreeSet::new();
        for (_, expr) in arena.iter() {
            if let Expression::AccessIndex { base, index } = *expr {
                if let Expression::GlobalVariable(g) = arena[base] {
                    member_bases.insert(base);
                    match used.entry(g) {
                        Entry::Occupied(mut e) => {
                            if let Some(set) = e.get_mut() {
                                set.insert(index);
                            }
                        }
                        Entry::Vacant(e) => {
                            e.insert(Some(BTreeSet::from([index])));
                        }
                    }
                }
            }
        }
        // A global used other than through a constant member index keeps every member.
        for (h, expr) in arena.iter() {
            if let Expression::GlobalVariable(g) = *expr {
                let other_use = arena.iter().any(|(_, e)| {
                    !matches!(e, Expression::AccessIndex { .. })
                        && crate::walk::expression_operands(e).contains(&h)
                });
                if other_use || !member_bases.contains(&h) && references(function, h) {
                    used.insert(g, None);
                }
            }
        }
    }
    let mut removed = Vec::new();
    let globals: Vec<_> = module.global_variables.iter().map(|(h, _)| h).collect();
    let mut index_maps: HashMap<Handle<GlobalVariable>, Vec<Option<u32>>> = HashMap::new();
    for g in globals {
        let var = &module.global_variables[g];
        let (naga::AddressSpace::Uniform, Some(binding)) = (var.space, var.binding) else {
            continue;
        };
        let Some(Some(keep)) = used.get(&g) else {
            continue;
        };
        let ty = module.types[var.ty].clone();
        let TypeInner::Struct { members, span } = ty.inner else {
            continue;
        };
        if keep.len() == members.len() {
            continue;
        }
        let ctx = module.to_ctx();
        let end = |m: &naga::StructMember| m.offset + module.types[m.ty].inner.size(ctx);
        let kept: Vec<_> = members
            .iter()
            .enumerate()
            .filter(|(i, _)| keep.contains(&(*i as u32)))
            .map(|(_, m)| m.clone())
            .collect();
        let new_span = kept
            .iter()
            .map(end)
            .max()
            .unwrap_or(0)
            .next_multiple_of(16)
            .min(span);
        let mut index_map = vec![None; members.len()];
        let mut next = 0;
        for (i, slot) in index_map.iter_mut().enumerate() {
            if keep.contains(&(i as u32)) {
                *slot = Some(next);
                next += 1;
            }
        }
        if let Some(block) = interface
            .uniform_blocks
            .iter_mut()
            .find(|b| (b.set, b.binding) == (binding.group, binding.binding))
        {
            let kept_ranges: Vec<_> = kept.iter().map(|m| m.offset..end(m)).collect();
            block.members.retain(|m| {
                let stays = kept_ranges.iter().any(|r| r.contains(&m.offset));
                if !stays {
                    removed.push(m.name.clone());
                }
                stays
            });
            block.size = new_span;
        }
        let new_ty = module.types.insert(
            Type {
                name: ty.name.clone(),
                inner: TypeInner::Struct {
                    members: kept,
                    span: new_span,
                },
            },
            Span::UNDEFINED,
        );
        module.global_variables[g].ty = new_ty;
        index_maps.insert(g, index_map);
    }
    let renumber = |function: &mut naga::Function| {
        let bases: HashMap<Handle<Expression>, Handle<GlobalVariable>> = function
            .expressions
            .iter()
            .filter_map(|(h, e)| match *e {
                Expression::GlobalVariable(g) if index_maps.contains_key(&g) => Some((h, g)),
                _ => None,
            })
            .collect();
        for (_, expr) in function.expressions.iter_mut() {
            if let Expression::AccessIndex { base, index } = expr {
                if let Some(g) = bases.get(base) {
                    if let Some(Some(new)) = index_maps[g].get(*index as usize) {
                        *index = *new;
                    }
                }
            }
        }
    };
    for (_, f) in module.functions.iter_mut() {
        renumber(f);
    }
    for ep in module.entry_points.iter_mut() {
        renumber(&mut ep.function);
    }
    // Blocks whose global is gone (nothing reads it) leave the map.
    let module_ref = &*module;
    interface.uniform_blocks.retain(|b| {
        let stays = block_global(module_ref, b.set, b.binding).is_some();
        if !stays {
            removed.extend(b.members.iter().map(|m| m.name.clone()));
        }
        stays
    });
    removed
}

/// Whether a statement of `function` refers to `h` directly.
fn references(function: &naga::Function, h: Handle<Expression>) -> bool {
    let mut found = false;
    crate::walk::each_statement(&function.body, &mut |stmt| {
        crate::walk::statement_operands_mut(&mut stmt.clone(), &mut |e| found |= *e == h);
    });
    found
}

/// std140 alignment and size of a block member the repacking handles (scalars, vectors,
/// matrices with 3 or 4 rows); `None` for anything else (structs, arrays, `matCx2`, whose
/// layout differs between std140 and naga's).
fn std140(module: &Module, ty: Handle<Type>) -> Option<(u32, u32)> {
    match module.types[ty].inner {
        TypeInner::Scalar(s) if s.width == 4 => Some((4, 4)),
        TypeInner::Vector { size, scalar } if scalar.width == 4 => match size as u32 {
            2 => Some((8, 8)),
            3 => Some((16, 12)),
            _ => Some((16, 16)),
        },
        TypeInner::Matrix {
            columns,
            rows,
            scalar,
        } if scalar.width == 4 && rows as u32 >= 3 => Some((16, 16 * columns as u32)),
        _ => None,
    }
}

/// Repacks the uniform blocks the stages of a pair still read: the members left keep their
/// order and take std140 offsets from 0, in both stages alike (they share the block), and the
/// interface maps follow. A block with a member the repacking does not handle keeps its
/// offsets. Returns whether anything moved.
pub fn repack(stages: &mut [(&mut Module, &mut InterfaceMap)]) -> bool {
    let mut keys: Vec<(u32, u32)> = stages
        .iter()
        .flat_map(|(_, i)| i.uniform_blocks.iter().map(|b| (b.set, b.binding)))
        .collect();
    keys.sort();
    keys.dedup();
    let mut moved = false;
    for (set, binding) in keys {
        // The old offsets of the members left, in either stage, with their std140 layout.
        let mut members: Vec<(u32, u32, u32)> = Vec::new();
        let mut simple = true;
        for (module, _) in stages.iter() {
            let Some(g) = block_global(module, set, binding) else {
                continue;
            };
            let TypeInner::Struct { members: ref m, .. } =
                module.types[module.global_variables[g].ty].inner
            else {
                simple = false;
                continue;
            };
            for member in m {
                match std140(module, member.ty) {
                    Some((align, size)) => members.push((member.offset, align, size)),
                    None => simple = false,
                }
            }
        }
        if !simple || members.is_empty() {
            continue;
        }
        members.sort();
        members.dedup();
        let mut new_offset: HashMap<u32, u32> = HashMap::new();
        let mut at = 0u32;
        for &(old, align, size) in &members {
            at = at.next_multiple_of(align);
            new_offset.insert(old, at);
            at += size;
        }
        let span = at.next_multiple_of(16);
        for (module, interface) in stages.iter_mut() {
            let Some(g) = block_global(module, set, binding) else {
                continue;
            };
            let ty = module.types[module.global_variables[g].ty].clone();
            let TypeInner::Struct { members: m, .. } = ty.inner else {
                continue;
            };
            let m: Vec<_> = m
                .into_iter()
                .map(|mut member| {
                    moved |= new_offset[&member.offset] != member.offset;
                    member.offset = new_offset[&member.offset];
                    member
                })
                .collect();
            let new_ty = module.types.insert(
                Type {
                    name: ty.name,
                    inner: TypeInner::Struct { members: m, span },
                },
                Span::UNDEFINED,
            );
            module.global_variables[g].ty = new_ty;
            if let Some(block) = interface
                .uniform_blocks
                .iter_mut()
                .find(|b| (b.set, b.binding) == (set, binding))
            {
                for member in &mut block.members {
                    if let Some(&new) = new_offset.get(&member.offset) {
                        member.offset = new;
                    }
                }
                block.size = span;
            }
        }
    }
    moved
}
