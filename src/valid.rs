//! naga's validator: every module passes it before any back end runs, since the back ends
//! assume a valid module and need the `ModuleInfo` it computes. One rule of every target's
//! that naga's validator does not check is added after it ([`check_workgroup_use`]).

use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};

use crate::diagnostic::Diagnostic;
use crate::guard;

/// Validates `module`. `map_span` turns a span in the text naga parsed into a span in the
/// user's file (identity for most inputs; the legacy lowering's source map for legacy GLSL).
pub fn validate(
    file: &str,
    module: &naga::Module,
    map_span: &(dyn Fn(std::ops::Range<usize>) -> Option<std::ops::Range<usize>> + Sync),
) -> Result<ModuleInfo, Diagnostic> {
    let result = guard::isolate(file, "naga's validator", || {
        Validator::new(ValidationFlags::all(), Capabilities::all()).validate(module)
    })?;
    let info = result.map_err(|error| {
        let mut diag = Diagnostic::error(
            file,
            format!("invalid shader: {}", full_message(error.as_inner())),
        );
        // naga lists spans outermost first (the function, then the expression): point at the
        // innermost one that maps into the user's file.
        let spans: Vec<_> = error
            .spans()
            .filter_map(|(span, label)| Some((map_span(span.to_range()?)?, label)))
            .collect();
        if let Some((span, label)) = spans.last() {
            diag = diag.with_span(span.clone()).with_label(label.as_str());
        }
        diag
    })?;
    check_workgroup_use(file, module, &info, map_span)?;
    Ok(info)
}

/// Workgroup memory belongs to compute, task and mesh entry points. naga's validator lets a
/// vertex or fragment entry point reach a workgroup variable (directly or through a call),
/// and every writer then writes what its own compiler rejects: SPIR-V that spirv-val refuses
/// (VUID-StandaloneSpirv-None-04645), `shared` outside GLSL compute, `groupshared` outside HLSL
/// compute. The SPIR-V fuzzer found it.
fn check_workgroup_use(
    file: &str,
    module: &naga::Module,
    info: &ModuleInfo,
    map_span: &(dyn Fn(std::ops::Range<usize>) -> Option<std::ops::Range<usize>> + Sync),
) -> Result<(), Diagnostic> {
    use naga::{AddressSpace, ShaderStage};
    for (index, entry) in module.entry_points.iter().enumerate() {
        let stage = match entry.stage {
            ShaderStage::Compute | ShaderStage::Task | ShaderStage::Mesh => continue,
            ShaderStage::Vertex => "vertex",
            ShaderStage::Fragment => "fragment",
            _ => "ray-tracing",
        };
        let uses = info.get_entry_point(index);
        let used = module.global_variables.iter().find(|(handle, var)| {
            var.space == AddressSpace::WorkGroup && !uses[*handle].is_empty()
        });
        if let Some((handle, var)) = used {
            let mut diag = Diagnostic::error(
                file,
                format!(
                    "invalid shader: the {stage} entry point `{}` uses the workgroup variable `{}`: only compute shaders have workgroup memory",
                    entry.name,
                    var.name.as_deref().unwrap_or("(unnamed)")
                ),
            );
            let span = module.global_variables.get_span(handle).to_range();
            if let Some(span) = span.and_then(map_span) {
                diag = diag.with_span(span).with_label("declared here");
            }
            return Err(diag);
        }
    }
    Ok(())
}

/// An error's message followed by its sources' messages: naga nests the useful part.
pub fn full_message(error: &dyn std::error::Error) -> String {
    let mut message = error.to_string();
    let mut source = error.source();
    while let Some(inner) = source {
        let text = inner.to_string();
        if !message.contains(&text) {
            message.push_str(": ");
            message.push_str(&text);
        }
        source = inner.source();
    }
    message
}
