//! What a variant changes in the scene the host feeds the shaders, and the defines it
//! needs for that scene.

use super::{Error, Model, Rate, Variant};
use crate::scene::{Program, Scene, Specular};

impl Variant {
    /// `scene` as this variant draws it: the program (per fragment or Gouraud), the `mode`
    /// uniform, the tessellation. The HLSL program has no variants but the canonical one.
    pub fn apply(&self, scene: &Scene) -> Result<Scene, Error> {
        if scene.program == Program::Hlsl && *self != Variant::canonical() {
            return Err(Error(format!(
                "variant `{self}` applies to the GLSL programs (blinn_phong, blinn_phong_gouraud); the HLSL program has only `canonical`"
            )));
        }
        let mut scene = scene.clone();
        if scene.program != Program::Hlsl {
            scene.program = match self.rate {
                Rate::PerFragment => Program::BlinnPhong,
                Rate::Gouraud => Program::BlinnPhongGouraud,
            };
        }
        if self.model == Model::Phong {
            scene.material.specular_model = Specular::Phong;
        }
        if let Some((stacks, slices)) = self.tessellation.grid() {
            scene.geometry.sphere_stacks = stacks;
            scene.geometry.sphere_slices = slices;
        }
        Ok(scene)
    }

    /// The defines for a scene this variant was applied to (its exponent decides the
    /// number of squarings).
    pub fn defines_for(&self, scene: &Scene) -> Result<Vec<(String, String)>, Error> {
        let exponent = match scene.material.specular_model {
            Specular::BlinnPhong => scene.material.shininess,
            Specular::Phong => scene.material.shininess / 4.0,
        };
        self.defines(exponent)
    }
}
