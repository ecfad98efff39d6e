//! Names within the target language's identifier limit. GLSL ES 3.00 allows identifiers of at
//! most 1,024 characters, and glslang (the reference GLSL front end, and the HLSL reader that
//! proves halfway's HLSL output) enforces 1,024 for GLSL and HLSL alike ("name too long").
//! naga copies a name as it is and adds suffixes of its own (`_1`, `_vs`, `_block_0Vertex`),
//! so a name of the source's legal length can come out too long. A name longer than
//! [`LONGEST`] keeps its first characters and gets a hash of the whole, so two long names that
//! share a prefix stay apart, and naga's suffixes still fit under the limit.

use std::borrow::Cow;

use naga::Module;

/// The longest name passed on as it is: 1,024 less room for naga's longest suffixes.
pub const LONGEST: usize = 960;

/// `module` with every name over [`LONGEST`] shortened (`Cow::Borrowed` when none is).
pub fn within_limit(module: &Module) -> Cow<'_, Module> {
    let mut long = false;
    each_name(&mut module.clone(), &mut |name| {
        long |= name.len() > LONGEST
    });
    if !long {
        return Cow::Borrowed(module);
    }
    let mut shortened = module.clone();
    each_name(&mut shortened, &mut |name| {
        if name.len() > LONGEST {
            *name = shorten(name);
        }
    });
    Cow::Owned(shortened)
}

/// `name`'s first characters (up to a character boundary) and its FNV-1a hash.
fn shorten(name: &str) -> String {
    let hash = name.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    let mut cut = LONGEST - 17;
    while !name.is_char_boundary(cut) {
        cut -= 1;
    }
    format!("{}_{hash:016x}", &name[..cut])
}

/// Calls `f` on every name the module gives a writer.
fn each_name(module: &mut Module, f: &mut dyn FnMut(&mut String)) {
    let function = |fun: &mut naga::Function, f: &mut dyn FnMut(&mut String)| {
        fun.name.iter_mut().for_each(&mut *f);
        for arg in &mut fun.arguments {
            arg.name.iter_mut().for_each(&mut *f);
        }
        for (_, local) in fun.local_variables.iter_mut() {
            local.name.iter_mut().for_each(&mut *f);
        }
        fun.named_expressions.values_mut().for_each(&mut *f);
    };
    // Types are interned (a `UniqueArena`), so their names change through a rebuilt arena.
    let mut types = naga::UniqueArena::new();
    for (handle, ty) in module.types.iter() {
        let mut ty = ty.clone();
        ty.name.iter_mut().for_each(&mut *f);
        if let naga::TypeInner::Struct { members, .. } = &mut ty.inner {
            for member in members {
                member.name.iter_mut().for_each(&mut *f);
            }
        }
        types.insert(ty, module.types.get_span(handle));
    }
    module.types = types;
    for (_, c) in module.constants.iter_mut() {
        c.name.iter_mut().for_each(&mut *f);
    }
    for (_, o) in module.overrides.iter_mut() {
        o.name.iter_mut().for_each(&mut *f);
    }
    for (_, g) in module.global_variables.iter_mut() {
        g.name.iter_mut().for_each(&mut *f);
    }
    for (_, fun) in module.functions.iter_mut() {
        function(fun, f);
    }
    // An entry point keeps its name: it is how the host finds the shader (and GLSL calls
    // every entry point `main`).
    for ep in &mut module.entry_points {
        function(&mut ep.function, f);
    }
}
