//! The interface between the stages of a pair, shrunk to what the specialised fragment stage
//! still reads: varyings it no longer reads leave both stages, and attributes that only fed
//! them leave the vertex stage.
//!
//! Only a pair can do this (a varying belongs to both stages), so it runs after both stages
//! are folded and pruned. naga's front ends copy each input argument into a private global
//! and build the outputs from private globals, so an unread varying shows as a private
//! nobody loads: [`super::prune::drop_unread_privates`] removes the copies, the argument is
//! then unread and leaves the fragment entry point, its member leaves the vertex stage's
//! output struct, and pruning the vertex stage again shows which attributes nothing reads.
//! Inputs and outputs as separate located arguments and a composed output struct are what
//! every front end here writes (GLSL, HLSL via SPIR-V); a fragment stage that takes a struct
//! argument (WGSL's `in: VertexOutput`) keeps its varyings.

use std::collections::HashSet;

use naga::{Binding, Expression, Function, Handle, Module, ShaderStage, Statement, TypeInner};

use super::prune;
use crate::parsed::Unvalidated;
use crate::walk;

/// What left the interface, by each stage's interface-map names (the stages of an HLSL pair
/// name one varying differently).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Shrunk {
    /// The varyings removed, by the vertex stage's names.
    pub vertex_varyings: Vec<String>,
    /// The same varyings, by the fragment stage's names.
    pub fragment_varyings: Vec<String>,
    /// Vertex attributes removed (they only fed removed varyings).
    pub attributes: Vec<String>,
    /// Whether either module changed (it then needs compacting and validating again).
    pub changed: bool,
}

/// Removes the varyings `frag` no longer reads from both stages and the attributes that only
/// fed them from `vert`, and updates both interface maps. Where [`Shrunk::changed`], the
/// modules need `naga::compact` and validation afterwards. The varyings stay when the vertex
/// stage's outputs are not in the shape described in the module docs.
pub fn shrink(vert: &mut Unvalidated, frag: &mut Unvalidated) -> Shrunk {
    let (Some(v), Some(f)) = (
        entry(&vert.module, ShaderStage::Vertex),
        entry(&frag.module, ShaderStage::Fragment),
    ) else {
        return Shrunk::default();
    };
    let pruned = prune_privates(&mut frag.module);
    let unread = unread_arguments(&frag.module.entry_points[f].function);
    let locations: HashSet<u32> = unread.iter().map(|&(_, l)| l).collect();
    if locations.is_empty() || !drop_outputs(&mut vert.module, v, &locations) {
        return Shrunk {
            changed: pruned,
            ..Shrunk::default()
        };
    }
    remove_arguments(
        &mut frag.module.entry_points[f].function,
        &unread.iter().map(|&(i, _)| i).collect(),
    );
    prune_privates(&mut vert.module);
    let attributes = unread_arguments(&vert.module.entry_points[v].function);
    remove_arguments(
        &mut vert.module.entry_points[v].function,
        &attributes.iter().map(|&(i, _)| i).collect(),
    );
    let attribute_locations: HashSet<u32> = attributes.iter().map(|&(_, l)| l).collect();
    let drop = |parsed: &mut Unvalidated| {
        let mut gone = Vec::new();
        parsed.interface.varyings.retain(|var| {
            let go = locations.contains(&var.location);
            if go {
                gone.push(var.name.clone());
            }
            !go
        });
        gone
    };
    let mut shrunk = Shrunk {
        vertex_varyings: drop(vert),
        fragment_varyings: drop(frag),
        attributes: Vec::new(),
        changed: true,
    };
    vert.interface.attributes.retain(|a| {
        let gone = attribute_locations.contains(&a.location);
        if gone {
            shrunk.attributes.push(a.name.clone());
        }
        !gone
    });
    shrunk
}

fn entry(module: &Module, stage: ShaderStage) -> Option<usize> {
    module.entry_points.iter().position(|ep| ep.stage == stage)
}

/// Drops stores into private globals nobody reads and prunes what they leave, until no more
/// goes. Returns whether any went.
fn prune_privates(module: &mut Module) -> bool {
    let mut changed = false;
    while prune::drop_unread_privates(module) > 0 {
        changed = true;
        for (_, function) in module.functions.iter_mut() {
            prune::prune_function(function);
        }
        for ep in module.entry_points.iter_mut() {
            prune::prune_function(&mut ep.function);
        }
    }
    changed
}

/// The expressions the statements of `function` reach.
fn live(function: &Function) -> HashSet<Handle<Expression>> {
    let mut roots = Vec::new();
    walk::each_statement(&function.body, &mut |stmt| {
        walk::statement_operands_mut(&mut stmt.clone(), &mut |h| roots.push(*h));
    });
    let mut live = HashSet::new();
    while let Some(h) = roots.pop() {
        if live.insert(h) {
            roots.extend(walk::expression_operands(&function.expressions[h]));
        }
    }
    live
}

/// The located arguments nothing reads: (argument index, location).
fn unread_arguments(function: &Function) -> Vec<(usize, u32)> {
    let live = live(function);
    let read: HashSet<u32> = live
        .iter()
        .filter_map(|&h| match function.expressions[h] {
            Expression::FunctionArgument(i) => Some(i),
            _ => None,
        })
        .collect();
    function
        .arguments
        .iter()
        .enumerate()
        .filter_map(|(i, arg)| match arg.binding {
            Some(Binding::Location { location, .. }) if !read.contains(&(i as u32)) => {
                Some((i, location))
            }
            _ => None,
        })
        .collect()
}

/// Removes the arguments `gone` (none of them read) and renumbers the others.
fn remove_arguments(function: &mut Function, gone: &HashSet<usize>) {
    if gone.is_empty() {
        return;
    }
    let mut map = Vec::new();
    let mut next = 0u32;
    for i in 0..function.arguments.len() {
        map.push((!gone.contains(&i)).then(|| {
            next += 1;
            next - 1
        }));
    }
    let mut index = 0;
    function.arguments.retain(|_| {
        index += 1;
        !gone.contains(&(index - 1))
    });
    for (_, expr) in function.expressions.iter_mut() {
        if let Expression::FunctionArgument(i) = expr {
            match map[*i as usize] {
                Some(new) => *i = new,
                // Unread, so unreachable; `compact` drops it.
                None => *expr = Expression::Literal(naga::Literal::Bool(false)),
            }
        }
    }
}

/// Removes the members at `locations` from the output struct of the vertex entry point
/// `ep` and from the value every `return` composes. Returns false, changing nothing, when
/// the outputs are not one struct that only `return`s compose.
fn drop_outputs(module: &mut Module, ep: usize, locations: &HashSet<u32>) -> bool {
    let function = &module.entry_points[ep].function;
    let Some(result) = function.result.as_ref().filter(|r| r.binding.is_none()) else {
        return false;
    };
    let old = result.ty;
    let TypeInner::Struct { members, .. } = &module.types[old].inner else {
        return false;
    };
    let keep: Vec<bool> = members
        .iter()
        .map(|m| !matches!(m.binding, Some(Binding::Location { location, .. }) if locations.contains(&location)))
        .collect();
    // Each location the fragment stage dropped must be an output here.
    let outputs: HashSet<u32> = members
        .iter()
        .filter_map(|m| match m.binding {
            Some(Binding::Location { location, .. }) => Some(location),
            _ => None,
        })
        .collect();
    if !locations.is_subset(&outputs) {
        return false;
    }
    // Every value of the struct type is a Compose that only a `return` uses.
    let mut returned = Vec::new();
    walk::each_statement(&function.body, &mut |stmt| {
        if let Statement::Return { value } = stmt {
            returned.push(*value);
        }
    });
    let composes: Vec<Handle<Expression>> = function
        .expressions
        .iter()
        .filter(|(_, e)| matches!(e, Expression::Compose { ty, .. } if *ty == old))
        .map(|(h, _)| h)
        .collect();
    let used_elsewhere = function.expressions.iter().any(|(_, e)| {
        matches!(e, Expression::ZeroValue(ty) if *ty == old)
            || walk::expression_operands(e)
                .iter()
                .any(|h| composes.contains(h))
    }) || function.local_variables.iter().any(|(_, l)| l.ty == old);
    if used_elsewhere
        || returned
            .iter()
            .any(|v| !v.is_some_and(|v| composes.contains(&v)))
    {
        return false;
    }
    let mut layouter = naga::proc::Layouter::default();
    if layouter.update(module.to_ctx()).is_err() {
        return false;
    }
    let mut kept = Vec::new();
    let (mut offset, mut alignment) = (0, naga::proc::Alignment::ONE);
    for (member, _) in members.iter().zip(&keep).filter(|(_, k)| **k) {
        let layout = layouter[member.ty];
        offset = layout.alignment.round_up(offset);
        kept.push(naga::StructMember {
            offset,
            ..member.clone()
        });
        offset += layout.size;
        alignment = alignment.max(layout.alignment);
    }
    let ty = naga::Type {
        name: module.types[old].name.clone(),
        inner: TypeInner::Struct {
            members: kept,
            span: alignment.round_up(offset),
        },
    };
    let span = module.types.get_span(old);
    let new = module.types.insert(ty, span);
    let function = &mut module.entry_points[ep].function;
    if let Some(result) = function.result.as_mut() {
        result.ty = new;
    }
    for h in composes {
        if let Expression::Compose { ty, components } = &mut function.expressions[h] {
            *ty = new;
            let mut k = keep.iter();
            components.retain(|_| *k.next().unwrap_or(&true));
        }
    }
    true
}
