//! What naga's WGSL writer writes although WGSL cannot say it, caught before and after
//! writing, so that halfway never writes an invalid `.wgsl` file.
//!
//! - Before: WGSL has 1D textures only as `texture_1d<T>` and `texture_storage_1d<F, A>`; no
//!   1D array (`texture_1d_array`, `texture_storage_1d_array`) and no 1D depth texture
//!   (`texture_depth_1d`), which HLSL (`Texture1DArray`, `RWTexture1DArray`, a `Texture1D`
//!   read with `SampleCmp`) and SPIR-V have. naga writes the missing names anyway; a module
//!   with one is refused here with the resource's name.
//! - After: the text is parsed and validated again by naga's WGSL front end, the reader
//!   every WGSL consumer (wgpu, browsers via the same rules) applies. A writer gap not listed
//!   above becomes an error naming naga's complaint instead of a file nobody can load.

use naga::{ImageClass, ImageDimension, Module, TypeInner};

use crate::diagnostic::Diagnostic;
use crate::valid::full_message;

/// Refuses a module with a texture type WGSL does not have.
pub fn check_module(file: &str, module: &Module) -> Result<(), Diagnostic> {
    for (_, var) in module.global_variables.iter() {
        let inner = match module.types[var.ty].inner {
            TypeInner::BindingArray { base, .. } => &module.types[base].inner,
            ref other => other,
        };
        let TypeInner::Image {
            dim: ImageDimension::D1,
            arrayed,
            class,
        } = *inner
        else {
            continue;
        };
        let missing = match (arrayed, class) {
            (_, ImageClass::Depth { .. }) => "a 1D depth texture (`texture_depth_1d`)",
            (true, ImageClass::Storage { .. }) => {
                "a 1D-array storage texture (`texture_storage_1d_array`)"
            }
            (true, _) => "a 1D-array texture (`texture_1d_array`)",
            (false, _) => continue,
        };
        let name = var.name.as_deref().unwrap_or("(unnamed)");
        return Err(Diagnostic::error(
            file,
            format!("WGSL has no {missing}: `{name}` cannot be written as WGSL"),
        )
        .with_note(
            "use a 2D texture of height 1 (or a 2D array) in the source, or another target",
        ));
    }
    Ok(())
}

/// Parses and validates WGSL that naga wrote, as a consumer would read it.
pub fn check_text(file: &str, text: &str) -> Result<(), Diagnostic> {
    let invalid = |why: String| {
        Diagnostic::error(
            file,
            format!("naga's WGSL writer wrote WGSL that does not validate: {why}"),
        )
        .with_note("the input uses a construct WGSL (or naga's WGSL writer) cannot express")
    };
    let module = naga::front::wgsl::parse_str(text).map_err(|e| invalid(e.message().to_owned()))?;
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::all(),
    )
    .validate(&module)
    .map_err(|e| invalid(full_message(&e.into_inner())))?;
    Ok(())
}
