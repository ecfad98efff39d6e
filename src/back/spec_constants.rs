//! Overrides kept as SPIR-V specialization constants. naga's SPIR-V writer refuses a module
//! with overrides, so [`super::overrides`] gives them their defaults; a pipeline could then no
//! longer set them, as it can set a GLSL `layout(constant_id)` constant compiled by glslang.
//! Where an override reaches the output as one constant of its own, that constant becomes an
//! `OpSpecConstant` with the override's default and a `SpecId` (its `@id` / `constant_id`, else
//! the first id no override holds, in declaration order), and the composites built of it
//! `OpSpecConstantComposite`.
//!
//! Which constant is the override's is found by writing the module twice, each override set
//! to one of two sentinel values: the two outputs must differ exactly in one `OpConstant`'s
//! value per override. Anything else (the override folded into other values, used in a type,
//! a bool or 64-bit override, a sentinel the module holds anyway) keeps the output with the
//! defaults, which is what naga's CLI writes.

use naga::back::PipelineConstants;
use naga::{Expression, Literal, Module, Scalar};

use super::spv;
use crate::spirv_words;
use crate::spirv_words::{
    OP_CONSTANT, OP_CONSTANT_COMPOSITE, OP_DECORATE, OP_SPEC_CONSTANT, OP_SPEC_CONSTANT_COMPOSITE,
};

const DECORATION_SPEC_ID: u32 = 1;

/// An override this pass can keep: the key naga's `process_overrides` takes, its SpecId, its
/// default's bits, and its two sentinels' bits.
struct Kept {
    key: String,
    spec_id: u32,
    default: u32,
    sentinels: [u32; 2],
}

/// The overrides of `module` with their SpecIds and defaults, or `None` where one cannot be
/// kept (see the module docs).
fn keepable(module: &Module) -> Option<Vec<Kept>> {
    let taken: Vec<u16> = module.overrides.iter().filter_map(|(_, o)| o.id).collect();
    let mut free = (0..=u16::MAX).filter(|id| !taken.contains(id));
    let mut kept = Vec::new();
    for (k, (_, o)) in module.overrides.iter().enumerate() {
        let default = match module.global_expressions[o.init?] {
            Expression::Literal(Literal::F32(v))
                if module.types[o.ty].inner.scalar() == Some(Scalar::F32) =>
            {
                v.to_bits()
            }
            Expression::Literal(Literal::I32(v)) => v as u32,
            Expression::Literal(Literal::U32(v)) => v,
            _ => return None,
        };
        let (key, spec_id) = match o.id {
            Some(id) => (id.to_string(), u32::from(id)),
            None => (o.name.clone()?, u32::from(free.next()?)),
        };
        let k = u32::try_from(k).ok().filter(|k| *k < 0x1_0000)?;
        kept.push(Kept {
            key,
            spec_id,
            default,
            sentinels: [0x2b1e_0000 | k, 0x2b2e_0000 | k],
        });
    }
    Some(kept)
}

/// The SPIR-V of `module` with its overrides kept as specialization constants, or `None`
/// where they cannot be (the caller then writes the defaults).
pub fn written(
    file: &str,
    module: &Module,
    info: &naga::valid::ModuleInfo,
    entry: Option<&naga::EntryPoint>,
    version: Option<super::SpirvVersion>,
) -> Option<Vec<u32>> {
    let kept = keepable(module)?;
    if kept.is_empty() {
        return None;
    }
    let write = |which: usize| {
        let mut constants = PipelineConstants::default();
        for (k, (_, o)) in kept.iter().zip(module.overrides.iter()) {
            let value = match module.types[o.ty].inner.scalar()?.kind {
                naga::ScalarKind::Float => f64::from(f32::from_bits(k.sentinels[which])),
                _ => f64::from(k.sentinels[which]),
            };
            constants.insert(k.key.clone(), value);
        }
        let ep = entry.map(|ep| (ep.stage, ep.name.as_str()));
        let (m, i) =
            naga::back::pipeline_constants::process_overrides(module, info, ep, &constants).ok()?;
        spv::write(file, &m, &i, entry, version).ok()
    };
    let (a, b) = (write(0)?, write(1)?);
    patched(a, &b, &kept)
}

/// `a` with each override's constant made a specialization constant, where `a` and `b`
/// differ exactly in those constants' values.
fn patched(mut a: Vec<u32>, b: &[u32], kept: &[Kept]) -> Option<Vec<u32>> {
    if a.len() != b.len() {
        return None;
    }
    let instructions: Vec<(usize, usize, u32)> = spirv_words::module_instructions(&a)
        .ok()?
        .iter()
        .map(|i| (i.at, i.words.len(), i.opcode))
        .collect();
    let mut specs: Vec<(usize, &Kept)> = Vec::new();
    for (w, (x, y)) in a.iter().zip(b).enumerate() {
        if x == y {
            continue;
        }
        let k = kept.iter().find(|k| k.sentinels == [*x, *y])?;
        let &(at, _, opcode) = instructions
            .iter()
            .find(|(at, n, _)| (*at..at + n).contains(&w))?;
        if opcode != OP_CONSTANT || w != at + 3 || specs.iter().any(|(_, s)| s.key == k.key) {
            return None;
        }
        specs.push((at, k));
    }
    let mut spec_ids: Vec<u32> = Vec::new();
    let mut decorations = Vec::new();
    for &(at, k) in &specs {
        a[at] = (a[at] & 0xffff_0000) | OP_SPEC_CONSTANT;
        a[at + 3] = k.default;
        spec_ids.push(a[at + 2]);
        decorations.extend([
            (4 << 16) | OP_DECORATE,
            a[at + 2],
            DECORATION_SPEC_ID,
            k.spec_id,
        ]);
    }
    // A constant composite of a specialization constant is one too (definitions come before
    // their uses, so one pass in order finds composites of composites).
    for &(at, count, opcode) in &instructions {
        if opcode == OP_CONSTANT_COMPOSITE
            && a[at + 3..at + count].iter().any(|id| spec_ids.contains(id))
        {
            a[at] = (a[at] & 0xffff_0000) | OP_SPEC_CONSTANT_COMPOSITE;
            spec_ids.push(a[at + 2]);
        }
    }
    // Decorations go with the annotations, before the first type.
    let types = instructions
        .iter()
        .find(|(_, _, op)| (19..=39).contains(op))?
        .0;
    a.splice(types..types, decorations);
    Some(a)
}
