//! `override`s (WGSL) and `layout(constant_id)` constants (GLSL, SPIR-V `OpSpecConstant`) for
//! the targets whose naga writer cannot hold them: every writer but WGSL's refuses a module
//! with overrides ("overrides should not be present at this stage"). naga's own CLI gives
//! each its declared default through `process_overrides` before writing, and so does halfway;
//! other values are `halfway specialize --constant`'s job, which runs the same function.

use std::borrow::Cow;

use naga::valid::ModuleInfo;
use naga::Module;

use crate::diagnostic::{Diagnostic, SpanMap};
use crate::valid::full_message;

/// `module` with every override replaced by its default (`Cow::Borrowed` when it has none).
/// An override without a default cannot be written, and the error points at it.
pub fn with_defaults<'a>(
    file: &str,
    module: &'a Module,
    info: &'a ModuleInfo,
    entry: Option<&naga::EntryPoint>,
    map_span: SpanMap<'_>,
) -> Result<(Cow<'a, Module>, Cow<'a, ModuleInfo>), Diagnostic> {
    if module.overrides.is_empty() {
        return Ok((Cow::Borrowed(module), Cow::Borrowed(info)));
    }
    if let Some((h, o)) = module.overrides.iter().find(|(_, o)| o.init.is_none()) {
        let name = o
            .name
            .clone()
            .or_else(|| o.id.map(|id| format!("constant_id {id}")))
            .unwrap_or_else(|| "(unnamed)".to_owned());
        let diag = Diagnostic::error(
            file,
            format!("override `{name}` has no default, and only WGSL output can leave it open"),
        )
        .with_note(
            "give it a default in the shader, or a value: halfway specialize --constant NAME=VALUE",
        );
        return Err(
            match module.overrides.get_span(h).to_range().and_then(map_span) {
                Some(span) => diag.with_span(span),
                None => diag,
            },
        );
    }
    let entry = entry.map(|ep| (ep.stage, ep.name.as_str()));
    naga::back::pipeline_constants::process_overrides(
        module,
        info,
        entry,
        &naga::back::PipelineConstants::default(),
    )
    .map_err(|e| {
        Diagnostic::error(
            file,
            format!(
                "cannot give the overrides their defaults: {}",
                full_message(&e)
            ),
        )
    })
}
