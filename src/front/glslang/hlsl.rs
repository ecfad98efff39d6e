//! Readable names for modules that glslang made from HLSL.
//!
//! glslang's HLSL front end names what it generates after HLSL's overload mangling:
//! functions `@VSMain(struct-VSInput-vf3-vf31;`, the entry point's flattened inputs and
//! outputs `input.position`, `@entryPointOutput.position`. naga's back ends escape such names
//! character by character (`u0040_VSMain_u0028_...`), which nobody can read in WGSL or MSL.
//! [`readable_names`] rewrites them in the naga module after naga has read the SPIR-V:
//! everything from the first `(` on is dropped (the parameter signature), a leading `@` is
//! dropped, and `.` becomes `_`; `@entryPointOutput` becomes `output`.
//!
//! Two more renames keep the output free of `_1`/`unnamed` noise:
//! - glslang compiles entry point `PSMain` to a wrapper function named `PSMain` (it copies
//!   the flattened inputs into the HLSL struct and calls the user's function,
//!   `@PSMain(...`), and naga wraps that again in its entry point `PSMain`. The wrapper
//!   becomes `PSMain_io`, the user's function `PSMain_body`.
//! - A cbuffer is a nameless uniform block variable (`OpName %_ ""`): it takes its block's
//!   name with a lower-case first letter (`cbuffer Material` → `material`).

/// Makes glslang's HLSL-mangled names in `module` readable (see the module docs). Names that
/// are already plain identifiers are left alone; naga's namer resolves any collisions.
pub fn readable_names(module: &mut naga::Module) {
    let entries: Vec<String> = module.entry_points.iter().map(|e| e.name.clone()).collect();
    for (_, function) in module.functions.iter_mut() {
        let entry = function.name.as_deref().and_then(|name| {
            let mangled = name.starts_with('@') && name.contains('(');
            let base = name
                .trim_start_matches('@')
                .split('(')
                .next()
                .unwrap_or(name);
            entries
                .iter()
                .find(|e| e.as_str() == base)
                .map(|e| (e.clone(), mangled))
        });
        match entry {
            Some((entry, true)) => function.name = Some(format!("{entry}_body")),
            Some((entry, false)) => function.name = Some(format!("{entry}_io")),
            None => rename(&mut function.name),
        }
        rename_locals(function);
    }
    for entry in module.entry_points.iter_mut() {
        rename_locals(&mut entry.function);
    }
    for (_, var) in module.global_variables.iter_mut() {
        if var.name.as_deref().is_none_or(str::is_empty) {
            if let Some(block) = module.types[var.ty].name.as_deref() {
                var.name = Some(lower_first(block));
            }
        }
        rename(&mut var.name);
    }
    let handles: Vec<_> = module.types.iter().map(|(h, _)| h).collect();
    for handle in handles {
        let ty = &module.types[handle];
        let mut name = ty.name.clone();
        let mut inner = ty.inner.clone();
        rename(&mut name);
        if let naga::TypeInner::Struct { members, .. } = &mut inner {
            for member in members {
                rename(&mut member.name);
            }
        }
        let renamed = naga::Type { name, inner };
        // `replace` asserts that the new type is not in the arena yet; a rename that would
        // make two types equal is skipped (their names stay mangled, the module stays valid).
        if renamed != *ty && module.types.get(&renamed).is_none() {
            module.types.replace(handle, renamed);
        }
    }
}

fn rename_locals(function: &mut naga::Function) {
    for argument in &mut function.arguments {
        rename(&mut argument.name);
    }
    for (_, local) in function.local_variables.iter_mut() {
        rename(&mut local.name);
    }
}

fn rename(name: &mut Option<String>) {
    if let Some(old) = name.as_deref() {
        if let Some(new) = readable(old) {
            *name = Some(new);
        }
    }
}

/// The readable form of a glslang HLSL name, or `None` when `name` needs no change.
pub fn readable(name: &str) -> Option<String> {
    if name.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'_') {
        return None;
    }
    let base = name.split('(').next().unwrap_or(name);
    let base = base.strip_prefix('@').unwrap_or(base);
    let base = match base.strip_prefix("entryPointOutput") {
        Some(rest) => format!("output{rest}"),
        None => base.to_owned(),
    };
    let mut out: String = base
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) {
        out.insert(0, '_');
    }
    Some(out)
}

fn lower_first(name: &str) -> String {
    let mut chars = name.chars();
    chars.next().map_or_else(String::new, |first| {
        first.to_lowercase().chain(chars).collect()
    })
}

/// For modules glslang made from GLSL: glslang names an instance-less uniform block's
/// variable `""`, where naga's own GLSL front end leaves it nameless. Both paths then report
/// the block by its type name (`Material`), and the back ends name the variable themselves.
pub fn unname_empty_globals(module: &mut naga::Module) {
    for (_, var) in module.global_variables.iter_mut() {
        if var.name.as_deref() == Some("") {
            var.name = None;
        }
    }
}
