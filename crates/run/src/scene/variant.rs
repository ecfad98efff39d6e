//! What a variant changes in the scene the host feeds the shaders, and the defines it
//! needs for that scene.

use halfway::variant::{
    gamma_fit, Error, Forms, Gamma, Model, Normalize, Rate, Robustness, Variant,
};

use crate::scene::{Program, Scene, Specular};

/// The host-side half of a variant: the choices that live in the scene rather than in the
/// shader source (the `mode` uniform, the program, the tessellation). The core's
/// [`Variant`] knows only its source defines; drawing is this crate's job.
pub trait SceneVariant {
    /// `scene` as this variant draws it.
    fn apply(&self, scene: &Scene) -> Result<Scene, Error>;
    /// The `HALFWAY_*` defines this variant needs for `scene`.
    fn defines_for(&self, scene: &Scene) -> Result<Vec<(String, String)>, Error>;
}

impl SceneVariant for Variant {
    /// `scene` as this variant draws it: the program (`gouraud` picks the per-vertex one;
    /// otherwise the scene's stays), the `mode` uniform, the tessellation. The HLSL program
    /// takes `canonical` and `stable` (its one `HALFWAY_*` form).
    fn apply(&self, scene: &Scene) -> Result<Scene, Error> {
        let hlsl_stable = Variant {
            forms: Forms {
                robustness: Robustness::Stable,
                ..Forms::default()
            },
            ..Variant::canonical()
        };
        if scene.program == Program::Hlsl && *self != Variant::canonical() && *self != hlsl_stable {
            return Err(Error(format!(
                "variant `{self}` applies to the GLSL programs (blinn_phong, blinn_phong_gouraud); the HLSL program has `canonical` and `stable`"
            )));
        }
        if self.forms.gamma == Gamma::Fit && scene.material.screen_gamma != gamma_fit::GAMMA {
            return Err(Error(format!(
                "`gamma_fit` is fitted to screenGamma {}; this scene's is {}: use `pow` (the canonical form) or `gamma_sqrt` for 2.0",
                gamma_fit::GAMMA,
                scene.material.screen_gamma
            )));
        }
        let mut scene = scene.clone();
        // `gouraud` picks the per-vertex program; otherwise the scene's program stays.
        if self.rate == Rate::Gouraud {
            scene.program = Program::BlinnPhongGouraud;
        }
        if scene.program == Program::BlinnPhongGouraud
            && self.forms.normalize == Normalize::NoRenormalize
        {
            return Err(Error(
                "`no_renorm` concerns the per-fragment program; this scene's program is blinn_phong_gouraud, which normalises per vertex".into(),
            ));
        }
        if self.model == Model::Phong {
            scene.material.specular_model = Specular::Phong;
        }
        if self.model == Model::PhongFitted {
            // The shaders' Phong mode applies shininess/4: upload 4α for the fitted α.
            let alpha = halfway::exponent::phong_for_blinn(scene.material.shininess)
                .map_err(|e| Error(format!("`phong_fit`: {e}")))?;
            scene.material.specular_model = Specular::Phong;
            scene.material.shininess = 4.0 * alpha;
        }
        if let Some((stacks, slices)) = self.tessellation.grid() {
            scene.geometry.sphere_stacks = stacks;
            scene.geometry.sphere_slices = slices;
        }
        Ok(scene)
    }

    /// The defines for a scene this variant was applied to (its exponent decides the
    /// number of squarings).
    fn defines_for(&self, scene: &Scene) -> Result<Vec<(String, String)>, Error> {
        let exponent = match scene.material.specular_model {
            Specular::BlinnPhong => scene.material.shininess,
            Specular::Phong => scene.material.shininess / 4.0,
        };
        self.defines(exponent)
    }
}
