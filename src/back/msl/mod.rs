//! Metal Shading Language out.
//!
//! Resources get the slots of the interface map's `msl` section ([`slots`], a documented
//! rule); naga's placeholder bindings (`fake_missing_bindings`, which write `[[user(fakeN)]]`,
//! not valid MSL) are off, so a resource without a slot is an error, never an invalid file.

pub mod slots;

use naga::back::msl;

use crate::back::MslVersion;
use crate::diagnostic::Diagnostic;
use crate::interface::{MslSlots, MslTable};
use crate::valid::full_message;

/// Writes MSL for `entry` (`None`: every entry point), with the resource slots `slots`.
pub fn write(
    file: &str,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    version: MslVersion,
    entry: Option<&naga::EntryPoint>,
    slots: &MslSlots,
) -> Result<String, Diagnostic> {
    let resources = entry_point_resources(slots).map_err(|e| Diagnostic::error(file, e))?;
    let options = msl::Options {
        lang_version: (version.0, version.1),
        per_entry_point_map: module
            .entry_points
            .iter()
            .map(|ep| (ep.name.clone(), resources.clone()))
            .collect(),
        fake_missing_bindings: false,
        ..msl::Options::default()
    };
    let pipeline = msl::PipelineOptions {
        entry_point: entry.map(|ep| (ep.stage, ep.name.clone())),
        ..msl::PipelineOptions::default()
    };
    let (text, translation) = msl::write_string(module, info, &options, &pipeline)
        .map_err(|e| Diagnostic::error(file, format!("MSL back end: {}", full_message(&e))))?;
    // naga leaves an entry point out of the text, and says so only here, when one of its
    // resources has no slot.
    let written: Vec<&naga::EntryPoint> = match entry {
        Some(ep) => vec![ep],
        None => module.entry_points.iter().collect(),
    };
    for (ep, name) in written.iter().zip(&translation.entry_point_names) {
        if let Err(error) = name {
            return Err(Diagnostic::error(
                file,
                format!("MSL back end: entry point `{}`: {error}", ep.name),
            ));
        }
    }
    Ok(text)
}

/// Metal's argument-table sizes (the Metal feature set tables: 31 buffers, 128 textures and
/// 16 samplers per stage).
fn table_size(table: MslTable) -> u32 {
    match table {
        MslTable::Buffer => 31,
        MslTable::Texture => 128,
        MslTable::Sampler => 16,
    }
}

/// A slot that fits its table, as naga takes it.
fn fit(table: MslTable, slot: u32) -> Result<u8, String> {
    if slot < table_size(table) {
        Ok(slot as u8)
    } else {
        Err(format!(
            "MSL back end: the shader needs {} {table:?} slots, Metal has {}",
            slot + 1,
            table_size(table)
        ))
    }
}

/// naga's per-entry-point binding map for the interface map's slots.
fn entry_point_resources(slots: &MslSlots) -> Result<msl::EntryPointResources, String> {
    let resources = slots
        .resources
        .iter()
        .map(|resource| {
            let slot = fit(resource.table, resource.slot)?;
            let target = match resource.table {
                MslTable::Buffer => msl::BindTarget {
                    buffer: Some(slot),
                    ..Default::default()
                },
                MslTable::Texture => msl::BindTarget {
                    texture: Some(slot),
                    ..Default::default()
                },
                MslTable::Sampler => msl::BindTarget {
                    sampler: Some(msl::BindSamplerTarget::Resource(slot)),
                    ..Default::default()
                },
            };
            Ok((
                naga::ResourceBinding {
                    group: resource.set,
                    binding: resource.binding,
                },
                target,
            ))
        })
        .collect::<Result<_, String>>()?;
    let buffer = |slot: Option<u32>| slot.map(|s| fit(MslTable::Buffer, s)).transpose();
    Ok(msl::EntryPointResources {
        resources,
        immediates_buffer: buffer(slots.immediates_buffer)?,
        sizes_buffer: buffer(slots.sizes_buffer)?,
    })
}
