//! Reads an [`InterfaceMap`] back from a naga module, for inputs whose bindings and locations
//! are explicit already (GLSL 450, HLSL, WGSL, SPIR-V). Legacy GLSL gets its map from the
//! lowering instead, which knows the original names.
//!
//! The runners build vertex layouts and uniform buffers from this map alone, so it reports
//! what the module itself says: locations from `Binding::Location`, uniform offsets from the
//! struct members' offsets (the layout the front end computed, std140 for GLSL and HLSL
//! cbuffers after glslang, WGSL's uniform layout for WGSL), and texture/sampler pairs from the
//! `ImageSample` expressions that combine them.

use naga::{AddressSpace, Binding, Expression, Handle, Module, ScalarKind, ShaderStage, TypeInner};

use crate::interface::{
    Attribute, FragmentOutput, InterfaceMap, SamplerBinding, UniformBlock, UniformMember, Varying,
};

/// The interface of `module`'s entry points.
///
/// Varyings are the vertex stage's located outputs where the module has a vertex entry point,
/// else the fragment stage's located inputs, so that a fragment-only module still tells the
/// host where its inputs are.
pub fn interface(module: &Module) -> InterfaceMap {
    let mut map = InterfaceMap::default();
    let has_vertex = module
        .entry_points
        .iter()
        .any(|ep| ep.stage == ShaderStage::Vertex);
    for ep in &module.entry_points {
        let mut inputs = Vec::new();
        for arg in &ep.function.arguments {
            located(
                module,
                arg.name.as_deref(),
                arg.ty,
                arg.binding.as_ref(),
                &mut inputs,
            );
        }
        let mut outputs = Vec::new();
        if let Some(result) = &ep.function.result {
            located(
                module,
                None,
                result.ty,
                result.binding.as_ref(),
                &mut outputs,
            );
        }
        match ep.stage {
            ShaderStage::Vertex => {
                for (name, location, ty) in inputs {
                    push_unique(&mut map.attributes, location, || Attribute {
                        name,
                        location,
                        ty,
                        precision: None,
                    });
                }
                for (name, location, ty) in outputs {
                    push_unique(&mut map.varyings, location, || Varying {
                        name: or_location(name, location),
                        location,
                        ty,
                        precision: None,
                    });
                }
            }
            ShaderStage::Fragment => {
                if !has_vertex {
                    for (name, location, ty) in inputs {
                        push_unique(&mut map.varyings, location, || Varying {
                            name,
                            location,
                            ty,
                            precision: None,
                        });
                    }
                }
                for (name, location, ty) in outputs {
                    push_unique(&mut map.outputs, location, || FragmentOutput {
                        name: or_location(name, location),
                        location,
                        ty,
                    });
                }
            }
            _ => {}
        }
    }
    for (_, var) in module.global_variables.iter() {
        let (AddressSpace::Uniform, Some(binding)) = (var.space, var.binding.as_ref()) else {
            continue;
        };
        let ty = &module.types[var.ty];
        let name = var
            .name
            .clone()
            .or_else(|| ty.name.clone())
            .unwrap_or_else(|| format!("block{}", binding.binding));
        let mut members = Vec::new();
        match &ty.inner {
            TypeInner::Struct {
                members: fields, ..
            } => {
                for field in fields {
                    let field_name = field.name.clone().unwrap_or_default();
                    flatten(module, &field_name, field.ty, field.offset, &mut members);
                }
            }
            _ => flatten(module, &name, var.ty, 0, &mut members),
        }
        map.uniform_blocks.push(UniformBlock {
            name,
            set: binding.group,
            binding: binding.binding,
            size: ty.inner.size(module.to_ctx()).next_multiple_of(16),
            members,
        });
    }
    map.uniform_blocks.sort_by_key(|b| (b.set, b.binding));
    map.samplers = samplers(module);
    map
}

/// Adds `make()` unless an entry with this location is there already (a module with several
/// entry points of one stage may repeat an interface).
fn push_unique<T: HasLocation>(list: &mut Vec<T>, location: u32, make: impl FnOnce() -> T) {
    if !list.iter().any(|x| x.location() == location) {
        list.push(make());
    }
}

trait HasLocation {
    fn location(&self) -> u32;
}

impl HasLocation for Attribute {
    fn location(&self) -> u32 {
        self.location
    }
}

impl HasLocation for Varying {
    fn location(&self) -> u32 {
        self.location
    }
}

impl HasLocation for FragmentOutput {
    fn location(&self) -> u32 {
        self.location
    }
}

/// The located values of one argument or result: itself, or the members of a struct whose
/// members carry the bindings (WGSL's `struct VertexOutput`, naga's SPIR-V and GLSL readers).
fn located(
    module: &Module,
    name: Option<&str>,
    ty: Handle<naga::Type>,
    binding: Option<&Binding>,
    out: &mut Vec<(String, u32, String)>,
) {
    match binding {
        Some(Binding::Location { location, .. }) => {
            out.push((
                name.unwrap_or_default().to_owned(),
                *location,
                type_name(module, ty),
            ));
        }
        Some(Binding::BuiltIn(_)) => {}
        None => {
            if let TypeInner::Struct { members, .. } = &module.types[ty].inner {
                for m in members {
                    located(module, m.name.as_deref(), m.ty, m.binding.as_ref(), out);
                }
            }
        }
    }
}

/// One uniform member, or the leaves of a struct member (`light.position`): the host sets
/// values, and values live at the leaves.
fn flatten(
    module: &Module,
    name: &str,
    ty: Handle<naga::Type>,
    offset: u32,
    out: &mut Vec<UniformMember>,
) {
    let inner = &module.types[ty].inner;
    match inner {
        TypeInner::Struct { members, .. } => {
            for m in members {
                let child = format!("{name}.{}", m.name.as_deref().unwrap_or_default());
                flatten(module, &child, m.ty, offset + m.offset, out);
            }
        }
        TypeInner::Array { base, size, stride } => {
            let len = match size {
                naga::ArraySize::Constant(n) => Some(n.get()),
                _ => None,
            };
            out.push(UniformMember {
                name: name.to_owned(),
                offset,
                size: len.map_or(*stride, |n| n * stride),
                ty: type_name(module, *base),
                array_len: len,
                array_stride: Some(*stride),
                precision: None,
                default: None,
                note: None,
            });
        }
        _ => out.push(UniformMember {
            name: name.to_owned(),
            offset,
            size: inner.size(module.to_ctx()),
            ty: type_name(module, ty),
            array_len: None,
            array_stride: None,
            precision: None,
            default: None,
            note: None,
        }),
    }
}

/// The GLSL spelling of a naga type (`vec3`, `mat4`, `ivec2`), which is what
/// [`InterfaceMap`] uses for every input language.
/// naga's SPIR-V reader keeps no names for entry-point results (glslang's HLSL and GLSL
/// outputs come out unnamed): such an output is called after its location, `out0`, `out1`.
fn or_location(name: String, location: u32) -> String {
    if name.is_empty() {
        format!("out{location}")
    } else {
        name
    }
}

fn type_name(module: &Module, ty: Handle<naga::Type>) -> String {
    let prefix = |kind: ScalarKind| match kind {
        ScalarKind::Sint => "i",
        ScalarKind::Uint => "u",
        ScalarKind::Bool => "b",
        _ => "",
    };
    match &module.types[ty].inner {
        TypeInner::Scalar(s) => match s.kind {
            ScalarKind::Sint => "int".into(),
            ScalarKind::Uint => "uint".into(),
            ScalarKind::Bool => "bool".into(),
            _ if s.width == 8 => "double".into(),
            _ => "float".into(),
        },
        TypeInner::Vector { size, scalar } => format!("{}vec{}", prefix(scalar.kind), *size as u8),
        TypeInner::Matrix { columns, rows, .. } if *columns as u8 == *rows as u8 => {
            format!("mat{}", *columns as u8)
        }
        TypeInner::Matrix { columns, rows, .. } => format!("mat{}x{}", *columns as u8, *rows as u8),
        TypeInner::Struct { .. } => module.types[ty]
            .name
            .clone()
            .unwrap_or_else(|| "struct".into()),
        TypeInner::Image { .. } => "texture".into(),
        TypeInner::Sampler { .. } => "sampler".into(),
        other => format!("{other:?}"),
    }
}

/// Texture/sampler pairs as the code combines them in `ImageSample` expressions.
fn samplers(module: &Module) -> Vec<SamplerBinding> {
    let mut pairs: Vec<(Handle<naga::GlobalVariable>, Handle<naga::GlobalVariable>)> = Vec::new();
    for function in crate::walk::functions(module) {
        for (_, expr) in function.expressions.iter() {
            if let Expression::ImageSample { image, sampler, .. } = expr {
                if let (Expression::GlobalVariable(t), Expression::GlobalVariable(s)) = (
                    &function.expressions[*image],
                    &function.expressions[*sampler],
                ) {
                    if !pairs.contains(&(*t, *s)) {
                        pairs.push((*t, *s));
                    }
                }
            }
        }
    }
    pairs
        .into_iter()
        .filter_map(|(t, s)| {
            let (texture, sampler) = (&module.global_variables[t], &module.global_variables[s]);
            let (tb, sb) = (texture.binding.as_ref()?, sampler.binding.as_ref()?);
            let dim = match module.types[texture.ty].inner {
                TypeInner::Image {
                    dim: naga::ImageDimension::Cube,
                    ..
                } => "samplerCube",
                TypeInner::Image {
                    dim: naga::ImageDimension::D3,
                    ..
                } => "sampler3D",
                TypeInner::Image {
                    dim: naga::ImageDimension::D1,
                    ..
                } => "sampler1D",
                _ => "sampler2D",
            };
            let texture_name = texture.name.clone().unwrap_or_default();
            Some(SamplerBinding {
                name: texture_name.clone(),
                ty: dim.into(),
                set: tb.group,
                texture_binding: tb.binding,
                sampler_binding: sb.binding,
                texture_name,
                sampler_name: sampler.name.clone().unwrap_or_default(),
            })
        })
        .collect()
}
