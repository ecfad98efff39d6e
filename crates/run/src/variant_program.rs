//! A variant's program (`halfway::variant`), built by the one mechanism in its two kinds of
//! step: the variant's defines in the canonical shaders, then its module transforms on the
//! validated modules (the scene specialisation of both stages, then the fragment stage in
//! `f16`), then the pair compiled for the runners like any other, and for `mediump` the
//! fragment SPIR-V decorated `RelaxedPrecision`.

use super::program::{canonical_pair, program_name, CompiledProgram};
use super::uniforms::ClipDepth;
use super::{specialized, Error};
use crate::scene::Scene;
use crate::scene::SceneVariant;
use halfway::variant::{PrecisionAxis, Variant};
use halfway::{Parsed, Via};

/// `variant`'s program for `scene`, which the variant was applied to
/// ([`Variant::apply`]: its program, shininess and tessellation are the variant's).
pub fn program(variant: &Variant, scene: &Scene, via: Via) -> Result<CompiledProgram, Error> {
    let (vert, frag, clip) = stages(variant, scene, via)?;
    let mut program = CompiledProgram::new(program_name(scene.program), vert, frag, clip)?;
    if variant.precision == PrecisionAxis::Mediump {
        let (words, _) = halfway::precision::relaxed::decorate(&program.fragment.spirv)
            .map_err(|e| Error::Interface(e.to_string()))?;
        program.fragment.spirv = words;
    }
    Ok(program)
}

/// `variant`'s two stages as validated modules, before any writer: its defines, then its
/// module transforms (what a writer of any target takes; `mediump` is a pass on the SPIR-V
/// and has no part here).
pub fn stages(
    variant: &Variant,
    scene: &Scene,
    via: Via,
) -> Result<(Parsed, Parsed, ClipDepth), Error> {
    let defines = variant.defines_for(scene)?;
    let (vert, frag, clip) = canonical_pair(scene.program, via, &defines)?;
    let (vert, frag) = if variant.specialized {
        let spec = specialized::specialization(scene, "scene", &[&vert, &frag], clip)?;
        halfway::specialize_pair(&vert, &frag, &spec)?
    } else {
        (vert, frag)
    };
    let frag = match variant.precision {
        PrecisionAxis::F16 => halfway::precision::f16::transform(&frag)?,
        PrecisionAxis::Highp | PrecisionAxis::Mediump => frag,
    };
    Ok((vert, frag, clip))
}
