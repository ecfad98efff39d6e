//! HLSL out.
//!
//! Registers follow a documented rule instead of naga's placeholders (`fake_missing_bindings`
//! is off): a resource at `(set, binding)` takes register `binding` of its class (`b`, `t`,
//! `s`, `u`) in `space{set}`; in a module compiled from HLSL, whose classes sit at fixed
//! binding offsets (`interface::hlsl_bindings`), the offset comes off again, so
//! `register(t3)` in is `register(t3)` out. naga's HLSL reaches samplers through a sampler heap
//! (`s0, space0`; comparison samplers `s0, space1`) indexed by one `StructuredBuffer<uint>` per
//! set, which takes the `t` register after the set's highest binding, in the set's space
//! (naga's own placeholder is `space255`, which no D3D root signature or glslang maps).
//!
//! naga writes a local array declared without an initialiser as `float a[4] = (float[4])0;`.
//! FXC and DXC take that cast; glslang's HLSL front end, the independent reader that proves
//! halfway's HLSL output, does not. Such locals get an explicit zero initialiser in the module
//! before writing (`float a[4] = Constructarray4_float_(0.0, ...)`), which every reader takes
//! and which means the same (HLSL zero-initialises the cast form too).

use naga::back::hlsl;

use crate::back::ShaderModel;
use crate::diagnostic::Diagnostic;
use crate::valid::full_message;

/// Where a push-constant (immediates) block goes: D3D has no push constants, they become a
/// constant buffer. halfway's convention: `register(b0, spaceN)` with N one past the highest
/// descriptor set the module uses, a space of its own, clear of the sets' registers (and not
/// naga's placeholder `space255`).
pub fn immediates_target(module: &naga::Module) -> hlsl::BindTarget {
    let last_set = module
        .global_variables
        .iter()
        .filter_map(|(_, var)| var.binding.map(|b| b.group))
        .max();
    target(last_set.map_or(0, |set| set.saturating_add(1)), 0)
}

/// naga's name for a shader model; `None` for one it does not write.
fn naga_model(model: ShaderModel) -> Option<hlsl::ShaderModel> {
    use hlsl::ShaderModel as Sm;
    Some(match (model.0, model.1) {
        (5, 0) => Sm::V5_0,
        (5, 1) => Sm::V5_1,
        (6, 0) => Sm::V6_0,
        (6, 1) => Sm::V6_1,
        (6, 2) => Sm::V6_2,
        (6, 3) => Sm::V6_3,
        (6, 4) => Sm::V6_4,
        (6, 5) => Sm::V6_5,
        (6, 6) => Sm::V6_6,
        (6, 7) => Sm::V6_7,
        (6, 8) => Sm::V6_8,
        (6, 9) => Sm::V6_9,
        _ => return None,
    })
}

/// Writes HLSL for `entry` (`None`: every entry point).
pub fn write(
    file: &str,
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    model: ShaderModel,
    entry: Option<&naga::EntryPoint>,
    from_hlsl: bool,
) -> Result<String, Diagnostic> {
    let options = hlsl::Options {
        shader_model: naga_model(model).ok_or_else(|| {
            Diagnostic::error(
                file,
                format!("naga writes no HLSL shader model {}.{}", model.0, model.1),
            )
        })?,
        binding_map: binding_map(module, from_hlsl),
        sampler_buffer_binding_map: sampler_index_buffers(module),
        fake_missing_bindings: false,
        immediates_target: Some(immediates_target(module)),
        ..hlsl::Options::default()
    };
    let pipeline = hlsl::PipelineOptions {
        entry_point: entry.map(|ep| (ep.stage, ep.name.clone())),
    };
    let locals = with_array_locals_initialised(module);
    let initialised = with_zero_globals_uninitialised(locals.as_ref().unwrap_or(module))
        .or(locals)
        .map(|m| {
            let info = crate::valid::validate(file, &m, &|_| None)?;
            Ok::<_, Diagnostic>((m, info))
        })
        .transpose()?;
    let (module, info) = match &initialised {
        Some((m, i)) => (m, i),
        None => (module, info),
    };
    let mut text = String::new();
    hlsl::Writer::new(&mut text, &options, &pipeline)
        .write(module, info, None)
        .map_err(|e| Diagnostic::error(file, format!("HLSL back end: {}", full_message(&e))))?;
    Ok(text)
}

fn target(space: u32, register: u32) -> hlsl::BindTarget {
    hlsl::BindTarget {
        // D3D spaces are u32, naga's u8: a set beyond 255 keeps naga's default (an error).
        space: u8::try_from(space).unwrap_or(u8::MAX),
        register,
        binding_array_size: None,
        dynamic_storage_buffer_offsets_index: None,
        restrict_indexing: false,
    }
}

/// Register `binding` in `space{set}` (less its class's offset for a module from HLSL), for
/// every resource.
fn binding_map(module: &naga::Module, from_hlsl: bool) -> hlsl::BindingMap {
    module
        .global_variables
        .iter()
        .filter_map(|(_, var)| {
            let binding = var.binding?;
            let base = match from_hlsl {
                true => crate::interface::hlsl_bindings::class_base(module, var),
                false => 0,
            };
            let mut bind = target(binding.group, binding.binding - base);
            if let naga::TypeInner::BindingArray { size, .. } = module.types[var.ty].inner {
                bind.binding_array_size = match size {
                    naga::ArraySize::Constant(n) => Some(n.get()),
                    _ => None,
                };
            }
            Some((binding, bind))
        })
        .collect()
}

/// Each set's sampler index buffer: the `t` register after the set's highest binding.
fn sampler_index_buffers(module: &naga::Module) -> hlsl::SamplerIndexBufferBindingMap {
    let mut highest = std::collections::BTreeMap::<u32, u32>::new();
    for (_, var) in module.global_variables.iter() {
        if let Some(binding) = var.binding {
            let entry = highest.entry(binding.group).or_insert(binding.binding);
            *entry = (*entry).max(binding.binding);
        }
    }
    highest
        .into_iter()
        .map(|(group, top)| {
            (
                hlsl::SamplerIndexBufferKey { group },
                target(group, top + 1),
            )
        })
        .collect()
}

/// `module` with every private global of a non-array type whose initialiser is its zero
/// value (naga's SPIR-V reader makes `OpConstantNull` one) left without one, or `None` when it
/// has none. naga writes a `ZeroValuefloat4()` call for the initialiser, which glslang
/// reports as recursive (see [`with_array_locals_initialised`]); without one it writes the
/// `(float4)0` cast, which every reader takes, and HLSL zero-initialises a static global
/// either way.
fn with_zero_globals_uninitialised(module: &naga::Module) -> Option<naga::Module> {
    // A zero value, or a constant that is one (`OpConstantNull`).
    let is_zero = |init: naga::Handle<naga::Expression>| match module.global_expressions[init] {
        naga::Expression::ZeroValue(_) => true,
        naga::Expression::Constant(c) => matches!(
            module.global_expressions[module.constants[c].init],
            naga::Expression::ZeroValue(_)
        ),
        _ => false,
    };
    let zero = |var: &naga::GlobalVariable| {
        var.space == naga::AddressSpace::Private
            && !matches!(module.types[var.ty].inner, naga::TypeInner::Array { .. })
            && var.init.is_some_and(is_zero)
    };
    if !module.global_variables.iter().any(|(_, var)| zero(var)) {
        return None;
    }
    let mut out = module.clone();
    for (_, var) in out.global_variables.iter_mut() {
        if zero(var) {
            var.init = None;
        }
    }
    Some(out)
}

/// `module` with every local array of non-array elements that has no initialiser given one
/// (element-wise zeros), or `None` when it has none. See the module docs. Private globals
/// keep naga's cast: glslang runs a global's initialiser call inside the entry point and then
/// reports the constructor as recursive, so there the cast is the lesser gap.
fn with_array_locals_initialised(module: &naga::Module) -> Option<naga::Module> {
    use naga::{Expression, Span, TypeInner};
    let zero_array = |ty: naga::Handle<naga::Type>| match module.types[ty].inner {
        TypeInner::Array {
            base,
            size: naga::ArraySize::Constant(n),
            ..
        } if !matches!(module.types[base].inner, TypeInner::Array { .. }) => Some((base, n.get())),
        _ => None,
    };
    let needs = |f: &naga::Function| {
        f.local_variables
            .iter()
            .any(|(_, local)| local.init.is_none() && zero_array(local.ty).is_some())
    };
    let any = module.functions.iter().any(|(_, f)| needs(f))
        || module.entry_points.iter().any(|ep| needs(&ep.function));
    if !any {
        return None;
    }
    let mut initialised = module.clone();
    let initialise = |f: &mut naga::Function| {
        for (_, local) in f.local_variables.iter_mut() {
            let Some((base, n)) = local.init.is_none().then(|| zero_array(local.ty)).flatten()
            else {
                continue;
            };
            // A literal where the element is a scalar: `0.0`, not a `ZeroValuefloat()` helper.
            let zero = match module.types[base].inner {
                TypeInner::Scalar(scalar) => naga::Literal::zero(scalar).map(Expression::Literal),
                _ => None,
            };
            let element = f
                .expressions
                .append(zero.unwrap_or(Expression::ZeroValue(base)), Span::UNDEFINED);
            let components = vec![element; n as usize];
            local.init = Some(f.expressions.append(
                Expression::Compose {
                    ty: local.ty,
                    components,
                },
                Span::UNDEFINED,
            ));
        }
    };
    for (_, f) in initialised.functions.iter_mut() {
        initialise(f);
    }
    for ep in initialised.entry_points.iter_mut() {
        initialise(&mut ep.function);
    }
    Some(initialised)
}
