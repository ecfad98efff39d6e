//! Identifiers and type names. ES 1.00 reserves its keywords, a list of future words
//! (`input`, `half`, `sampler3D`...), every `gl_` name and every name with `__`; WebGL also
//! reserves `webgl_` and `_webgl_`. naga's [`naga::proc::Namer`] keeps the module's names
//! clear of them; the interface's names are claimed on top ([`Names::claim`]), since a host
//! sets a uniform or an attribute by the name it already knows.

use std::collections::{HashMap, HashSet};
use std::sync::LazyLock;

use naga::proc::{CaseInsensitiveKeywordSet, KeywordSet, NameKey, Namer};
use naga::{Handle, Module, ScalarKind, TypeInner, VectorSize};

use super::refusals::Why;
use super::Context;

/// ES 1.00's keywords (3.6), its reserved words, the built-in functions (chapter 8) and
/// `main`.
const WORDS: &[&str] = &[
    "attribute",
    "const",
    "uniform",
    "varying",
    "break",
    "continue",
    "do",
    "for",
    "while",
    "if",
    "else",
    "in",
    "out",
    "inout",
    "float",
    "int",
    "void",
    "bool",
    "true",
    "false",
    "lowp",
    "mediump",
    "highp",
    "precision",
    "invariant",
    "discard",
    "return",
    "mat2",
    "mat3",
    "mat4",
    "vec2",
    "vec3",
    "vec4",
    "ivec2",
    "ivec3",
    "ivec4",
    "bvec2",
    "bvec3",
    "bvec4",
    "sampler2D",
    "samplerCube",
    "struct",
    "asm",
    "class",
    "union",
    "enum",
    "typedef",
    "template",
    "this",
    "packed",
    "goto",
    "switch",
    "default",
    "inline",
    "noinline",
    "volatile",
    "public",
    "static",
    "extern",
    "external",
    "interface",
    "flat",
    "long",
    "short",
    "double",
    "half",
    "fixed",
    "unsigned",
    "superp",
    "input",
    "output",
    "hvec2",
    "hvec3",
    "hvec4",
    "dvec2",
    "dvec3",
    "dvec4",
    "fvec2",
    "fvec3",
    "fvec4",
    "sampler1D",
    "sampler3D",
    "sampler1DShadow",
    "sampler2DShadow",
    "sampler2DRect",
    "sampler3DRect",
    "sampler2DRectShadow",
    "sizeof",
    "cast",
    "namespace",
    "using",
    "case",
    "uint",
    "uvec2",
    "uvec3",
    "uvec4",
    "lowp",
    "smooth",
    "centroid",
    "layout",
    "sample",
    "patch",
    "radians",
    "degrees",
    "sin",
    "cos",
    "tan",
    "asin",
    "acos",
    "atan",
    "pow",
    "exp",
    "log",
    "exp2",
    "log2",
    "sqrt",
    "inversesqrt",
    "abs",
    "sign",
    "floor",
    "ceil",
    "fract",
    "mod",
    "min",
    "max",
    "clamp",
    "mix",
    "step",
    "smoothstep",
    "length",
    "distance",
    "dot",
    "cross",
    "normalize",
    "faceforward",
    "reflect",
    "refract",
    "matrixCompMult",
    "lessThan",
    "lessThanEqual",
    "greaterThan",
    "greaterThanEqual",
    "equal",
    "notEqual",
    "any",
    "all",
    "not",
    "texture2D",
    "texture2DProj",
    "texture2DLod",
    "texture2DProjLod",
    "textureCube",
    "textureCubeLod",
    "dFdx",
    "dFdy",
    "fwidth",
    "main",
];

static KEYWORDS: LazyLock<KeywordSet> = LazyLock::new(|| KeywordSet::from_iter(WORDS));

/// Prefixes no name of the module may take: GL's, WebGL's, the fallback varying names'.
const PREFIXES: &[&str] = &["gl_", "webgl_", "_webgl_", "halfway_location"];

/// Every name the writer gives.
pub(super) struct Names {
    namer: Namer,
    map: HashMap<NameKey, String>,
    claimed: HashSet<String>,
}

impl Names {
    pub fn new(module: &Module) -> Names {
        let mut namer = Namer::default();
        let mut map = naga::FastHashMap::default();
        namer.reset(
            module,
            &KEYWORDS,
            KeywordSet::empty(),
            CaseInsensitiveKeywordSet::empty(),
            PREFIXES,
            &mut map,
        );
        Names {
            namer,
            map: map.into_iter().collect(),
            claimed: HashSet::new(),
        }
    }

    /// `wanted` for the interface, where it is a free identifier: a module entity of that
    /// name is renamed, and a second claim of one name gets a suffix.
    pub fn claim(&mut self, wanted: &str) -> String {
        let valid = !wanted.is_empty()
            && !wanted.contains("__")
            && !wanted.starts_with(|c: char| c.is_ascii_digit())
            && wanted
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_')
            && !KEYWORDS.contains(wanted)
            && !PREFIXES.iter().any(|p| wanted.starts_with(p));
        if !valid || self.claimed.contains(wanted) {
            let name = self.namer.call(wanted);
            self.claimed.insert(name.clone());
            return name;
        }
        let mut moved_any = false;
        for (key, value) in self.map.iter_mut() {
            if value.as_str() == wanted && !matches!(key, NameKey::StructMember(..)) {
                *value = self.namer.call(wanted);
                moved_any = true;
            }
        }
        if !moved_any && !self.map.values().any(|v| v == wanted) {
            // Not yet known to the namer: make it so, so that no later name takes it.
            let _ = self.namer.call(wanted);
        }
        self.claimed.insert(wanted.to_owned());
        wanted.to_owned()
    }

    /// A name of the writer's own, under a prefix no module name may take (`PREFIXES`).
    pub fn claim_reserved(&mut self, name: String) -> String {
        self.claimed.insert(name.clone());
        name
    }

    fn get(&self, key: &NameKey) -> String {
        self.map
            .get(key)
            .cloned()
            .unwrap_or_else(|| "unnamed".into())
    }

    pub fn ty(&self, ty: Handle<naga::Type>) -> String {
        self.get(&NameKey::Type(ty))
    }

    pub fn member(&self, ty: Handle<naga::Type>, index: usize) -> String {
        self.get(&NameKey::StructMember(ty, index as u32))
    }

    pub fn global(&self, global: Handle<naga::GlobalVariable>) -> String {
        self.get(&NameKey::GlobalVariable(global))
    }

    pub fn function(&self, function: Handle<naga::Function>) -> String {
        self.get(&NameKey::Function(function))
    }

    pub fn argument(&self, owner: Owner, index: u32) -> String {
        self.get(&match owner {
            Owner::Function(f) => NameKey::FunctionArgument(f, index),
            Owner::Entry(e) => NameKey::EntryPointArgument(e as _, index),
        })
    }

    pub fn local(&self, owner: Owner, local: Handle<naga::LocalVariable>) -> String {
        self.get(&match owner {
            Owner::Function(f) => NameKey::FunctionLocal(f, local),
            Owner::Entry(e) => NameKey::EntryPointLocal(e as _, local),
        })
    }
}

/// Whose argument or local a name is.
#[derive(Clone, Copy, Debug)]
pub(super) enum Owner {
    Function(Handle<naga::Function>),
    Entry(usize),
}

fn size(size: VectorSize) -> u8 {
    size as u8
}

/// A scalar's ES 1.00 name and its vector prefix, or why ES 1.00 has none.
fn scalar(scalar: naga::Scalar) -> Result<(&'static str, &'static str), Why> {
    match (scalar.kind, scalar.width) {
        (ScalarKind::Float, 4 | 2) => Ok(("float", "")),
        (ScalarKind::Sint, 4) => Ok(("int", "i")),
        (ScalarKind::Bool, _) => Ok(("bool", "b")),
        (ScalarKind::Uint, _) => Err(Why::new(
            "ES 1.00 has no unsigned integers (`uint`)",
            "use `int` (ES 1.00 guarantees 16 bits of it), or write GLSL ES 3.00",
        )),
        (ScalarKind::Float, 8) => Err(Why::new(
            "ES 1.00 has no 64-bit floating point (`double`)",
            "use 32-bit floats",
        )),
        _ => Err(Why::new(
            format!(
                "ES 1.00 has no {}-bit {:?} type",
                scalar.width * 8,
                scalar.kind
            ),
            "use 32-bit `float` or `int`",
        )),
    }
}

/// The `mediump ` the `f16` pass's types are declared with ("" for everything else).
pub(super) fn precision(inner: &TypeInner) -> &'static str {
    match inner.scalar() {
        Some(s) if s.kind == ScalarKind::Float && s.width == 2 => "mediump ",
        _ => "",
    }
}

/// The name of a value type, for constructors and declarations (arrays: the element's).
pub(super) fn inner_name(module: &Module, names: &Names, inner: &TypeInner) -> Result<String, Why> {
    Ok(match *inner {
        TypeInner::Scalar(s) => scalar(s)?.0.to_owned(),
        TypeInner::Vector { size: n, scalar: s } => format!("{}vec{}", scalar(s)?.1, size(n)),
        TypeInner::Matrix {
            columns,
            rows,
            scalar: s,
        } => {
            scalar(s)?;
            if columns != rows {
                return Err(Why::new(
                    format!(
                        "ES 1.00 has square matrices only, not mat{}x{}",
                        size(columns),
                        size(rows)
                    ),
                    "use a square matrix, or write GLSL ES 3.00",
                ));
            }
            format!("mat{}", size(columns))
        }
        TypeInner::Array { base, .. } => inner_name(module, names, &module.types[base].inner)?,
        TypeInner::Struct { .. } => {
            let handle = module
                .types
                .iter()
                .find(|(_, t)| t.inner == *inner)
                .map(|(h, _)| h);
            match handle {
                Some(h) => names.ty(h),
                None => return Err(Why::new("a struct type the module does not declare", "")),
            }
        }
        TypeInner::Image { .. } | TypeInner::Sampler { .. } => {
            return Err(Why::new(
                "a texture or sampler as a value",
                "ES 1.00 passes samplers only as uniforms and function arguments of sampler type",
            ))
        }
        _ => {
            return Err(Why::new(
                "ES 1.00 has no such type (pointers, atomics, runtime-sized arrays...)",
                "write GLSL ES 3.10 or SPIR-V",
            ))
        }
    })
}

/// `name`'s declaration of a value of type `inner`: `mediump vec3 n`, `float a[4]`.
pub(super) fn declaration(
    module: &Module,
    names: &Names,
    inner: &TypeInner,
    name: &str,
) -> Result<String, Why> {
    let mut dims = String::new();
    let mut element = inner;
    while let TypeInner::Array { base, size, .. } = *element {
        match size {
            naga::ArraySize::Constant(n) => dims.push_str(&format!("[{n}]")),
            _ => {
                return Err(Why::new(
                    "ES 1.00 has arrays of constant size only",
                    "give the array a constant size",
                ))
            }
        }
        element = &module.types[base].inner;
        if matches!(element, TypeInner::Array { .. }) {
            return Err(Why::new(
                "ES 1.00 has no arrays of arrays",
                "flatten the array, or write GLSL ES 3.10",
            ));
        }
    }
    Ok(format!(
        "{}{} {name}{dims}",
        precision(element),
        inner_name(module, names, element)?
    ))
}

/// A zero of `ty` as a constant expression; `None` for arrays (ES 1.00 has no array
/// constructors).
pub(super) fn zero_value(ctx: &Context<'_>, ty: Handle<naga::Type>) -> Option<String> {
    zero_inner(ctx, &ctx.module.types[ty].inner)
}

pub(super) fn zero_inner(ctx: &Context<'_>, inner: &TypeInner) -> Option<String> {
    let module = ctx.module;
    let name = inner_name(module, &ctx.names, inner).ok()?;
    Some(match *inner {
        TypeInner::Scalar(s)
        | TypeInner::Vector { scalar: s, .. }
        | TypeInner::Matrix { scalar: s, .. } => {
            let zero = match s.kind {
                ScalarKind::Bool => "false",
                ScalarKind::Sint => "0",
                _ => "0.0",
            };
            format!("{name}({zero})")
        }
        TypeInner::Struct { ref members, .. } => {
            let parts: Option<Vec<String>> = members
                .iter()
                .map(|m| zero_inner(ctx, &module.types[m.ty].inner))
                .collect();
            format!("{name}({})", parts?.join(", "))
        }
        _ => return None,
    })
}
