//! Reads an [`InterfaceMap`] back from a naga module, for inputs whose bindings and locations
//! are explicit already (GLSL 450, HLSL, WGSL, SPIR-V). Legacy GLSL gets its map from the
//! lowering instead, which knows the original names.

use crate::interface::InterfaceMap;

/// The interface of `module`'s entry points. (Filled in with the runners' needs.)
pub fn interface(_module: &naga::Module) -> InterfaceMap {
    InterfaceMap::default()
}
