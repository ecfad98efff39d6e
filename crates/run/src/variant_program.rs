//! A variant's program (`halfway::variant`), built by the one mechanism in its two kinds of
//! step: the variant's defines in the canonical shaders, then its module transforms on the
//! validated modules (the scene specialisation of both stages, then the fragment stage in
//! `f16`), then the pair compiled for the runners like any other, and for `mediump` the
//! fragment SPIR-V decorated `RelaxedPrecision`.

use super::program::{canonical_pair, program_name, CompiledProgram};
use super::{specialized, Error};
use crate::scene::Scene;
use crate::scene::SceneVariant;
use halfway::variant::{PrecisionAxis, Variant};
use halfway::Via;

/// `variant`'s program for `scene`, which the variant was applied to
/// ([`Variant::apply`]: its program, shininess and tessellation are the variant's).
pub fn program(variant: &Variant, scene: &Scene, via: Via) -> Result<CompiledProgram, Error> {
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
    let mut program = CompiledProgram::new(program_name(scene.program), vert, frag, clip)?;
    if variant.precision == PrecisionAxis::Mediump {
        let (words, _) = halfway::precision::relaxed::decorate(&program.fragment.spirv)
            .map_err(|e| Error::Interface(e.to_string()))?;
        program.fragment.spirv = words;
    }
    Ok(program)
}
