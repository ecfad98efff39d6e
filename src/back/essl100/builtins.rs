//! ES 1.00's built-in functions for naga's math and texture operations: most are the same
//! name, a few are written out (`trunc`, `fma`, `saturate`, `transpose`: ES 1.00 has none),
//! and the texture forms are `texture2D`/`textureCube` with `Lod` in the vertex stage and a
//! bias in the fragment stage, as ES 1.00 has them.

use naga::{Expression, Handle, MathFunction as Mf, ScalarKind, TypeInner};

use super::expressions::Body;
use super::refusals::{Refusal, Why};

impl Body<'_, '_> {
    pub(super) fn math(
        &self,
        h: Handle<Expression>,
        fun: Mf,
        arg: Handle<Expression>,
        arg1: Option<Handle<Expression>>,
        arg2: Option<Handle<Expression>>,
    ) -> Result<String, Refusal> {
        let a = self.expr(arg)?;
        let args: Result<Vec<String>, Refusal> = [Some(arg), arg1, arg2]
            .into_iter()
            .flatten()
            .map(|x| self.expr(x))
            .collect();
        let all = args?.join(", ");
        let float = self.inner(arg).scalar_kind() == Some(ScalarKind::Float);
        let name = match fun {
            Mf::Abs | Mf::Min | Mf::Max | Mf::Clamp | Mf::Sign if !float => {
                return Err(self.refuse(
                    h,
                    Why::new(
                        "ES 1.00 has `abs`, `sign`, `min`, `max` and `clamp` for floats only",
                        "convert to float, or compare (`a < b ? a : b`)",
                    ),
                ))
            }
            Mf::Saturate => return Ok(format!("clamp({a}, 0.0, 1.0)")),
            Mf::Fma => {
                let (b, c) = (
                    self.expr(arg1.unwrap_or(arg))?,
                    self.expr(arg2.unwrap_or(arg))?,
                );
                return Ok(format!("({a} * {b} + {c})"));
            }
            Mf::Trunc => return Ok(format!("(sign({a}) * floor(abs({a})))")),
            Mf::Transpose => {
                // ES 1.00 has no transpose(): the constructor, column by column of the result.
                let n = match *self.inner(arg) {
                    TypeInner::Matrix { columns, .. } => columns as usize,
                    _ => 0,
                };
                let parts: Vec<String> = (0..n)
                    .flat_map(|j| (0..n).map(move |i| (i, j)))
                    .map(|(i, j)| format!("{a}[{i}][{j}]"))
                    .collect();
                return Ok(format!("mat{n}({})", parts.join(", ")));
            }
            Mf::Atan2 => "atan",
            Mf::InverseSqrt => "inversesqrt",
            Mf::FaceForward => "faceforward",
            Mf::Mix if self.inner(arg2.unwrap_or(arg)).scalar_kind() == Some(ScalarKind::Bool) => {
                return Err(self.refuse(
                    h,
                    Why::new("ES 1.00's mix() takes no bool selector", "use `?:`"),
                ))
            }
            Mf::Abs => "abs",
            Mf::Min => "min",
            Mf::Max => "max",
            Mf::Clamp => "clamp",
            Mf::Sign => "sign",
            Mf::Cos => "cos",
            Mf::Sin => "sin",
            Mf::Tan => "tan",
            Mf::Acos => "acos",
            Mf::Asin => "asin",
            Mf::Atan => "atan",
            Mf::Radians => "radians",
            Mf::Degrees => "degrees",
            Mf::Exp => "exp",
            Mf::Exp2 => "exp2",
            Mf::Log => "log",
            Mf::Log2 => "log2",
            Mf::Pow => "pow",
            Mf::Sqrt => "sqrt",
            Mf::Floor => "floor",
            Mf::Ceil => "ceil",
            Mf::Fract => "fract",
            Mf::Step => "step",
            Mf::SmoothStep => "smoothstep",
            Mf::Mix => "mix",
            Mf::Length => "length",
            Mf::Distance => "distance",
            Mf::Normalize => "normalize",
            Mf::Dot => "dot",
            Mf::Cross => "cross",
            Mf::Reflect => "reflect",
            Mf::Refract => "refract",
            other => {
                return Err(self.refuse(
                    h,
                    Why::new(
                        format!("ES 1.00 has no built-in for {other:?}"),
                        "write it out in arithmetic, or write GLSL ES 3.00",
                    ),
                ))
            }
        };
        Ok(format!("{name}({all})"))
    }

    /// `texture2D`/`textureCube` and their `Lod` forms where the stage has them.
    pub(super) fn sample(&self, h: Handle<Expression>) -> Result<String, Refusal> {
        let Expression::ImageSample {
            image,
            coordinate,
            level,
            depth_ref,
            offset,
            gather,
            array_index,
            clamp_to_edge,
            ..
        } = self.f.expressions[h]
        else {
            unreachable!("sample() is called for ImageSample")
        };
        let missing = |form: &str| {
            self.refuse(h, Why::new(
                format!("ES 1.00 has no {form}"),
                "ES 1.00 samples with texture2D/textureCube (bias in the fragment stage, Lod in the vertex stage); write GLSL ES 3.00 for the rest",
            ))
        };
        if depth_ref.is_some() {
            return Err(missing("depth-comparison sampling (shadow samplers)"));
        }
        if offset.is_some() {
            return Err(missing("texel offsets"));
        }
        if gather.is_some() {
            return Err(missing("texture gathers"));
        }
        if array_index.is_some() || clamp_to_edge {
            return Err(missing("array or external textures"));
        }
        let cube = matches!(
            self.inner(image),
            TypeInner::Image {
                dim: naga::ImageDimension::Cube,
                ..
            }
        );
        let base = if cube { "textureCube" } else { "texture2D" };
        let (s, c) = (self.expr(image)?, self.expr(coordinate)?);
        let vertex = self.stage == naga::ShaderStage::Vertex;
        Ok(match level {
            naga::SampleLevel::Auto => format!("{base}({s}, {c})"),
            naga::SampleLevel::Bias(b) if !vertex => format!("{base}({s}, {c}, {})", self.expr(b)?),
            naga::SampleLevel::Exact(l) if vertex => {
                format!("{base}Lod({s}, {c}, {})", self.expr(l)?)
            }
            naga::SampleLevel::Zero if vertex => format!("{base}Lod({s}, {c}, 0.0)"),
            naga::SampleLevel::Bias(_) => return Err(missing("bias in a vertex shader")),
            naga::SampleLevel::Gradient { .. } => {
                return Err(missing("sampling with explicit gradients"))
            }
            _ => {
                return Err(missing(
                    "sampling at an explicit level in a fragment shader (EXT_shader_texture_lod)",
                ))
            }
        })
    }
}
