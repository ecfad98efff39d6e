//! The one feed: a program's attributes, uniforms and samplers, by the names its source gives
//! them, turned into vertex streams, uniform values and textures from the scene, its
//! geometry and the user's feed file. Every runner and harness asks it — the Vulkan scene
//! render (and with it wgpu, bench, stress and `smoke::Program`), the GL runner and the
//! cross-check — so one set of rules and one set of messages holds for all of them.
//!
//! # The feed file (`--feed FILE`, alias `--uniforms`)
//!
//! ```toml
//! u_tint = [1.0, 0.5, 0.25]            # a value: float, vecN (ivecN, bvecN), true/false
//! weights = [0.1, 0.2, 0.7]            # float weights[3]: the elements one after another
//! u_mvp = "model_view_projection"      # a role: the scene's matrix, whatever the name
//! [light]                              # struct light { vec3 position; ... }
//! position = "light_position"
//! [attributes]                         # attribute → stream
//! a_color = "color"
//! a_weight = 0.5                       # a constant (1 to 4 numbers)
//! a_offset = [[0.0, 0.1], [0.1, 0.0], [0.0, 0.0], [0.1, 0.1]]   # one list per vertex
//! ```
//!
//! Values are [`crate::values`]'s format. `attributes` is the streams' table, so a uniform
//! struct of that name cannot be set here.
//!
//! # Attributes
//!
//! An attribute (float or vec2–4) is fed, in this order, from the stream its entry in
//! `[attributes]` names (`position`, `normal`, `uv`, `color`, `tangent`, `index`, a constant,
//! per-vertex lists: [`Stream`]), or from the stream its spelling says ([`Stream::guess`]:
//! `aVertexColor` is a colour), with a note that says what was guessed. A name that says
//! nothing is an error at its declaration that lists the streams.
//!
//! # Uniforms
//!
//! A uniform takes, in this order: the file's value; the file's role ([`Role`]: `model`,
//! `view`, `projection`, `model_view`, `model_view_projection`, `normal_matrix`, their
//! `inverse_*`, `camera_position`, `light_position`, `viewport_size`, `time`); the scene's
//! value for a canonical name (`lightPos`, and the members the legacy lowering adds, such as
//! `halfway_DepthRange_near`); the role its spelling says where its type fits the role
//! (`u_mvp`, `uMVPMatrix`, `modelViewMatrix`, `normalMatrix`: [`Role::guess`]), with a note.
//! A role on a uniform of the wrong type is an error at the file's key. A uniform with none
//! of these keeps its initial value — its initializer, else 0, where GL starts every
//! uniform — so that GL and Vulkan draw the same picture; a note names it, and
//! [`FeedFile::strict`] (`--strict`) makes it an error at its declaration.
//!
//! # Samplers
//!
//! Each sampler samples the generated texture of its name ([`Texture::generated`]), on both
//! sides.

mod file;
mod roles;
mod streams;

use std::cell::RefCell;
use std::collections::BTreeMap;

use crate::scene::Scene;
use crate::texture::{Texture, TextureKind};
use crate::uniforms::{self, ClipDepth, UniformBuffer, Value, VertexStream};
use crate::Error;
use halfway::interface::{Attribute, SamplerBinding, UniformBlock};
use halfway::InterfaceMap;
use halfway::{Diagnostic, Diagnostics, Severity, Source};

pub use file::FeedFile;
pub use roles::Role;
pub use streams::{Geometry, Stream};

/// The feed file's table of attributes.
pub const ATTRIBUTES: &str = "attributes";

/// What a GL draw asks for its inputs: GL reports the names and types, the feed answers.
pub trait Feed {
    /// Per-vertex data for attribute `name` of GLSL type `ty` (`vec3`), or the located
    /// reason there is none.
    fn attribute(&self, name: &str, ty: &str) -> Result<Vec<f32>, Error>;
    /// The value of uniform `name` as the source spells it (`lightPos`, `light.position`,
    /// `lights[1].color`; an array without its `[0]`) of GLSL type `ty` (`mat4`, `float[3]`
    /// for an array); `None` leaves it at its initial value.
    fn uniform(&self, name: &str, ty: &str) -> Result<Option<Value>, Error>;
    /// The texture sampler uniform `name` of `kind` samples.
    fn texture(&self, name: &str, kind: TextureKind) -> Texture;
}

/// The scene's values, its geometry and the user's feed file ([`Scene::feed`]), by name.
#[derive(Debug)]
pub struct SceneFeed<'a> {
    scene: &'a Scene,
    geometry: Option<&'a Geometry>,
    clip: ClipDepth,
    /// The program's sources, where notes and errors about its names point.
    sources: Vec<(String, String)>,
    /// Attribute names another writer gave the inputs (naga's GLSL calls location N
    /// `_p2vs_locationN`), mapped back to the source names the streams are chosen by.
    aliases: BTreeMap<String, String>,
    notes: RefCell<Vec<Diagnostic>>,
}

impl<'a> SceneFeed<'a> {
    /// The feed of `scene` for a program whose projection maps to `clip`.
    pub fn new(scene: &'a Scene, clip: ClipDepth) -> SceneFeed<'a> {
        SceneFeed {
            scene,
            geometry: None,
            clip,
            sources: Vec::new(),
            aliases: BTreeMap::new(),
            notes: RefCell::new(Vec::new()),
        }
    }

    /// Attributes are fed from `geometry`.
    pub fn with_geometry(mut self, geometry: &'a Geometry) -> Self {
        self.geometry = Some(geometry);
        self
    }

    /// Notes and errors about a name point at its declaration in `sources` (binary SPIR-V,
    /// which has no text, is left out).
    pub fn with_sources(mut self, sources: &[&Source]) -> Self {
        self.sources = sources
            .iter()
            .filter_map(|s| Some((s.name.clone(), s.text().ok()?.to_owned())))
            .collect();
        self
    }

    /// Maps naga's GLSL input names to the source names of `attributes` by location.
    pub fn with_glsl_aliases(mut self, attributes: &[Attribute]) -> Self {
        for a in attributes {
            self.aliases
                .insert(format!("_p2vs_location{}", a.location), a.name.clone());
        }
        self
    }

    /// What the feed guessed or left at 0 so far, each once, in the order it happened.
    pub fn notes(&self) -> Vec<Diagnostic> {
        self.notes.borrow().clone()
    }

    fn file(&self) -> &FeedFile {
        &self.scene.feed
    }

    /// A message about `name`, at its declaration in the sources where one declares it.
    fn declared(&self, name: &str, severity: Severity, message: String) -> Diagnostic {
        let base = name.split(['[', '.']).next().unwrap_or(name);
        let found = self.sources.iter().find_map(|(file, text)| {
            let span = crate::locate::first_word(text, base)?;
            let mut d = Diagnostic::error(file, message.clone()).with_span(span);
            d.line_col = d.line_col(text);
            Some(d)
        });
        let file = self.sources.first().map_or("", |(f, _)| f.as_str());
        let mut d = found.unwrap_or_else(|| Diagnostic::error(file, message));
        d.severity = severity;
        d
    }

    fn note(&self, name: &str, message: String) {
        let d = self.declared(name, Severity::Note, message);
        let mut notes = self.notes.borrow_mut();
        if !notes.contains(&d) {
            notes.push(d);
        }
    }

    /// The data of attribute `name` of type `ty`, by the rules of the module doc.
    pub fn stream(&self, name: &str, ty: &str) -> Result<Vec<f32>, Error> {
        let name = self.aliases.get(name).map_or(name, String::as_str);
        let refuse = |message: String| self.declared(name, Severity::Error, message);
        let components = components(ty).ok_or_else(|| {
            one(refuse(format!(
                "attribute `{name}` is a {ty}: the feed gives float and vec2 to vec4 attributes"
            )))
        })?;
        let geometry = self.geometry.ok_or_else(|| {
            one(refuse(format!(
                "attribute `{name}`: this draw has no vertex streams"
            )))
        })?;
        let (stream, from_file) = match self.file().attributes.get(name) {
            Some(s) => (s.clone(), true),
            None => {
                let guessed = Stream::guess(name).ok_or_else(|| {
                    one(refuse(format!(
                        "cannot feed attribute `{name}`: its name says no stream; name one in the feed file's [{ATTRIBUTES}] (`{name} = \"color\"`)"
                    ))
                    .with_note(format!("the streams: {}", streams::NAMES)))
                })?;
                self.note(
                    name,
                    format!(
                        "attribute `{name}` is fed the `{}` stream, guessed from its name (the feed file's [{ATTRIBUTES}] says otherwise)",
                        guessed.describe()
                    ),
                );
                (guessed, false)
            }
        };
        geometry.data(&stream, components).map_err(|why| {
            let message = format!("cannot feed attribute `{name}` ({ty}): {why}");
            if from_file {
                one(self
                    .file()
                    .uniforms
                    .located(&format!("{ATTRIBUTES}.{name}"), message))
            } else {
                one(refuse(message))
            }
        })
    }

    /// The value of uniform `name` of type `ty`, by the rules of the module doc; `None`
    /// leaves it at its initial value.
    pub fn value(&self, name: &str, ty: &str) -> Result<Option<Value>, Error> {
        let file = self.file();
        if let Some(v) = file.uniforms.values.get(name) {
            return Ok(Some(v.clone()));
        }
        if let Some(role) = file.roles.get(name) {
            if !role.types().contains(&ty) {
                return Err(one(file.uniforms.located(
                    name,
                    format!(
                        "uniform `{name}` is a {ty}: the role `{}` takes {}",
                        role.name(),
                        role.types().join(" or ")
                    ),
                )));
            }
            return Ok(Some(role.value(self.scene, self.clip, ty)));
        }
        if let Some(v) = uniforms::value(self.scene, name, self.clip).filter(|v| fits(v, ty)) {
            return Ok(Some(v));
        }
        if let Some(role) = Role::guess(name).filter(|r| r.types().contains(&ty)) {
            self.note(
                name,
                format!(
                    "uniform `{name}` is given the scene's `{}`, guessed from its name (a feed file's `{name} = \"ROLE\"` says otherwise)",
                    role.name()
                ),
            );
            return Ok(Some(role.value(self.scene, self.clip, ty)));
        }
        let message = format!("uniform `{name}` ({ty}) has no value in the feed");
        if file.strict {
            return Err(one(self
                .declared(name, Severity::Error, message)
                .with_note("give it a value or a role in the feed file (`--feed FILE`); without --strict it keeps its initial value")));
        }
        self.note(
            name,
            format!(
                "{message}: it keeps its initial value (its initializer, else 0, as GL starts it)"
            ),
        );
        Ok(None)
    }

    /// The vertex streams of a translated stage's attributes, at the interface map's
    /// locations.
    pub fn vertex_streams(&self, attributes: &[Attribute]) -> Result<Vec<VertexStream>, Error> {
        attributes
            .iter()
            .map(|a| {
                let data = self.stream(&a.name, &a.ty)?;
                Ok(VertexStream {
                    location: a.location,
                    // `stream` refuses every type `components` does not know.
                    components: components(&a.ty).unwrap_or(0),
                    data,
                })
            })
            .collect()
    }

    /// Every block's bytes, each member from [`SceneFeed::value`] at the interface map's
    /// offsets; a member left at its initial value takes its GLSL 1.20 initializer, else 0.
    pub fn uniform_buffers(&self, blocks: &[UniformBlock]) -> Result<Vec<UniformBuffer>, Error> {
        uniforms::uniform_buffers_with(blocks, &|member| {
            let ty = match member.array_len {
                Some(n) => format!("{}[{n}]", member.ty),
                None => member.ty.clone(),
            };
            self.value(&member.name, &ty)
        })
    }
}

impl SceneFeed<'_> {
    /// Every sampler of the program's stages once (a sampler both stages read is one
    /// binding), with the texture the GL side binds to the same name.
    pub fn textures(
        &self,
        interfaces: &[&InterfaceMap],
    ) -> Result<Vec<(SamplerBinding, Texture)>, Error> {
        let mut out: Vec<(SamplerBinding, Texture)> = Vec::new();
        for map in interfaces {
            for s in &map.samplers {
                if out
                    .iter()
                    .any(|(o, _)| (o.set, o.texture_binding) == (s.set, s.texture_binding))
                {
                    continue;
                }
                let kind = TextureKind::from_glsl(&s.ty).ok_or_else(|| {
                    one(self.declared(
                        &s.name,
                        Severity::Error,
                        format!(
                            "sampler `{}` is a {}: the runners bind sampler2D and samplerCube only",
                            s.name, s.ty
                        ),
                    ))
                })?;
                out.push((s.clone(), Texture::generated(kind, &s.name)));
            }
        }
        Ok(out)
    }
}

/// One error as the runners return it.
fn one(d: Diagnostic) -> Error {
    Error::Shader(Diagnostics(vec![d]))
}

/// The floats per vertex of an attribute type the feed gives.
fn components(ty: &str) -> Option<u32> {
    match ty {
        "float" => Some(1),
        "vec2" => Some(2),
        "vec3" => Some(3),
        "vec4" => Some(4),
        _ => None,
    }
}

/// Whether a scene value can be written to a uniform of GLSL type `ty`: a matrix to a
/// matrix, an int to an int, uint or bool scalar, floats where their count is the type's.
fn fits(value: &Value, ty: &str) -> bool {
    let (element, count) = match ty.split_once('[') {
        Some((e, n)) => (e, n.trim_end_matches(']').parse::<usize>().unwrap_or(0)),
        None => (ty, 1),
    };
    match value {
        Value::Matrix(_) => element.starts_with("mat") && count == 1,
        Value::Int(_) => matches!(element, "int" | "uint" | "bool"),
        Value::Floats(f) => {
            let per = match (
                uniforms::vector_shape(element),
                uniforms::matrix_shape(element),
            ) {
                (Some((_, n)), _) => n,
                (None, Some((c, r))) => (c * r) as usize,
                _ => return false,
            };
            f.len() == per * count
        }
    }
}

impl Feed for SceneFeed<'_> {
    fn attribute(&self, name: &str, ty: &str) -> Result<Vec<f32>, Error> {
        self.stream(name, ty)
    }

    fn uniform(&self, name: &str, ty: &str) -> Result<Option<Value>, Error> {
        self.value(name, ty)
    }

    fn texture(&self, name: &str, kind: TextureKind) -> Texture {
        Texture::generated(kind, name)
    }
}
